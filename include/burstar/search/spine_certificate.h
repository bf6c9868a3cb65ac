#pragma once

#include <cstddef>
#include <vector>

#include "burstar/collision/clearance_provider.h"

namespace burstar
{
    /// Certifies straight joint-space motions q + s * delta, s in [0, t], along which several joints move at once
    /// (the guide tree's spines), from one clearance report taken at q and the provider's JointCoupling.
    ///
    /// Summing R_j(q) |delta_j| is not enough for such a motion: while the joints beyond joint i move, points get
    /// farther from joint i's axis than R_i(q). With a_j = |delta_j| and A[i][j] = a_j where joint j is distal to
    /// joint i (else 0), the radii along the motion are bounded by D(s) <= sum_m s^m / m! A^m R(q) (A is
    /// nilpotent: the sum ends after at most n terms), and no robot point moves farther than
    /// B(t) = sum_m t^(m+1) / (m+1)! a . A^m R(q), a polynomial in t with non-negative coefficients. The motion is
    /// certified for every t with B(t) below the clearance; with the per-link profile, per link; for
    /// self-collision, per level of the per-joint self clearances. docs/algorithm.md ("Spines of several joints")
    /// derives it.
    class SpineCertificate
    {
    public:
        /// A coupling whose distal relation has a cycle certifies nothing (usable() is false).
        explicit SpineCertificate(const JointCoupling &coupling);

        std::size_t dimension() const { return n_; }
        bool usable() const { return usable_; }

        /// The largest t in [0, 1] such that the whole motion from the report's state q to q + t * delta is
        /// certified free of contact with the world and, where the report carries selfClearance, of self-contact;
        /// 1 when the whole motion is. Every distance is treated as `slack` smaller. 0 when nothing is certified
        /// (no clearance, an early-stopped report, radii that are not finite, an unusable coupling).
        double reach(const ClearanceReport &report, const double *delta, double slack = 1e-9);

        /// B(t) for the whole robot: a bound on how far any robot point moves along q + s * delta, s in [0, t],
        /// from the report's radii (whole-robot radii, ignoring the link profile). For tests.
        double displacementBound(const ClearanceReport &report, const double *delta, double t);

    private:
        // Coefficients c[1..] of sum_m t^(m+1)/(m+1)! * weights . A^m radii (c[0] = 0), A from a_. Returns the
        // degree. When perJoint is set it also receives, per joint j, the coefficients of the integral of D_j.
        std::size_t polynomial(const double *radii, std::size_t stride, std::vector<double> &c,
                               std::vector<double> *perJoint);
        // The largest t in (0, limit] with p(t) < level, or limit when p(limit) < level already.
        static double below(const std::vector<double> &c, std::size_t degree, double level, double limit);
        static double evaluate(const std::vector<double> &c, std::size_t degree, double t);

        std::size_t n_;
        bool usable_;
        std::vector<char> distal_;
        std::vector<double> a_;
        std::vector<double> v_, next_;
        bool chain_{false};            ///< the distal relation of a chain: A v by suffix sums
        std::vector<char> rowUsed_;    ///< per joint: whether any joint is distal to it
        std::vector<double> coefficients_;
        std::vector<double> whole_;    ///< the whole robot's displacement bound
        std::vector<double> linkFirst_;  ///< per link, the first-order coefficient of its bound
        std::vector<double> perJoint_;  ///< n x (n + 2): per joint, the coefficients of its integrated radius
        std::vector<double> level_;
        std::vector<std::size_t> order_;
    };
}  // namespace burstar
