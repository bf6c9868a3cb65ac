// RigidBodyChecker: a rigid robot mesh among a world mesh on SE(2) and SE(3), as OMPL.app's problems plan.
// Distances against the closed form for boxes, contact, the radii against the true motion of every vertex, and
// single-dimension motions of clearance / R_j re-checked densely.
#include <cmath>
#include <random>
#include <thread>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "burstar/collision/rigid_body_checker.h"
#include "burstar/problem/euler_angles.h"
#include "burstar/problem/joint_vector.h"
#include "mesh_files.h"
#include "rigid_spaces.h"
#include "spine_check.h"

namespace ob = ompl::base;
using burstar::ClearanceReport;
using burstar::Mesh;
using burstar::RigidBodyChecker;
using burstar_test::boxMesh;
using burstar_test::TriangleSoup;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    void append(TriangleSoup &all, const TriangleSoup &part)
    {
        const auto offset = static_cast<std::uint32_t>(all.vertices.size());
        all.vertices.insert(all.vertices.end(), part.vertices.begin(), part.vertices.end());
        for (const auto &t : part.triangles)
            all.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    }

    std::shared_ptr<const Mesh> shared(const TriangleSoup &soup)
    {
        return std::make_shared<const Mesh>(soup.vertices, soup.triangles);
    }

    // An L-shaped robot (two boxes, not centred on its origin) so that no axis is special.
    std::shared_ptr<const Mesh> lRobot()
    {
        TriangleSoup soup = boxMesh({2.0, 0.4, 0.3}, {0.5, 0.0, 0.0});
        append(soup, boxMesh({0.4, 1.2, 0.3}, {1.3, 0.6, 0.1}));
        return shared(soup);
    }

    // Pillars and slabs in a 10 x 10 x 4 box; everything 0.6 high in z around z = 0 for the planar tests.
    std::shared_ptr<const Mesh> clutter(bool planar)
    {
        TriangleSoup soup;
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> where(-4.5, 4.5), size(0.3, 1.5);
        for (int i = 0; i < 14; ++i)
        {
            const Eigen::Vector3d centre(where(rng), where(rng), planar ? 0.0 : 0.4 * where(rng));
            append(soup, boxMesh({size(rng), size(rng), planar ? 0.6 : size(rng)}, centre));
        }
        return shared(soup);
    }

    ob::SpaceInformationPtr se2Space(double half = 5.0)
    {
        return std::make_shared<ob::SpaceInformation>(burstar_test::cubeBoundedSpace<ob::SE2StateSpace>(half));
    }

    ob::SpaceInformationPtr se3Space(double half = 5.0)
    {
        return std::make_shared<ob::SpaceInformation>(burstar_test::cubeBoundedSpace<ob::SE3StateSpace>(half));
    }

    // Sets an SE3 state from [x, y, z, yaw, pitch, roll].
    void setSe3(ob::State *state, const double *q)
    {
        auto *s = state->as<ob::SE3StateSpace::StateType>();
        s->setXYZ(q[0], q[1], q[2]);
        const Eigen::Quaterniond r = burstar::euler::toQuaternion(q + 3);
        s->rotation().w = r.w();
        s->rotation().x = r.x();
        s->rotation().y = r.y();
        s->rotation().z = r.z();
    }

    void setSe2(ob::State *state, const double *q)
    {
        auto *s = state->as<ob::SE2StateSpace::StateType>();
        s->setXY(q[0], q[1]);
        s->setYaw(q[2]);
    }

    void setState(bool planar, ob::State *state, const double *q)
    {
        planar ? setSe2(state, q) : setSe3(state, q);
    }

    double boxGap(double centreA, double halfA, double centreB, double halfB)
    {
        return std::max(0.0, std::abs(centreA - centreB) - halfA - halfB);
    }
}  // namespace

TEST(RigidBody, DistanceIsTheBoxBoxDistance)
{
    const auto robot = shared(boxMesh({2.0, 1.0, 1.0}));
    const Eigen::Vector3d obstacleCentre(4.0, 3.0, 0.5), obstacleSides(1.0, 2.0, 3.0);
    const auto world = shared(boxMesh(obstacleSides, obstacleCentre));
    for (const bool planar : {true, false})
    {
        const auto si = planar ? se2Space(20.0) : se3Space(20.0);
        auto checker = std::make_shared<RigidBodyChecker>(si, robot, world);
        si->setStateValidityChecker(checker);
        si->setup();
        ob::ScopedState<> state(si);
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> where(-6.0, 10.0);
        ClearanceReport report;
        for (int i = 0; i < 200; ++i)
        {
            // Axis-aligned poses (theta 0, identity rotation, or a quarter turn about z: x and y swap sides).
            const double x = where(rng), y = where(rng), z = planar ? 0.0 : where(rng);
            const bool quarter = i % 2 == 1;
            const double turn = quarter ? kPi / 2 : 0.0;
            const double q2[3] = {x, y, turn}, q3[6] = {x, y, z, turn, 0.0, 0.0};
            setState(planar, state.get(), planar ? q2 : q3);
            const Eigen::Vector3d half = quarter ? Eigen::Vector3d(0.5, 1.0, 0.5) : Eigen::Vector3d(1.0, 0.5, 0.5);
            const double dx = boxGap(x, half.x(), obstacleCentre.x(), 0.5 * obstacleSides.x());
            const double dy = boxGap(y, half.y(), obstacleCentre.y(), 0.5 * obstacleSides.y());
            const double dz = boxGap(z, half.z(), obstacleCentre.z(), 0.5 * obstacleSides.z());
            const double expected = std::sqrt(dx * dx + dy * dy + dz * dz);
            const bool valid = checker->computeClearance(state.get(), report);
            if (expected > 1e-6)
            {
                EXPECT_TRUE(valid) << x << " " << y << " " << z;
                EXPECT_TRUE(checker->isValid(state.get()));
                EXPECT_NEAR(report.clearance, expected - checker->margin(), 1e-9) << x << " " << y << " " << z;
                EXPECT_LE(report.clearance, expected);
                EXPECT_NEAR(checker->clearance(state.get()), report.clearance, 1e-12);
            }
            else if (std::abs(x - obstacleCentre.x()) < 0.4 && std::abs(y - obstacleCentre.y()) < 0.4 &&
                     std::abs(z - obstacleCentre.z()) < 0.4)
            {
                // The obstacle's surface cuts through the robot's: contact.
                EXPECT_FALSE(valid);
                EXPECT_EQ(report.clearance, 0.0);
            }
            EXPECT_FALSE(report.stoppedEarly);
            ASSERT_EQ(report.jointRadii.size(), planar ? 3u : 6u);
        }
    }
}

TEST(RigidBody, ContactIsDetectedOnSurfacesOnlyAsInOmplApp)
{
    const auto robot = shared(boxMesh({1.0, 1.0, 1.0}));
    TriangleSoup walls = boxMesh({1.0, 1.0, 1.0}, {3.0, 0.0, 0.0});
    append(walls, boxMesh({6.0, 6.0, 6.0}, {-10.0, 0.0, 0.0}));  // a closed box the robot can sit inside
    const auto world = shared(walls);
    for (const bool planar : {true, false})
    {
        const auto si = planar ? se2Space(20.0) : se3Space(20.0);
        auto checker = std::make_shared<RigidBodyChecker>(si, robot, world);
        si->setStateValidityChecker(checker);
        si->setup();
        ob::ScopedState<> state(si);
        ClearanceReport report;
        const double touching2[3] = {2.2, 0.1, 0.3}, touching3[6] = {2.2, 0.1, 0.0, 0.3, 0.0, 0.0};
        setState(planar, state.get(), planar ? touching2 : touching3);
        EXPECT_FALSE(checker->isValid(state.get()));
        EXPECT_FALSE(checker->computeClearance(state.get(), report));
        EXPECT_EQ(report.clearance, 0.0);
        EXPECT_EQ(checker->clearance(state.get()), 0.0);
        const double apart[6] = {1.4, 0.0, 0.0, 0.0, 0.0, 0.0};
        setState(planar, state.get(), apart);
        EXPECT_TRUE(checker->isValid(state.get()));
        EXPECT_NEAR(checker->clearance(state.get()), 0.6 - checker->margin(), 1e-12);
        EXPECT_GT(checker->margin(), 0.0);
        EXPECT_LT(checker->margin(), 1e-7);
        // Deep inside the big box: no surface meets, so OMPL.app's check (and this one) calls it valid.
        const double inside2[3] = {-10.0, 0.0, 0.7}, inside3[6] = {-10.0, 0.0, 0.0, 0.7, 0.0, 0.0};
        setState(planar, state.get(), planar ? inside2 : inside3);
        EXPECT_TRUE(checker->isValid(state.get()));
        EXPECT_TRUE(checker->computeClearance(state.get(), report));
        EXPECT_GT(report.clearance, 2.0);
        // Out of bounds.
        const double outside[6] = {25.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        setState(planar, state.get(), outside);
        EXPECT_FALSE(checker->isValid(state.get()));
        EXPECT_FALSE(checker->computeClearance(state.get(), report));
        EXPECT_EQ(report.clearance, 0.0);
    }
    EXPECT_THROW(RigidBodyChecker(std::make_shared<ob::SpaceInformation>(std::make_shared<ob::SO3StateSpace>()),
                                  robot, world),
                 ompl::Exception);
}

TEST(RigidBody, DimensionsCouplingAndRevoluteFlags)
{
    const auto robot = lRobot();
    const auto world = clutter(true);
    const auto si2 = se2Space();
    RigidBodyChecker planar(si2, robot, world);
    EXPECT_TRUE(planar.planar());
    EXPECT_FALSE(planar.isRevolute(0));
    EXPECT_FALSE(planar.isRevolute(1));
    EXPECT_TRUE(planar.isRevolute(2));
    burstar::JointCoupling coupling;
    ASSERT_TRUE(planar.jointCoupling(coupling));
    EXPECT_EQ(coupling.joints, 3u);
    ASSERT_EQ(coupling.distal.size(), 9u);
    for (const char c : coupling.distal)
        EXPECT_EQ(c, 0);
    // JointVectorMap's order for SE2 is the checker's: x, y, theta.
    const burstar::JointVectorMap map(si2->getStateSpace());
    ASSERT_EQ(map.size(), 3u);
    EXPECT_TRUE(map.wraps(2));

    RigidBodyChecker spatial(se3Space(), robot, world);
    EXPECT_FALSE(spatial.planar());
    for (std::size_t j = 0; j < 6; ++j)
        EXPECT_EQ(spatial.isRevolute(j), j >= 3);
    EXPECT_FALSE(spatial.isRevolute(6));
    EXPECT_FALSE(spatial.jointCoupling(coupling));
}

// Turning one rotation dimension by a small angle moves no vertex farther than radius * angle, and the radius is
// tight (it is the farthest vertex's distance from the axis).
TEST(RigidBody, RadiiBoundTheMotionOfEveryVertex)
{
    const auto robot = lRobot();
    const auto world = clutter(false);
    for (const bool planar : {true, false})
    {
        const auto si = planar ? se2Space() : se3Space();
        auto checker = std::make_shared<RigidBodyChecker>(si, robot, world);
        ob::ScopedState<> state(si), moved(si);
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> angle(-kPi, kPi), pitch(-1.5, 1.5), where(-4.0, 4.0);
        ClearanceReport report;
        const std::size_t dims = planar ? 3 : 6;
        for (int i = 0; i < 300; ++i)
        {
            double q[6] = {where(rng), where(rng), planar ? angle(rng) : where(rng), angle(rng), pitch(rng),
                           angle(rng)};
            // Near gimbal lock, where the triple the planner moves (q itself) has another yaw than the one the
            // checker can recover from the quaternion.
            const bool nearLock = i % 3 == 0 && !planar;
            if (nearLock)
                q[4] = i % 2 == 0 ? kPi / 2 - 1e-9 : -kPi / 2 + 1e-4;
            setState(planar, state.get(), q);
            checker->computeClearance(state.get(), report);
            const Eigen::Isometry3d before = checker->pose(state.get());
            for (std::size_t j = 0; j < dims; ++j)
            {
                const double step = 1e-3;
                double p[6];
                std::copy(q, q + 6, p);
                // The joint vector the lead's JointVectorMap reads from the quaternion, for SE3.
                if (!planar && !nearLock)
                    burstar::euler::fromQuaternion(Eigen::Quaterniond(before.linear()), p + 3);
                p[j] += step;
                setState(planar, moved.get(), p);
                const Eigen::Isometry3d after = checker->pose(moved.get());
                double farthest = 0.0;
                for (const Eigen::Vector3d &v : robot->vertices())
                    farthest = std::max(farthest, (after * v - before * v).norm());
                EXPECT_LE(farthest, report.jointRadii[j] * step * (1.0 + 1e-6)) << "dimension " << j;
                const bool rotation = checker->isRevolute(j);
                if (rotation && nearLock && j == 4)  // any horizontal axis: the farthest vertex's distance
                    EXPECT_GE(report.jointRadii[j], farthest / step);
                else if (rotation)  // the chord is within step^2 of the arc
                    EXPECT_GE(farthest, report.jointRadii[j] * step * (1.0 - 1e-5)) << "dimension " << j;
                else
                    EXPECT_EQ(report.jointRadii[j], 1.0);
            }
        }
    }
}

// From random valid states, each dimension moved alone by clearance / R_j either way (below pi for rotations)
// stays free of contact at every one of 400 samples along the way.
TEST(RigidBody, SingleDimensionMotionsWithinTheBurAreFree)
{
    const auto robot = lRobot();
    for (const bool planar : {true, false})
    {
        const auto world = clutter(planar);
        const auto si = planar ? se2Space() : se3Space();
        auto checker = std::make_shared<RigidBodyChecker>(si, robot, world);
        si->setStateValidityChecker(checker);
        si->setup();
        ob::ScopedState<> state(si), sample(si);
        std::mt19937 rng(planar ? 5 : 6);
        std::uniform_real_distribution<double> angle(-kPi, kPi), pitch(-1.5, 1.5), where(-4.0, 4.0);
        ClearanceReport report;
        int tested = 0, tight = 0;
        const std::size_t dims = planar ? 3 : 6;
        while (tested < 150)
        {
            double q[6] = {where(rng), where(rng), planar ? angle(rng) : where(rng), angle(rng), pitch(rng),
                           angle(rng)};
            setState(planar, state.get(), q);
            if (!checker->computeClearance(state.get(), report) || report.clearance <= 0.0)
                continue;
            ++tested;
            if (!planar)
                burstar::euler::fromQuaternion(Eigen::Quaterniond(checker->pose(state.get()).linear()), q + 3);
            for (std::size_t j = 0; j < dims; ++j)
            {
                double reach = report.clearance / report.jointRadii[j];
                if (checker->isRevolute(j))
                    reach = std::min(reach, kPi - 1e-9);
                // Translations leave the 10 x 10 box before they reach anything that far.
                if (!checker->isRevolute(j))
                    reach = std::min(reach, 3.0);
                tight += reach < 0.5 ? 1 : 0;
                for (const double direction : {-1.0, 1.0})
                    for (int k = 1; k <= 400; ++k)
                    {
                        double p[6];
                        std::copy(q, q + 6, p);
                        p[j] += direction * reach * k / 400.0;
                        setState(planar, sample.get(), p);
                        const bool inBounds = si->satisfiesBounds(sample.get());
                        if (inBounds)
                            ASSERT_TRUE(checker->isValid(sample.get()))
                                << (planar ? "SE2" : "SE3") << " dimension " << j << " step " << k << "/400";
                    }
            }
        }
        // The test means something only if many burs come close to the obstacles' surfaces.
        EXPECT_GT(tight, 100) << (planar ? "SE2" : "SE3");
    }
}

// On SE2, BurARAstar's own spines (BurPrimitives through JointVectorMap) from this checker, re-checked densely.
TEST(RigidBody, Se2BurSpinesAreFreeWhenCheckedDensely)
{
    const auto robot = lRobot();
    const auto world = clutter(true);
    const auto si = se2Space();
    auto checker = std::make_shared<RigidBodyChecker>(si, robot, world);
    si->setStateValidityChecker(checker);
    si->setup();
    const burstar::JointVectorMap map(si->getStateSpace());
    std::vector<std::vector<double>> states;
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> where(-4.5, 4.5), angle(-kPi, kPi);
    ob::ScopedState<> state(si);
    while (states.size() < 200)
    {
        const double q[3] = {where(rng), where(rng), angle(rng)};
        setSe2(state.get(), q);
        if (checker->isValid(state.get()))
            states.push_back({q[0], q[1], q[2]});
    }
    ob::ScopedState<> probe(si);
    const auto isFree = [&](const double *q) {
        map.fromVector(q, probe.get());
        si->getStateSpace()->enforceBounds(probe.get());  // theta back into [-pi, pi); x and y stay inside
        return checker->isValid(probe.get());
    };
    burstar::BurPrimitives::Options options;
    const burstar_test::SpineCheck result =
        burstar_test::checkSpinesDensely(si, *checker, map, isFree, states, 0.1, options, 200, "SE2 L robot");
    EXPECT_TRUE(result.passed);
    EXPECT_GT(result.certified, 200u);
}

TEST(RigidBody, ThreadsGetTheSameAnswers)
{
    const auto robot = lRobot();
    const auto world = clutter(false);
    const auto si = se3Space();
    auto checker = std::make_shared<RigidBodyChecker>(si, robot, world);
    si->setStateValidityChecker(checker);
    si->setup();
    std::vector<ob::ScopedState<>> states;
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> where(-4.0, 4.0), angle(-kPi, kPi);
    for (int i = 0; i < 200; ++i)
    {
        states.emplace_back(si);
        const double q[6] = {where(rng), where(rng), where(rng), angle(rng), 0.5 * angle(rng), angle(rng)};
        setSe3(states.back().get(), q);
    }
    std::vector<double> serial(states.size());
    for (std::size_t i = 0; i < states.size(); ++i)
        serial[i] = checker->clearance(states[i].get());
    std::vector<double> first(states.size()), second(states.size());
    const auto run = [&](std::vector<double> &out) {
        for (int repeat = 0; repeat < 3; ++repeat)
            for (std::size_t i = 0; i < states.size(); ++i)
                out[i] = checker->clearance(states[i].get());
    };
    std::thread a(run, std::ref(first)), b(run, std::ref(second));
    a.join();
    b.join();
    EXPECT_EQ(first, serial);
    EXPECT_EQ(second, serial);
    EXPECT_EQ(checker->distanceQueries(), states.size() * 7);
}
