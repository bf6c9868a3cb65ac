#pragma once

#include <cmath>

namespace burstar
{
    /// Sine and cosine of a joint angle together, within 2 ulp of the correctly rounded values for |x| <= 2^19
    /// (std::sin and std::cos beyond, and for NaN and infinities). Forward kinematics takes one per revolute
    /// joint per state, a third of a state check: glibc's sin and cos save and restore the rounding mode on
    /// every call, which costs more than the polynomials.
    ///
    /// x is reduced by the nearest multiple q of pi/2 (Cody and Waite's three-part pi/2, exact products for
    /// |q| < 2^20), and the reduced r in [-pi/4, pi/4] goes through the minimax polynomials of fdlibm's kernels
    /// (their coefficients; error below 2^-58 on that interval).
    inline void sineCosine(double x, double &sine, double &cosine)
    {
        constexpr double kTwoOverPi = 6.36619772367581382433e-01;
        // pi/2 = kPiOver2A + kPiOver2B + kPiOver2C: A and B of 33 significant bits, so that q * A and q * B are
        // exact.
        constexpr double kPiOver2A = 1.57079632673412561417e+00;
        constexpr double kPiOver2B = 6.07710050630396597660e-11;
        constexpr double kPiOver2C = 2.02226624879595063154e-21;
        if (!(std::abs(x) <= 524288.0))
        {
            sine = std::sin(x);
            cosine = std::cos(x);
            return;
        }
        // Rounded to the nearest integer by adding and taking away 1.5 * 2^52 (std::nearbyint is a call without
        // SSE 4.1).
        constexpr double kRound = 6755399441055744.0;
        const double q = (x * kTwoOverPi + kRound) - kRound;
        const double r = ((x - q * kPiOver2A) - q * kPiOver2B) - q * kPiOver2C;
        const double z = r * r;
        const double s = r + r * z *
                                 (-1.66666666666666324348e-01 +
                                  z * (8.33333333332248946124e-03 +
                                       z * (-1.98412698298579493134e-04 +
                                            z * (2.75573137070700676789e-06 +
                                                 z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
        const double tail = z * z *
                            (4.16666666666666019037e-02 +
                             z * (-1.38888888888741095749e-03 +
                                  z * (2.48015872894767294178e-05 +
                                       z * (-2.75573143513906633035e-07 +
                                            z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
        // 1 - z/2 + tail, summed so that the rounding of 1 - z/2 is not lost (fdlibm's correction).
        const double half = 0.5 * z;
        const double w = 1.0 - half;
        const double c = w + (((1.0 - w) - half) + tail);
        switch (static_cast<long long>(q) & 3)
        {
            case 0:
                sine = s;
                cosine = c;
                break;
            case 1:
                sine = c;
                cosine = -s;
                break;
            case 2:
                sine = -s;
                cosine = -c;
                break;
            default:
                sine = -c;
                cosine = s;
                break;
        }
    }
}  // namespace burstar
