// Distances and contact with mesh geometry (issue 17, phase 2): robot mesh links against primitive obstacles and
// mesh obstacles against robot spheres and solids equal the distances to their primitive twins (within the
// triangulation's error); a shape inside a closed mesh is in collision, inside an open one it is not; self pairs
// with meshes; a UR5-like arm made of STL meshes plans among primitives and inline meshes with BurARAstar's
// defaults, and its path passes a dense check made here with FCL directly.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "burstar/collision/collision_scratch.h"
#include "burstar/collision/collision_world.h"
#include "burstar/planners/bur_arastar.h"
#include "burstar/problem/planning_problem.h"
#include "burstar/robot/robot_model.h"
#include "burstar/robot/urdf_loader.h"
#include "burstar/scene/scene.h"
#include "cli_runner.h"
#include "mesh_files.h"
#include "temporary_directory.h"

using namespace burstar;
using namespace burstar_test;
namespace ob = ompl::base;

namespace
{
    constexpr double kInf = std::numeric_limits<double>::infinity();

    Eigen::Isometry3d pose(double x, double y, double z, double rx = 0.0, double ry = 0.0, double rz = 0.0)
    {
        Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
        p.translation() = Eigen::Vector3d(x, y, z);
        p.linear() = (Eigen::AngleAxisd(rz, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(ry, Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(rx, Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
        return p;
    }

    std::shared_ptr<const Mesh> shared(const TriangleSoup &soup) { return std::make_shared<const Mesh>(soup.mesh()); }

    /// A three-joint arm (z, y, y) whose links l1, l2, l3 carry the given shapes; l1 and l3 are not adjacent.
    std::shared_ptr<const RobotModel> arm(const std::vector<Shape> &l1, const std::vector<Shape> &l2,
                                          const std::vector<Shape> &l3 = {})
    {
        std::vector<Link> links(4);
        std::vector<Joint> joints(3);
        links[0].name = "base";
        const char *names[] = {"l1", "l2", "l3"};
        const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY()};
        const Eigen::Isometry3d origins[] = {pose(0, 0, 0.1), pose(0, 0, 0.1), pose(0, 0, 0.4)};
        const std::vector<Shape> shapes[] = {l1, l2, l3};
        for (int j = 0; j < 3; ++j)
        {
            joints[j] = {std::string("j") + names[j], JointType::Revolute, axes[j], -3.0, 3.0, j + 1};
            links[j + 1].name = names[j];
            links[j + 1].parent = j;
            links[j + 1].origin = origins[j];
            links[j + 1].joint = j;
            links[j + 1].shapes = shapes[j];
        }
        return std::make_shared<const RobotModel>("arm", links, joints);
    }

    std::vector<std::array<double, 3>> randomStates(int count, unsigned seed)
    {
        std::mt19937 random(seed);
        std::uniform_real_distribution<double> angle(-3.0, 3.0);
        std::vector<std::array<double, 3>> states(count);
        for (auto &q : states)
            q = {angle(random), angle(random), angle(random)};
        return states;
    }

    double worldDistance(const CollisionWorld &world, const double *q)
    {
        CollisionScratch &scratch = CollisionWorld::threadScratch();
        world.prepare(q, scratch);
        return world.worldDistance(scratch).distance;
    }

    double selfDistance(const CollisionWorld &world, const double *q)
    {
        CollisionScratch &scratch = CollisionWorld::threadScratch();
        world.prepare(q, scratch);
        return world.selfDistance(scratch);
    }

    Scene sceneOf(const std::vector<Shape> &shapes)
    {
        Scene scene;
        for (std::size_t i = 0; i < shapes.size(); ++i)
            scene.obstacles.push_back({"o" + std::to_string(i), shapes[i]});
        return scene;
    }

    /// The box mesh with its +z face (two triangles) taken away: open.
    TriangleSoup openBox(const Eigen::Vector3d &sides)
    {
        TriangleSoup soup = boxMesh(sides);
        soup.triangles.erase(soup.triangles.begin() + 2, soup.triangles.begin() + 4);
        return soup;
    }
}  // namespace

TEST(MeshCollision, RobotMeshLinksMeasureLikeTheirPrimitiveTwins)
{
    // Boxes exactly, cylinders inscribed with 64 segments: the mesh lies inside the cylinder, by at most the
    // sagitta r (1 - cos(pi / 64)) radially.
    const double radius = 0.05, length = 0.3;
    const double sagitta = radius * (1.0 - std::cos(M_PI / 64));
    const Eigen::Vector3d sides(0.08, 0.06, 0.3);
    const auto primitive = arm({Shape::box(sides, pose(0, 0, 0.2))}, {Shape::cylinder(radius, length, pose(0, 0, 0.15))});
    const auto meshes = arm({Shape::triangleMesh(shared(boxMesh(sides)), pose(0, 0, 0.2))},
                            {Shape::triangleMesh(shared(cylinderMesh(radius, length, 64)), pose(0, 0, 0.15))});
    struct Case
    {
        const char *name;
        Scene scene;
        double tolerance;  // besides the sagitta
    };
    const std::vector<Case> cases = {
        // Sphere-triangle and sphere-box are closed forms in FCL.
        {"spheres", sceneOf({Shape::sphere(0.1, pose(0.2, 0.05, 0.35)), Shape::sphere(0.05, pose(-0.2, -0.25, 0.3))}),
         1e-9},
        // Triangle-box and box-box go through GJK (libccd, tolerance 1e-8).
        {"boxes and a cylinder",
         sceneOf({Shape::box({0.1, 0.6, 0.4}, pose(0.3, 0, 0.3, 0.3, 0.2, 0.1)),
                  Shape::cylinder(0.06, 0.8, pose(-0.25, 0.15, 0.3, 0.5, 0, 0))}),
         2e-4}};
    for (const Case &c : cases)
    {
        const CollisionWorld a(primitive, c.scene), b(meshes, c.scene);
        int contacts = 0, near = 0;
        for (const auto &q : randomStates(1500, 11))
        {
            const double exact = worldDistance(a, q.data());
            const double measured = worldDistance(b, q.data());
            // Inscribed: never nearer than the primitive, farther by at most the sagitta.
            ASSERT_GE(measured, exact - c.tolerance) << c.name;
            ASSERT_LE(measured, exact + sagitta + c.tolerance) << c.name;
            CollisionScratch &scratch = CollisionWorld::threadScratch();
            if (exact > sagitta + c.tolerance || exact <= 0.0)
                ASSERT_EQ(b.contact(q.data(), scratch, false), exact <= 0.0) << c.name;
            contacts += exact <= 0.0;
            near += exact > 0.0 && exact < 0.05;
        }
        EXPECT_GT(contacts, 20) << c.name;
        EXPECT_GT(near, 20) << c.name;
    }
}

TEST(MeshCollision, MeshObstaclesMeasureLikeTheirPrimitiveTwinsAgainstRobotSpheres)
{
    // A sphere robot (several spheres per link) against a rotated box and its mesh, and against the closed,
    // non-convex notched block (scaled) and the union of the three boxes it is made of.
    std::vector<Shape> upper, fore;
    for (int s = 0; s < 4; ++s)
    {
        upper.push_back(Shape::sphere(0.04, pose(0, 0, 0.1 * s)));
        fore.push_back(Shape::sphere(0.03, pose(0, 0, 0.08 * s)));
    }
    const auto robot = arm(upper, fore);
    const Eigen::Isometry3d boxPose = pose(0.35, 0.05, 0.35, 0.4, -0.3, 0.2);
    const Eigen::Vector3d sides(0.12, 0.5, 0.3);
    const double scale = 0.2;
    TriangleSoup block = notchedBlockMesh();
    for (Eigen::Vector3d &v : block.vertices)
        v *= scale;
    const Eigen::Isometry3d blockPose = pose(-0.4, -0.1, 0.2, 0, 0, 0.5);
    const auto part = [&](double x0, double x1, double z1)
    {
        const Eigen::Vector3d centre(0.5 * (x0 + x1), 0.5, 0.5 * z1);
        return Shape::box(scale * Eigen::Vector3d(x1 - x0, 1.0, z1), blockPose * Eigen::Translation3d(scale * centre));
    };
    const Scene primitives =
        sceneOf({Shape::box(sides, boxPose), part(0, 1, 1), part(1, 2, 0.5), part(2, 3, 1)});
    const Scene meshes =
        sceneOf({Shape::triangleMesh(shared(boxMesh(sides)), boxPose), Shape::triangleMesh(shared(block), blockPose)});
    const CollisionWorld a(robot, primitives), b(robot, meshes);
    int contacts = 0;
    for (const auto &q : randomStates(3000, 5))
    {
        const double exact = worldDistance(a, q.data());
        ASSERT_NEAR(worldDistance(b, q.data()), exact, 1e-9);
        CollisionScratch &scratch = CollisionWorld::threadScratch();
        ASSERT_EQ(b.contact(q.data(), scratch, false), exact <= 0.0);
        contacts += exact <= 0.0;
    }
    EXPECT_GT(contacts, 50);
    // Sphere robots keep their single-joint sweeps against meshes.
    EXPECT_TRUE(b.canSweep(0));
    EXPECT_FALSE(b.hasGjkPairs());
}

TEST(MeshCollision, AShapeInsideAClosedMeshCollidesInsideAnOpenOneItDoesNot)
{
    const Eigen::Vector3d room(1.0, 1.0, 1.0);
    const std::vector<Shape> kinds = {Shape::sphere(0.03, pose(0, 0, 0.1)),
                                      Shape::box({0.04, 0.04, 0.1}, pose(0, 0, 0.1)),
                                      Shape::cylinder(0.03, 0.1, pose(0, 0, 0.1)),
                                      Shape::triangleMesh(shared(boxMesh({0.04, 0.04, 0.1})), pose(0, 0, 0.1))};
    const std::array<double, 3> q{0.3, 0.2, -0.4};
    for (std::size_t k = 0; k < kinds.size(); ++k)
    {
        // The robot's only geometry sits near the first joint, well inside the 1 m box around the origin.
        const auto robot = arm({kinds[k]}, {});
        const CollisionWorld closed(robot, sceneOf({Shape::triangleMesh(shared(boxMesh(room)), pose(0, 0, 0.2))}));
        const CollisionWorld open(robot, sceneOf({Shape::triangleMesh(shared(openBox(room)), pose(0, 0, 0.2))}));
        CollisionScratch &scratch = CollisionWorld::threadScratch();
        EXPECT_TRUE(closed.contact(q.data(), scratch, false)) << k;
        EXPECT_EQ(worldDistance(closed, q.data()), 0.0) << k;
        // Surfaces only: the open box's walls are about 0.4 m away.
        EXPECT_FALSE(open.contact(q.data(), scratch, false)) << k;
        EXPECT_GT(worldDistance(open, q.data()), 0.3) << k;
    }
    // And the other way round: an obstacle inside a closed robot mesh.
    const auto hollow = arm({Shape::triangleMesh(shared(boxMesh({0.3, 0.3, 0.3})), pose(0, 0, 0.2))}, {});
    const std::array<double, 3> zero{0.0, 0.0, 0.0};
    for (const Shape &obstacle : {Shape::sphere(0.02, pose(0.01, 0, 0.31)), Shape::box({0.03, 0.03, 0.03}, pose(0, 0, 0.3)),
                                  Shape::triangleMesh(shared(cylinderMesh(0.02, 0.05, 12)), pose(0, 0.02, 0.3))})
    {
        const CollisionWorld world(hollow, sceneOf({obstacle}));
        CollisionScratch &scratch = CollisionWorld::threadScratch();
        EXPECT_TRUE(world.contact(zero.data(), scratch, false)) << shapeTypeName(obstacle.type);
        EXPECT_EQ(worldDistance(world, zero.data()), 0.0) << shapeTypeName(obstacle.type);
    }
    // The containment test visits each connected part: a robot mesh of two boxes, one of them inside.
    TriangleSoup twoParts = boxMesh({0.04, 0.04, 0.04}, Eigen::Vector3d(0, 0, 0));
    const TriangleSoup far = boxMesh({0.04, 0.04, 0.04}, Eigen::Vector3d(0, 0, 2.0));
    for (const auto &t : far.triangles)
        twoParts.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
    twoParts.vertices.insert(twoParts.vertices.end(), far.vertices.begin(), far.vertices.end());
    const auto split = arm({Shape::triangleMesh(shared(twoParts), pose(0, 0, 0.1))}, {});
    for (const Eigen::Vector3d &room : {Eigen::Vector3d(0, 0, 0.2), Eigen::Vector3d(0, 0, 2.2)})
    {
        const CollisionWorld world(split, sceneOf({Shape::triangleMesh(shared(boxMesh({0.5, 0.5, 0.5})),
                                                                         pose(room.x(), room.y(), room.z()))}));
        CollisionScratch &scratch = CollisionWorld::threadScratch();
        EXPECT_TRUE(world.contact(zero.data(), scratch, false)) << room.z();
        EXPECT_EQ(worldDistance(world, zero.data()), 0.0) << room.z();
    }
}

TEST(MeshCollision, SelfPairsWithMeshesMeasureLikeTheirPrimitiveTwins)
{
    // The third link folds back onto the first (the pair l1-l3 is not adjacent).
    const Eigen::Vector3d sides(0.06, 0.06, 0.25);
    const Eigen::Isometry3d at = pose(0, 0, 0.15);
    const auto primitive = arm({Shape::box(sides, at)}, {Shape::sphere(0.03, pose(0, 0, 0.2))}, {Shape::box(sides, at)});
    const auto meshes = arm({Shape::triangleMesh(shared(boxMesh(sides)), at)}, {Shape::sphere(0.03, pose(0, 0, 0.2))},
                            {Shape::triangleMesh(shared(boxMesh(sides)), at)});
    ASSERT_FALSE(meshes->selfCollisionPairs().empty());
    // Mesh-mesh distances are exact (triangle pairs); box-box ones are GJK's (libccd), which over-estimates. The
    // reference: the smallest closed-form distance from a grid of points on one box's surface to the other box,
    // an upper bound on the true distance and above it by at most half the grid's diagonal.
    const int grid = 24;
    const double slack = 0.5 * std::hypot(sides.z() / grid, sides.x() / grid) + 1e-9;
    const auto sampledDistance = [&](const std::array<double, 3> &q)
    {
        const std::vector<Eigen::Isometry3d> poses = primitive->forwardKinematics(std::vector<double>(q.begin(), q.end()));
        const Eigen::Isometry3d a = poses[1] * at, b = poses[3] * at;
        double best = kInf;
        for (int axis = 0; axis < 3; ++axis)
            for (int side = -1; side <= 1; side += 2)
                for (int i = 0; i <= grid; ++i)
                    for (int k = 0; k <= grid; ++k)
                    {
                        Eigen::Vector3d local;
                        local[axis] = 0.5 * side * sides[axis];
                        local[(axis + 1) % 3] = (i / double(grid) - 0.5) * sides[(axis + 1) % 3];
                        local[(axis + 2) % 3] = (k / double(grid) - 0.5) * sides[(axis + 2) % 3];
                        const Eigen::Vector3d inB = b.inverse() * (a * local);
                        best = std::min(best, (inB.cwiseAbs() - 0.5 * sides).cwiseMax(0.0).norm());
                    }
        return best;
    };
    const CollisionWorld a(primitive, Scene{}), b(meshes, Scene{});
    const auto spheresOnly = arm({Shape::box(sides, at)}, {}, {Shape::sphere(0.05, pose(0, 0, 0.3))});
    const auto meshAndSpheres =
        arm({Shape::triangleMesh(shared(boxMesh(sides)), at)}, {}, {Shape::sphere(0.05, pose(0, 0, 0.3))});
    const CollisionWorld c(spheresOnly, Scene{}), d(meshAndSpheres, Scene{});
    int contacts = 0, measuredPairs = 0;
    for (const auto &q : randomStates(3000, 23))
    {
        const double measured = selfDistance(b, q.data());
        CollisionScratch &scratch = CollisionWorld::threadScratch();
        const bool touching = a.contact(q.data(), scratch, true);
        ASSERT_EQ(b.contact(q.data(), scratch, true), touching);
        ASSERT_EQ(measured <= 0.0, touching);
        ASSERT_LE(measured, selfDistance(a, q.data()) + 1e-6);
        contacts += touching;
        if (!touching && measured < 0.2)
        {
            const double reference = sampledDistance(q);
            ASSERT_LE(measured, reference + 1e-9);
            ASSERT_GE(measured, reference - slack);
            ++measuredPairs;
        }
        // Sphere against the box mesh: closed forms on both sides.
        ASSERT_NEAR(selfDistance(d, q.data()), selfDistance(c, q.data()), 1e-9);
    }
    EXPECT_GT(contacts, 20);
    EXPECT_GT(measuredPairs, 20);

    // A sphere of one link wholly inside the closed mesh of another collides.
    const auto nested = arm({Shape::triangleMesh(shared(boxMesh({0.5, 0.5, 0.5})), pose(0, 0, 0.1))}, {},
                            {Shape::sphere(0.02, pose(0, 0, -0.4 + 0.05))});
    const CollisionWorld world(nested, Scene{});
    const std::array<double, 3> zero{0.0, 0.0, 0.0};
    CollisionScratch &scratch = CollisionWorld::threadScratch();
    EXPECT_TRUE(world.contact(zero.data(), scratch, true));
    EXPECT_EQ(selfDistance(world, zero.data()), 0.0);
}

namespace
{
    // ---- A UR5-like arm made of STL meshes ----
    const double kUr5Pi = 3.14159265358979323846;

    std::string urLink(const std::string &name, const std::string &file, const std::string &scale,
                       const std::string &xyz, const std::string &rpy)
    {
        return "<link name=\"" + name + "\"><collision><origin xyz=\"" + xyz + "\" rpy=\"" + rpy +
               "\"/><geometry><mesh filename=\"" + file + "\"" + (scale.empty() ? "" : " scale=\"" + scale + "\"") +
               "/></geometry></collision></link>\n";
    }

    std::string urJoint(const std::string &name, const std::string &parent, const std::string &child,
                        const std::string &xyz, const std::string &axis)
    {
        return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" +
               child + "\"/><origin xyz=\"" + xyz + "\" rpy=\"0 0 0\"/><axis xyz=\"" + axis +
               "\"/><limit lower=\"-3.14\" upper=\"3.14\" effort=\"1\" velocity=\"1\"/></joint>\n";
    }

    /// UR5 dimensions (d1 0.089159, a2 0.425, a3 0.39225, d4 0.10915, d5 0.09465, d6 0.0823), links as meshes:
    /// unit cylinders and boxes scaled in the URDF, and a wrist written at its size.
    std::string ur5Urdf()
    {
        const std::string h = std::to_string(kUr5Pi / 2);
        return "<?xml version=\"1.0\"?>\n<robot name=\"ur5_meshes\">\n" +
               urLink("base_link", "meshes/unit_cylinder.stl", "0.075 0.075 0.08", "0 0 0.04", "0 0 0") +
               urLink("shoulder_link", "meshes/unit_cylinder.stl", "0.06 0.06 0.12", "0 0.02 0", h + " 0 0") +
               urLink("upper_arm_link", "meshes/unit_box.stl", "0.09 0.09 0.425", "0 0 0.2125", "0 0 0") +
               urLink("forearm_link", "meshes/unit_cylinder.stl", "0.04 0.04 0.39", "0 0 0.196", "0 0 0") +
               urLink("wrist_1_link", "meshes/wrist.stl", "", "0 0 0", h + " 0 0") +
               urLink("wrist_2_link", "meshes/wrist.stl", "", "0 0 0", "0 0 0") +
               urLink("wrist_3_link", "meshes/unit_box.stl", "0.06 0.06 0.06", "0 0.04 0", "0 0 0") +
               urJoint("shoulder_pan_joint", "base_link", "shoulder_link", "0 0 0.089159", "0 0 1") +
               urJoint("shoulder_lift_joint", "shoulder_link", "upper_arm_link", "0 0.13585 0", "0 1 0") +
               urJoint("elbow_joint", "upper_arm_link", "forearm_link", "0 -0.1197 0.425", "0 1 0") +
               urJoint("wrist_1_joint", "forearm_link", "wrist_1_link", "0 0 0.39225", "0 1 0") +
               urJoint("wrist_2_joint", "wrist_1_link", "wrist_2_link", "0 0.093 0", "0 0 1") +
               urJoint("wrist_3_joint", "wrist_2_link", "wrist_3_link", "0 0 0.09465", "0 1 0") + "</robot>\n";
    }

    /// Primitives and inline meshes: a table, a post, a ball, a wall written as a box mesh (rotated) and the
    /// notched block as a mesh.
    std::string ur5Scene()
    {
        std::string wallVertices, wallTriangles;
        const TriangleSoup wall = boxMesh({0.12, 0.5, 0.45});
        for (const Eigen::Vector3d &v : wall.vertices)
            wallVertices += (wallVertices.empty() ? "" : ", ") + std::string("[") + std::to_string(v.x()) + ", " +
                            std::to_string(v.y()) + ", " + std::to_string(v.z()) + "]";
        for (const auto &t : wall.triangles)
            wallTriangles += (wallTriangles.empty() ? "" : ", ") + std::string("{vertex_indices: [") +
                             std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]) + "]}";
        std::string blockVertices, blockTriangles;
        const TriangleSoup block = notchedBlockMesh();
        for (const Eigen::Vector3d &v : block.vertices)
            blockVertices += (blockVertices.empty() ? "" : ", ") + std::string("{x: ") + std::to_string(0.15 * v.x()) +
                             ", y: " + std::to_string(0.15 * v.y()) + ", z: " + std::to_string(0.15 * v.z()) + "}";
        for (const auto &t : block.triangles)
            blockTriangles += (blockTriangles.empty() ? "" : ", ") + std::string("[") + std::to_string(t[0]) + ", " +
                              std::to_string(t[1]) + ", " + std::to_string(t[2]) + "]";
        return "name: ur5_mixed\nworld:\n  collision_objects:\n"
               "    - id: table\n      primitives: [{type: box, dimensions: [1.6, 1.6, 0.04]}]\n"
               "      primitive_poses: [{position: [0, 0, -0.03]}]\n"
               "    - id: post\n      primitives: [{type: cylinder, dimensions: [0.6, 0.05]}]\n"
               "      primitive_poses: [{position: [-0.45, 0.35, 0.3]}]\n"
               "    - id: ball\n      primitives: [{type: sphere, dimensions: [0.08]}]\n"
               "      primitive_poses: [{position: [0.1, -0.55, 0.7]}]\n"
               "    - id: wall\n      meshes: [{vertices: [" +
               wallVertices + "], triangles: [" + wallTriangles +
               "]}]\n      mesh_poses: [{position: [0.62, 0.0, 0.25], orientation: [0, 0, 0.0998, 0.995]}]\n"
               "    - id: block\n      meshes: [{vertices: [" +
               blockVertices + "], triangles: [" + blockTriangles +
               "]}]\n      mesh_poses: [{position: [-0.3, -0.45, 0.0]}]\n";
    }

    using FclGeometryPtr = std::shared_ptr<fcl::CollisionGeometryd>;

    /// The test's own FCL geometry of a shape, built here (not by the checker).
    FclGeometryPtr testGeometry(const Shape &shape)
    {
        FclGeometryPtr geometry;
        switch (shape.type)
        {
            case ShapeType::Sphere:
                geometry = std::make_shared<fcl::Sphered>(shape.size.x());
                break;
            case ShapeType::Box:
                geometry = std::make_shared<fcl::Boxd>(shape.size);
                break;
            case ShapeType::Cylinder:
                geometry = std::make_shared<fcl::Cylinderd>(shape.size.x(), shape.size.y());
                break;
            case ShapeType::Mesh:
            {
                auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
                std::vector<fcl::Triangle> triangles;
                for (const auto &t : shape.mesh->triangles())
                    triangles.emplace_back(t[0], t[1], t[2]);
                model->beginModel();
                model->addSubModel(shape.mesh->vertices(), triangles);
                model->endModel();
                geometry = model;
                break;
            }
        }
        geometry->computeLocalAABB();
        return geometry;
    }

    bool fclTouch(const FclGeometryPtr &a, const Eigen::Isometry3d &poseA, const FclGeometryPtr &b,
                  const Eigen::Isometry3d &poseB)
    {
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        return fcl::collide(a.get(), poseA, b.get(), poseB, request, result) > 0;
    }

    /// The independent check of a UR5 path: FCL collide on the test's own geometry, every 0.2 degree of joint
    /// motion, against every obstacle and over the robot's self-collision pairs; plus containment in the closed
    /// mesh obstacles by their analytic solids (a wall box, the notched block).
    class IndependentUr5Check
    {
    public:
        explicit IndependentUr5Check(const PlanningProblem &problem) : robot_(*problem.robot)
        {
            for (const Obstacle &obstacle : problem.scene.obstacles)
                obstacles_.emplace_back(testGeometry(obstacle.shape), obstacle.shape.pose);
            linkGeometry_.resize(robot_.linkCount());
            for (std::size_t k = 0; k < robot_.linkCount(); ++k)
                for (const Shape &shape : robot_.links()[k].shapes)
                    linkGeometry_[k].emplace_back(testGeometry(shape), &shape);
            wallPose_ = problem.scene.obstacles[3].shape.pose;
            blockPose_ = problem.scene.obstacles[4].shape.pose;
        }

        bool collides(const std::vector<double> &q) const
        {
            const std::vector<Eigen::Isometry3d> poses = robot_.forwardKinematics(q);
            for (std::size_t k = 0; k < robot_.linkCount(); ++k)
                for (const auto &[geometry, shape] : linkGeometry_[k])
                {
                    const Eigen::Isometry3d at = poses[k] * shape->pose;
                    for (const auto &[obstacle, obstaclePose] : obstacles_)
                        if (fclTouch(geometry, at, obstacle, obstaclePose))
                            return true;
                    if (insideSolid(at * shape->mesh->vertices()[0]))
                        return true;
                }
            for (const auto &[a, b] : robot_.selfCollisionPairs())
                for (const auto &[ga, sa] : linkGeometry_[a])
                    for (const auto &[gb, sb] : linkGeometry_[b])
                        if (fclTouch(ga, poses[a] * sa->pose, gb, poses[b] * sb->pose))
                            return true;
            return false;
        }

        /// Checks every straight joint-space segment of the path; returns the number of states checked.
        std::size_t checkPath(const std::vector<std::vector<double>> &path) const
        {
            const double step = 0.2 * kUr5Pi / 180.0;
            std::size_t checked = 0;
            for (std::size_t s = 0; s + 1 < path.size(); ++s)
            {
                const std::vector<double> &a = path[s], &b = path[s + 1];
                double longest = 0.0;
                for (int j = 0; j < 6; ++j)
                    longest = std::max(longest, std::abs(b[j] - a[j]));
                const int count = std::max(1, static_cast<int>(std::ceil(longest / step)));
                for (int i = 0; i <= count; ++i)
                {
                    std::vector<double> q(6);
                    for (int j = 0; j < 6; ++j)
                        q[j] = a[j] + (b[j] - a[j]) * i / count;
                    EXPECT_FALSE(collides(q)) << "path segment " << s << " sample " << i << " of " << count;
                    if (collides(q))
                        return checked;
                    ++checked;
                }
            }
            return checked;
        }

    private:
        bool insideSolid(const Eigen::Vector3d &p) const
        {
            const Eigen::Vector3d w = wallPose_.inverse() * p;
            const bool inWall = std::abs(w.x()) < 0.06 && std::abs(w.y()) < 0.25 && std::abs(w.z()) < 0.225;
            return inWall || insideNotchedBlock((blockPose_.inverse() * p) / 0.15);
        }

        const RobotModel &robot_;
        std::vector<std::pair<FclGeometryPtr, Eigen::Isometry3d>> obstacles_;
        std::vector<std::vector<std::pair<FclGeometryPtr, const Shape *>>> linkGeometry_;
        Eigen::Isometry3d wallPose_, blockPose_;
    };

    const std::string kUr5Joints[] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                      "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
    const std::vector<double> kUr5Start = {-1.0, 0.9, 0.7, 0.0, 0.0, 0.0};
    const std::vector<double> kUr5Goal = {1.0, 0.9, 0.7, 0.5, 0.0, 0.0};

    /// The "path" of burstar plan's JSON: an array of arrays of numbers.
    std::vector<std::vector<double>> jsonPath(const std::string &json)
    {
        std::vector<std::vector<double>> path;
        const std::size_t key = json.find("\"path\"");
        if (key == std::string::npos)
            return path;
        std::size_t i = json.find('[', key) + 1;
        while (i < json.size())
        {
            while (i < json.size() && (json[i] == ' ' || json[i] == ',' || json[i] == '\n'))
                ++i;
            if (json[i] == ']')
                break;
            if (json[i] != '[')
                return {};
            const std::size_t close = json.find(']', i);
            std::istringstream numbers(json.substr(i + 1, close - i - 1));
            std::vector<double> state;
            std::string number;
            while (std::getline(numbers, number, ','))
                state.push_back(std::stod(number));
            path.push_back(state);
            i = close + 1;
        }
        return path;
    }

    class Ur5Meshes : public TemporaryDirectoryTest
    {
    protected:
        std::string path(const std::string &relative) const { return (dir_ / relative).string(); }

        /// Writes the meshes, the URDF, the scene and the request into the test's directory.
        void writeProblem() const
        {
            std::filesystem::create_directories(path("meshes"));
            writeBinaryStl(path("meshes/unit_cylinder.stl"), cylinderMesh(1.0, 1.0, 24));
            writeAsciiStl(path("meshes/unit_box.stl"), boxMesh({1.0, 1.0, 1.0}));
            writeBinaryStl(path("meshes/wrist.stl"), cylinderMesh(0.045, 0.11, 20));
            std::ofstream(path("ur5.urdf")) << ur5Urdf();
            std::ofstream(path("scene.yaml")) << ur5Scene();
            std::string request = "group_name: manipulator\nstart_state:\n  joint_state:\n    name: [";
            for (int j = 0; j < 6; ++j)
                request += std::string(j ? ", " : "") + kUr5Joints[j];
            request += "]\n    position: [";
            for (int j = 0; j < 6; ++j)
                request += (j ? ", " : "") + std::to_string(kUr5Start[j]);
            request += "]\ngoal_constraints:\n  - joint_constraints:\n";
            for (int j = 0; j < 6; ++j)
                request += "      - {joint_name: " + kUr5Joints[j] + ", position: " + std::to_string(kUr5Goal[j]) +
                           ", tolerance_above: 0, tolerance_below: 0}\n";
            std::ofstream(path("request.yaml")) << request;
        }
    };
}  // namespace

TEST_F(Ur5Meshes, PlansAmongPrimitivesAndInlineMeshesAndThePathPassesADenseFclCheck)
{
    writeProblem();
    const std::vector<double> &start = kUr5Start, &goal = kUr5Goal;
    PlanningProblem problem = loadPlanningProblem(path("ur5.urdf"), "", path("scene.yaml"), path("request.yaml"));
    const RobotModel &robot = *problem.robot;
    for (const Link &link : robot.links())
        for (const Shape &shape : link.shapes)
            ASSERT_EQ(shape.type, ShapeType::Mesh) << link.name;
    ASSERT_EQ(robot.dof(), 6u);
    ASSERT_TRUE(problem.checker->isCollisionFree(start.data()));
    ASSERT_TRUE(problem.checker->isCollisionFree(goal.data()));
    // The straight joint-space line is blocked: the arm has to find its way around the wall.
    {
        bool blocked = false;
        std::vector<double> q(6);
        for (int i = 0; i <= 200 && !blocked; ++i)
        {
            for (int j = 0; j < 6; ++j)
                q[j] = start[j] + (goal[j] - start[j]) * i / 200.0;
            blocked = !problem.checker->isCollisionFree(q.data());
        }
        ASSERT_TRUE(blocked);
    }

    auto planner = std::make_shared<BurARAstar>(problem.setup->getSpaceInformation());
    problem.setup->setPlanner(planner);
    ASSERT_EQ(problem.setup->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);

    ompl::geometric::PathGeometric &solution = problem.setup->getSolutionPath();
    ASSERT_GE(solution.getStateCount(), 2u);
    std::vector<std::vector<double>> path;
    for (const ob::State *state : solution.getStates())
    {
        const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
        path.emplace_back(v, v + 6);
    }
    EXPECT_GT(IndependentUr5Check(problem).checkPath(path), 100u);
    for (int j = 0; j < 6; ++j)
        EXPECT_NEAR(path.back()[j], goal[j], 1e-9);
}

TEST_F(Ur5Meshes, TheCommandLinePlansTheMeshArmAndItsPathPassesTheSameCheck)
{
    writeProblem();
    const CliResult run = runCliIn(dir_.string(), {"plan", "--robot", "ur5.urdf", "--scene", "scene.yaml",
                                                   "--request", "request.yaml", "--time", "60", "--json", "out.json"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const std::string json = readWholeFile(path("out.json"));
    EXPECT_NE(json.find("\"solved\": true"), std::string::npos) << json;
    const std::vector<std::vector<double>> waypoints = jsonPath(json);
    ASSERT_GE(waypoints.size(), 2u) << json;
    for (int j = 0; j < 6; ++j)
    {
        EXPECT_NEAR(waypoints.front()[j], kUr5Start[j], 1e-9);
        EXPECT_NEAR(waypoints.back()[j], kUr5Goal[j], 1e-9);
    }
    const PlanningProblem problem =
        loadPlanningProblem(path("ur5.urdf"), "", path("scene.yaml"), path("request.yaml"));
    EXPECT_GT(IndependentUr5Check(problem).checkPath(waypoints), 100u);
}
