// WaypointMotionValidator, the authors' edge check: SMPL's sphere-motion bounds c_j, the waypoint count
// ceil(sum_j c_j |dq_j| / 0.05) + 1, the waypoints themselves and their order, and its answers.

#include <cmath>
#include <mutex>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>

#include "burstar/problem/planning_problem.h"
#include "burstar/problem/waypoint_motion_validator.h"
#include "burstar/robot/urdf_loader.h"
#include "config_problems.h"

namespace ob = ompl::base;
using namespace burstar;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    // Records the joint values of every state it is asked about; invalid inside a band of joint 1 values.
    class RecordingChecker : public ob::StateValidityChecker
    {
    public:
        RecordingChecker(const ob::SpaceInformationPtr &si, double invalidFrom, double invalidTo)
          : ob::StateValidityChecker(si), map_(si->getStateSpace()), from_(invalidFrom), to_(invalidTo)
        {
        }
        bool isValid(const ob::State *state) const override
        {
            const std::vector<double> q = map_.toVector(state);
            checked.push_back(q);
            return !(q[0] > from_ && q[0] < to_);
        }
        mutable std::vector<std::vector<double>> checked;

    private:
        JointVectorMap map_;
        double from_, to_;
    };

    struct Arm
    {
        std::shared_ptr<const RobotModel> robot;
        ob::SpaceInformationPtr si;
        std::shared_ptr<RecordingChecker> checker;
    };

    Arm planar2dof(double invalidFrom = 10.0, double invalidTo = 11.0)
    {
        Arm arm;
        arm.robot = loadRobot(burstar_test::planarRobotFile(2));
        arm.si = std::make_shared<ob::SpaceInformation>(makeJointStateSpace(*arm.robot));
        arm.checker = std::make_shared<RecordingChecker>(arm.si, invalidFrom, invalidTo);
        arm.si->setStateValidityChecker(arm.checker);
        arm.si->setup();
        return arm;
    }

    // SMPL's bound for joint 1 of the 2-DoF arm, computed here on its own: the sphere holding link 1's root
    // sphere and link 2's root sphere swept about joint 2 at 2-degree samples, in joint 1's frame.
    double joint1Bound()
    {
        // Link roots: centroid (0.1, 0, 0.25) of five spheres 0.05 m apart, radius 0.1 + 0.05.
        const double rootRadius = 0.15;
        std::vector<Eigen::Vector3d> samples = {{0.1, 0.0, 0.25}};
        const int count = int(std::round(2 * 3.14159 / (2 * kPi / 180))) + 1;
        for (int i = 0; i < count; ++i)
        {
            const double alpha = double(i) / (count - 1);
            const double q = (1 - alpha) * -3.14159 + alpha * 3.14159;
            samples.emplace_back(0.2 + 0.1 * std::cos(q), 0.1 * std::sin(q), 0.25);
        }
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (const auto &s : samples)
            mean += s;
        mean /= double(samples.size());
        double reach = 0.0;
        for (const auto &s : samples)
            reach = std::max(reach, (s - mean).norm() + rootRadius);
        return mean.norm() + reach;
    }
}  // namespace

TEST(WaypointMotionValidator, BoundsAreSmplsSphereMotionPerRadian)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const auto robot = loadRobot(burstar_test::planarRobotFile(2));
    const std::vector<double> bounds = WaypointMotionValidator::motionBounds(*robot);
    ASSERT_EQ(bounds.size(), 2u);
    // Joint 2 carries link 2 only: |(0.1, 0, 0.25)| + 0.15 (measured from the joint's origin at z = 0).
    EXPECT_NEAR(bounds[1], std::hypot(0.1, 0.25) + 0.15, 1e-12);
    EXPECT_NEAR(bounds[0], joint1Bound(), 1e-12);
    // ../shared/reference/algorithm.md: about 0.57 and 0.42 m/rad.
    EXPECT_NEAR(bounds[0], 0.57, 0.005);
    EXPECT_NEAR(bounds[1], 0.42, 0.005);

    // A joint nearer the tip carries less, and every joint carries something on the 7-DoF arm.
    const std::vector<double> seven =
        WaypointMotionValidator::motionBounds(*loadRobot(burstar_test::planarRobotFile(7)));
    ASSERT_EQ(seven.size(), 7u);
    for (std::size_t j = 0; j + 1 < seven.size(); ++j)
        EXPECT_GT(seven[j], seven[j + 1]);
    EXPECT_GT(seven.back(), 0.25);
}

TEST(WaypointMotionValidator, ChecksCeilOfMotionOverStepPlusOneEvenlySpacedWaypoints)
{
    Arm arm = planar2dof();
    WaypointMotionValidator validator(arm.si, *arm.robot);
    const std::vector<double> &c = validator.jointBounds();
    std::mt19937 random(7);
    std::uniform_real_distribution<double> angle(-3.0, 3.0);
    ob::ScopedState<> a(arm.si), b(arm.si);
    JointVectorMap map(arm.si->getStateSpace());
    for (int trial = 0; trial < 300; ++trial)
    {
        std::vector<double> qa = {angle(random), angle(random)}, qb = qa;
        // single-joint motions (lattice edges) and general ones (goal connections)
        const int moved = trial % 3;
        if (moved != 1)
            qb[0] = angle(random);
        if (moved != 0)
            qb[1] = angle(random);
        map.fromVector(qa.data(), a.get());
        map.fromVector(qb.data(), b.get());
        const double motion = c[0] * std::abs(qb[0] - qa[0]) + c[1] * std::abs(qb[1] - qa[1]);
        const std::size_t expected = std::max<std::size_t>(2, std::size_t(std::ceil(motion / 0.05)) + 1);
        ASSERT_EQ(validator.waypointCount(qa.data(), qb.data()), expected);

        arm.checker->checked.clear();
        ASSERT_TRUE(validator.checkMotion(a.get(), b.get()));
        ASSERT_EQ(arm.checker->checked.size(), expected);
        // SMPL's order: every fifth waypoint from the first, then from the second, ...
        std::vector<std::size_t> order;
        const std::size_t stride = expected > 5 ? 5 : 1;
        for (std::size_t first = 0; first < stride; ++first)
            for (std::size_t i = first; i < expected; i += stride)
                order.push_back(i);
        for (std::size_t k = 0; k < expected; ++k)
        {
            const double alpha = double(order[k]) / double(expected - 1);
            for (std::size_t j = 0; j < 2; ++j)
                ASSERT_NEAR(arm.checker->checked[k][j], qa[j] + alpha * (qb[j] - qa[j]), 1e-12);
        }
    }
    // A motion of length zero is valid without a check, as in SMPL.
    arm.checker->checked.clear();
    EXPECT_EQ(validator.waypointCount(std::vector<double>{0.3, 0.2}.data(), std::vector<double>{0.3, 0.2}.data()), 0u);
    map.fromVector(std::vector<double>{0.3, 0.2}.data(), a.get());
    EXPECT_TRUE(validator.checkMotion(a.get(), a.get()));
    EXPECT_TRUE(arm.checker->checked.empty());
}

TEST(WaypointMotionValidator, AMotionThroughAnInvalidWaypointIsInvalidAndReportsTheLastValidOne)
{
    // Joint 1 values in (0.4, 0.45) are invalid: a motion from 0 to 1 on joint 1 has waypoints there.
    Arm arm = planar2dof(0.4, 0.45);
    WaypointMotionValidator validator(arm.si, *arm.robot);
    JointVectorMap map(arm.si->getStateSpace());
    ob::ScopedState<> a(arm.si), b(arm.si), last(arm.si);
    map.fromVector(std::vector<double>{0.0, 0.0}.data(), a.get());
    map.fromVector(std::vector<double>{1.0, 0.0}.data(), b.get());
    EXPECT_FALSE(validator.checkMotion(a.get(), b.get()));
    std::pair<ob::State *, double> lastValid(last.get(), 0.0);
    EXPECT_FALSE(validator.checkMotion(a.get(), b.get(), lastValid));
    const double q = map.toVector(last.get())[0];
    const std::size_t count = validator.waypointCount(std::vector<double>{0.0, 0.0}.data(),
                                                      std::vector<double>{1.0, 0.0}.data());
    EXPECT_LE(q, 0.4);
    EXPECT_GT(q + 1.0 / double(count - 1), 0.4);
    EXPECT_NEAR(lastValid.second, q, 1e-12);
    // A motion that stays clear of the band is valid.
    map.fromVector(std::vector<double>{0.5, 0.0}.data(), a.get());
    EXPECT_TRUE(validator.checkMotion(a.get(), b.get()));
}
