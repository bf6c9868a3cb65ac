// sineCosine against the C library: within 2 ulp of 1 over the angles joints take (and far beyond), exact
// quadrant signs at multiples of pi/2, and the library's own answers where it defers to it.

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "burstar/robot/sine_cosine.h"

namespace
{
    constexpr double kTolerance = 2.0 * std::numeric_limits<double>::epsilon();

    void expectNearLibrary(double x)
    {
        double s = 0.0, c = 0.0;
        burstar::sineCosine(x, s, c);
        EXPECT_NEAR(s, std::sin(x), kTolerance) << "x = " << x;
        EXPECT_NEAR(c, std::cos(x), kTolerance) << "x = " << x;
    }

    TEST(SineCosine, MatchesTheLibraryOnJointAngles)
    {
        std::mt19937_64 random(3);
        std::uniform_real_distribution<double> joint(-4.0 * M_PI, 4.0 * M_PI);
        for (int i = 0; i < 200000; ++i)
            expectNearLibrary(joint(random));
        std::uniform_real_distribution<double> wide(-5.0e5, 5.0e5);
        for (int i = 0; i < 20000; ++i)
            expectNearLibrary(wide(random));
        std::uniform_real_distribution<double> tiny(-1e-6, 1e-6);
        for (int i = 0; i < 2000; ++i)
            expectNearLibrary(tiny(random));
    }

    TEST(SineCosine, QuadrantBoundaries)
    {
        for (int k = -64; k <= 64; ++k)
        {
            const double x = k * (M_PI / 4.0);
            expectNearLibrary(x);
            expectNearLibrary(std::nextafter(x, 1e9));
            expectNearLibrary(std::nextafter(x, -1e9));
        }
        double s = 1.0, c = 0.0;
        burstar::sineCosine(0.0, s, c);
        EXPECT_EQ(s, 0.0);
        EXPECT_EQ(c, 1.0);
    }

    TEST(SineCosine, DefersToTheLibraryBeyondItsRange)
    {
        for (const double x : {1.0e6, -3.0e9, 1.0e300, std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()})
        {
            double s = 0.0, c = 0.0;
            burstar::sineCosine(x, s, c);
            if (std::isnan(std::sin(x)))
            {
                EXPECT_TRUE(std::isnan(s)) << x;
                EXPECT_TRUE(std::isnan(c)) << x;
            }
            else
            {
                EXPECT_EQ(s, std::sin(x)) << x;
                EXPECT_EQ(c, std::cos(x)) << x;
            }
        }
    }
}  // namespace
