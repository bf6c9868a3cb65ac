// The emulation of the authors' collision model: VoxelDistanceField against brute-force voxel distances on small
// scenes, the voxelization of boxes, SMPL's query rounding, the sphere trees, and VoxelClearanceChecker against the
// exact checker on the paper's arms.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>

#include "burstar/collision/sphere_hierarchy.h"
#include "burstar/collision/voxel_clearance_checker.h"
#include "burstar/collision/voxel_distance_field.h"
#include "burstar/problem/planning_problem.h"
#include "config_problems.h"

namespace ob = ompl::base;
using namespace burstar;

namespace
{
    Obstacle box(const Eigen::Vector3d &centre, const Eigen::Vector3d &sides, double yaw = 0.0)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = centre;
        pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        return {"box", Shape::box(sides, pose)};
    }

    Obstacle sphere(const Eigen::Vector3d &centre, double radius)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = centre;
        return {"sphere", Shape::sphere(radius, pose)};
    }

    // The value of every cell by brute force: the centre distance to the nearest occupied cell or border cell
    // (the layer just outside the grid), capped.
    double bruteForce(const VoxelDistanceField &field, int x, int y, int z)
    {
        const Eigen::Vector3i n = field.cells();
        long best = long(field.capCells()) * field.capCells();
        for (int axis = 0; axis < 3; ++axis)
        {
            const int c = axis == 0 ? x : axis == 1 ? y : z;
            const long toLow = c + 1, toHigh = n[axis] - c;
            best = std::min({best, toLow * toLow, toHigh * toHigh});
        }
        for (int k = 0; k < n.z(); ++k)
            for (int j = 0; j < n.y(); ++j)
                for (int i = 0; i < n.x(); ++i)
                    if (field.occupied(i, j, k))
                        best = std::min(best, long(i - x) * (i - x) + long(j - y) * (j - y) + long(k - z) * (k - z));
        return field.resolution() * std::sqrt(double(best));
    }

    void expectBruteForceDistances(const VoxelDistanceField &field)
    {
        const Eigen::Vector3i n = field.cells();
        for (int z = 0; z < n.z(); ++z)
            for (int y = 0; y < n.y(); ++y)
                for (int x = 0; x < n.x(); ++x)
                    ASSERT_DOUBLE_EQ(field.cellValue(x, y, z), bruteForce(field, x, y, z))
                        << "cell " << x << " " << y << " " << z;
    }
}  // namespace

TEST(VoxelDistanceField, CellValuesAreBruteForceCentreDistancesToOccupiedAndBorderCells)
{
    VoxelDistanceField::Options options;
    options.resolution = 0.02;
    options.maxDistance = 0.12;
    const std::vector<Obstacle> obstacles = {
        box({0.013, -0.041, 0.05}, {0.07, 0.05, 0.09}),
        box({-0.1, 0.08, 0.12}, {0.09, 0.03, 0.04}, 0.6),
        sphere({0.12, 0.1, 0.04}, 0.035),
        {"cylinder", Shape::cylinder(0.02, 0.08, Eigen::Isometry3d(Eigen::Translation3d(-0.13, -0.12, 0.07)))},
    };
    const VoxelDistanceField field(obstacles, {-0.2, -0.2, 0.0}, {0.2, 0.2, 0.2}, options);
    EXPECT_EQ(field.cells(), Eigen::Vector3i(20, 20, 10));
    EXPECT_EQ(field.capCells(), 6);
    EXPECT_GT(field.occupiedCount(), 0u);
    expectBruteForceDistances(field);
}

TEST(VoxelDistanceField, AnEmptyFieldMeasuresTheBorderAndTheCap)
{
    VoxelDistanceField::Options options;
    options.resolution = 0.05;
    options.maxDistance = 0.5;
    const VoxelDistanceField field({}, {-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, options);
    EXPECT_EQ(field.occupiedCount(), 0u);
    expectBruteForceDistances(field);
    // The centre cell (index 10 of 20) is 10 cells from the border cell at index 20: 0.5 m, the cap.
    EXPECT_DOUBLE_EQ(field.cellValue(10, 10, 10), 0.5);
    EXPECT_DOUBLE_EQ(field.cellValue(0, 10, 10), 0.05);
}

TEST(VoxelDistanceField, AnAxisAlignedBoxBecomesTheShellOfItsFacesNearestCells)
{
    // Faces between cell centres: each face's cells are the layer whose centres are nearest to it, the box's
    // outline is its corners' nearest cells, and nothing inside is occupied (a surface).
    const Eigen::Vector3d lo(-0.0325, 0.2675, 0.0), hi(0.0325, 0.3325, 0.5);
    const VoxelDistanceField field({box(0.5 * (lo + hi), hi - lo)}, {-1, -1, -1}, {1, 1, 1}, {});
    Eigen::Vector3i first, last;
    for (int axis = 0; axis < 3; ++axis)
    {
        first[axis] = int(std::floor((lo[axis] + 1.0) / 0.02 + 0.5));
        last[axis] = int(std::floor((hi[axis] + 1.0) / 0.02 + 0.5));
    }
    EXPECT_EQ(first, Eigen::Vector3i(48, 63, 50));  // centres -0.04, 0.26, 0.00
    EXPECT_EQ(last, Eigen::Vector3i(52, 67, 75));   // centres  0.04, 0.34, 0.50
    std::size_t shell = 0;
    for (int z = first.z() - 1; z <= last.z() + 1; ++z)
        for (int y = first.y() - 1; y <= last.y() + 1; ++y)
            for (int x = first.x() - 1; x <= last.x() + 1; ++x)
            {
                const bool inside = x >= first.x() && x <= last.x() && y >= first.y() && y <= last.y() &&
                                    z >= first.z() && z <= last.z();
                const bool onFace = inside && (x == first.x() || x == last.x() || y == first.y() ||
                                               y == last.y() || z == first.z() || z == last.z());
                EXPECT_EQ(field.occupied(x, y, z), onFace) << x << " " << y << " " << z;
                shell += onFace;
            }
    EXPECT_EQ(field.occupiedCount(), shell);
    // Outside the box the surface gives a filled box's distances: 0.02 per cell from the face cells.
    EXPECT_DOUBLE_EQ(field.distance({0.0, 0.26 - 0.1, 0.25}), 0.1);
}

TEST(VoxelDistanceField, AQueryReadsTheCellWhoseCentreIsNearestAndZeroOutsideTheGrid)
{
    const VoxelDistanceField field({sphere({0.0, 0.0, 0.0}, 0.01)}, {-0.2, -0.2, -0.2}, {0.2, 0.2, 0.2}, {});
    std::mt19937 random(3);
    std::uniform_real_distribution<double> inside(-0.209, 0.189);
    for (int i = 0; i < 2000; ++i)
    {
        const Eigen::Vector3d p(inside(random), inside(random), inside(random));
        Eigen::Vector3i cell;
        for (int axis = 0; axis < 3; ++axis)
            cell[axis] = int(std::lround((p[axis] + 0.2) / 0.02));
        const bool valid = (cell.array() >= 0).all() && (cell.array() < 20).all();
        ASSERT_DOUBLE_EQ(field.distance(p), valid ? field.cellValue(cell.x(), cell.y(), cell.z()) : 0.0)
            << p.transpose();
    }
    EXPECT_EQ(field.distance({0.5, 0.0, 0.0}), 0.0);
    EXPECT_EQ(field.distance({0.0, -0.25, 0.0}), 0.0);
}

TEST(VoxelDistanceField, RejectsBoxesAndCellsItCannotUse)
{
    EXPECT_THROW(VoxelDistanceField({}, {0, 0, 0}, {0, 1, 1}, {}), std::invalid_argument);
    VoxelDistanceField::Options zero;
    zero.resolution = 0.0;
    EXPECT_THROW(VoxelDistanceField({}, {0, 0, 0}, {1, 1, 1}, zero), std::invalid_argument);
    VoxelDistanceField::Options tiny;
    tiny.resolution = 1e-4;
    EXPECT_THROW(VoxelDistanceField({}, {0, 0, 0}, {1, 1, 1}, tiny), std::invalid_argument);
}

TEST(SphereHierarchy, NodesEncloseTheSpheresBelowThemAndLeavesAreTheSpheres)
{
    // The paper's 2-DoF link: five spheres of 0.05 m, 0.05 m apart; the root is the centroid sphere.
    std::vector<Eigen::Vector3d> centres;
    for (int i = 0; i < 5; ++i)
        centres.emplace_back(0.05 * i, 0.0, 0.25);
    const SphereHierarchy link(centres, std::vector<double>(5, 0.05));
    EXPECT_NEAR(link.root().radius, 0.15, 1e-12);
    EXPECT_NEAR((link.root().centre - Eigen::Vector3d(0.1, 0.0, 0.25)).norm(), 0.0, 1e-12);

    std::mt19937 random(5);
    std::uniform_real_distribution<double> coordinate(-1.0, 1.0), size(0.01, 0.2);
    for (int trial = 0; trial < 50; ++trial)
    {
        const int count = 1 + trial % 9;
        std::vector<Eigen::Vector3d> c;
        std::vector<double> r;
        for (int i = 0; i < count; ++i)
        {
            c.emplace_back(coordinate(random), coordinate(random), coordinate(random));
            r.push_back(size(random));
        }
        const SphereHierarchy tree(c, r);
        std::vector<int> seen(std::size_t(count), 0);
        for (const SphereHierarchy::Node &node : tree.nodes())
        {
            if (node.leaf())
            {
                ASSERT_GE(node.sphere, 0);
                ++seen[std::size_t(node.sphere)];
                EXPECT_EQ(node.centre, c[std::size_t(node.sphere)]);
                continue;
            }
            // Every sphere below the node lies inside it (the node need not hold its child nodes' spheres:
            // SMPL's centroid sphere is fitted to the spheres themselves).
            std::vector<int> stack = {node.left, node.right};
            while (!stack.empty())
            {
                const SphereHierarchy::Node &below = tree.node(stack.back());
                stack.pop_back();
                if (!below.leaf())
                {
                    stack.push_back(below.left);
                    stack.push_back(below.right);
                    continue;
                }
                EXPECT_LE((below.centre - node.centre).norm() + below.radius, node.radius + 1e-12);
            }
        }
        EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), count);
    }
}

TEST(VoxelClearanceChecker, AgreesWithTheExactCheckerWithinTheFieldsRounding)
{
    // The field's value at a sphere's centre is off the exact distance by at most the rounding of the query to
    // a cell centre and of the obstacle's faces to cells: sqrt(3)/2 cells each, 0.035 m with 0.02 m cells.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const double bound = std::sqrt(3.0) * 0.02 + 1e-9;
    for (const int dof : {2, 7})
        for (int scene = 1; scene <= 3; ++scene)
        {
            SCOPED_TRACE(std::to_string(dof) + "-DoF scene " + std::to_string(scene));
            auto problem = burstar_test::loadPlanar(dof, scene);
            const auto si = problem.setup->getSpaceInformation();
            const VoxelClearanceChecker voxels(si, problem.robot, problem.scene, {-1, -1, -1}, {1, 1, 1});
            std::mt19937 random(11 * dof + scene);
            std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
            ob::ScopedState<> state(si);
            std::size_t bothFree = 0;
            for (int i = 0; i < 3000; ++i)
            {
                std::vector<double> q(problem.robot->dof());
                for (double &v : q)
                    v = angle(random);
                problem.checker->jointMap().fromVector(q.data(), state.get());
                const double exact = problem.checker->clearance(state.get());
                const double voxel = voxels.clearance(state.get());
                if (exact > bound)
                    ASSERT_TRUE(voxels.isValid(state.get())) << "exact clearance " << exact;
                if (voxel > bound)
                    ASSERT_TRUE(problem.checker->isValid(state.get())) << "voxel clearance " << voxel;
                if (exact > bound && voxel > 0.0)
                {
                    ++bothFree;
                    ASSERT_NEAR(voxel, exact, bound) << "state " << i;
                }
            }
            EXPECT_GT(bothFree, 500u);
        }
}

TEST(VoxelClearanceChecker, ReportsTheRobotsAxisRadiiAndTheSmallestSphereDistance)
{
    auto problem = burstar_test::loadPlanar(2, 1);
    const auto si = problem.setup->getSpaceInformation();
    const VoxelClearanceChecker voxels(si, problem.robot, problem.scene, {-1, -1, -1}, {1, 1, 1});
    ob::ScopedState<> state(si);
    const std::vector<double> q = {0.5, -0.3};
    problem.checker->jointMap().fromVector(q.data(), state.get());
    ClearanceReport report;
    EXPECT_TRUE(voxels.computeClearance(state.get(), report));
    EXPECT_FALSE(report.stoppedEarly);
    ClearanceReport exact;
    problem.checker->computeClearance(state.get(), exact);
    ASSERT_EQ(report.jointRadii.size(), 2u);
    for (std::size_t j = 0; j < 2; ++j)
        EXPECT_NEAR(report.jointRadii[j], exact.jointRadii[j], 1e-12);
    // The smallest field value minus radius over every sphere of the robot, the base's included.
    const std::vector<Eigen::Isometry3d> poses = problem.robot->forwardKinematics(q);
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < problem.robot->linkCount(); ++k)
        for (const Shape &shape : problem.robot->links()[k].shapes)
            nearest = std::min(nearest, voxels.field().distance(poses[k] * shape.pose.translation()) - shape.size.x());
    EXPECT_EQ(report.clearance, nearest);
    EXPECT_EQ(voxels.clearance(state.get()), nearest);
    // Below the exact clearance (0.1675 m, the base sphere's): the field's cells reach past the box's faces.
    EXPECT_LT(report.clearance, exact.clearance);
    EXPECT_EQ(report.linkCount(), 0u);
}
