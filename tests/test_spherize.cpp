// The sphere covering of meshes (coverMesh) and burstar spherize: every vertex, every point of every triangle and,
// for closed meshes, every point of the solid lies in the union of the spheres; the certified slack bounds how far
// any point of the spheres reaches beyond the mesh; the written URDF keeps the guarantee in the link frames.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "burstar/error.h"
#include "burstar/robot/mesh_loader.h"
#include "burstar/robot/robot_model.h"
#include "burstar/robot/sphere_cover.h"
#include "burstar/robot/spherize.h"
#include "burstar/robot/urdf_loader.h"
#include "cli_runner.h"
#include "mesh_files.h"
#include "temporary_directory.h"

using namespace burstar;
using namespace burstar_test;

namespace
{
    bool inUnion(const std::vector<BoundingSphere> &spheres, const Eigen::Vector3d &p, double margin = 0.0)
    {
        return std::any_of(spheres.begin(), spheres.end(),
                           [&](const BoundingSphere &s) { return (p - s.centre).norm() <= s.radius + margin; });
    }

    /// Uniform random points on each triangle (and its corners and edge midpoints).
    std::vector<Eigen::Vector3d> surfacePoints(const Mesh &mesh, std::mt19937 &rng, int perTriangle)
    {
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::vector<Eigen::Vector3d> points;
        for (const auto &t : mesh.triangles())
        {
            const Eigen::Vector3d &a = mesh.vertices()[t[0]], &b = mesh.vertices()[t[1]], &c = mesh.vertices()[t[2]];
            points.insert(points.end(), {a, b, c, 0.5 * (a + b), 0.5 * (b + c), 0.5 * (a + c)});
            for (int i = 0; i < perTriangle; ++i)
            {
                double u = unit(rng), v = unit(rng);
                if (u + v > 1.0)
                {
                    u = 1.0 - u;
                    v = 1.0 - v;
                }
                points.push_back(a + u * (b - a) + v * (c - a));
            }
        }
        return points;
    }

    /// Checks the covering guarantee and the slack bound of cover on mesh.
    void expectCovered(const Mesh &mesh, const SphereCover &cover, const std::string &what)
    {
        SCOPED_TRACE(what);
        ASSERT_FALSE(cover.spheres.empty());
        EXPECT_EQ(cover.solid, mesh.closed());
        for (const Eigen::Vector3d &v : mesh.vertices())
            ASSERT_TRUE(inUnion(cover.spheres, v)) << "vertex " << numbers(v);
        std::mt19937 rng(17);
        const int perTriangle = std::max(4, static_cast<int>(20000 / mesh.triangles().size()));
        for (const Eigen::Vector3d &p : surfacePoints(mesh, rng, perTriangle))
            ASSERT_TRUE(inUnion(cover.spheres, p)) << "surface point " << numbers(p);
        if (mesh.closed())
        {
            std::uniform_real_distribution<double> x(mesh.bounds().min().x(), mesh.bounds().max().x());
            std::uniform_real_distribution<double> y(mesh.bounds().min().y(), mesh.bounds().max().y());
            std::uniform_real_distribution<double> z(mesh.bounds().min().z(), mesh.bounds().max().z());
            int inside = 0;
            for (int i = 0; i < 20000; ++i)
            {
                const Eigen::Vector3d p(x(rng), y(rng), z(rng));
                if (!mesh.contains(p))
                    continue;
                ++inside;
                ASSERT_TRUE(inUnion(cover.spheres, p)) << "interior point " << numbers(p);
            }
            EXPECT_GT(inside, 1000);
        }
        // Random points of the spheres (surface and inside) are never farther from the mesh than the bound.
        EXPECT_LE(cover.slackAtLeast, cover.slackAtMost);
        std::normal_distribution<double> normal;
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        double farthest = 0.0;
        for (const BoundingSphere &s : cover.spheres)
            for (int i = 0; i < 200; ++i)
            {
                const Eigen::Vector3d u = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
                const Eigen::Vector3d p = s.centre + s.radius * (i % 2 ? 1.0 : std::cbrt(unit(rng))) * u;
                farthest = std::max(farthest, mesh.closed() ? mesh.distanceToSolid(p) : mesh.surfaceDistance(p));
            }
        EXPECT_LE(farthest, cover.slackAtMost + 1e-12);
        EXPECT_GT(farthest, 0.5 * cover.slackAtLeast) << "the bound is reached, roughly";
    }

    TriangleSoup openBox()
    {
        TriangleSoup box = boxMesh({0.2, 0.1, 0.1});
        box.triangles.resize(10);  // no +x face
        return box;
    }
}  // namespace

TEST(SphereCover, CoversBoxesCylindersAndANonConvexSolid)
{
    const Mesh box = boxMesh({0.3, 0.2, 0.1}, {0.1, 0.0, 0.5}).mesh();
    const Mesh cylinder = cylinderMesh(0.05, 0.4, 48).mesh();
    TriangleSoup small = notchedBlockMesh();
    for (auto &v : small.vertices)
        v *= 0.1;
    const Mesh block = small.mesh();
    for (const std::size_t count : {1u, 6u, 32u})
    {
        SphereCoverOptions options;
        options.maxSpheres = count;
        for (const auto &[name, mesh] : {std::pair<const char *, const Mesh *>{"box", &box},
                                         {"cylinder", &cylinder}, {"notched block", &block}})
        {
            const SphereCover cover = coverMesh(*mesh, options);
            EXPECT_LE(cover.spheres.size(), count) << name;
            expectCovered(*mesh, cover, std::string(name) + " with " + std::to_string(count) + " spheres");
        }
    }
}

TEST(SphereCover, OpenMeshesHaveTheirSurfaceCovered)
{
    const Mesh open = openBox().mesh();
    ASSERT_FALSE(open.closed());
    TriangleSoup square;
    square.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    square.addQuad(0, 1, 2, 3);
    const Mesh flat = square.mesh();
    for (const std::size_t count : {1u, 12u})
    {
        SphereCoverOptions options;
        options.maxSpheres = count;
        expectCovered(open, coverMesh(open, options), "open box, " + std::to_string(count));
        expectCovered(flat, coverMesh(flat, options), "square, " + std::to_string(count));
    }
}

TEST(SphereCover, MoreSpheresReachLessFarAndAToleranceIsMet)
{
    const Mesh cylinder = cylinderMesh(0.05, 0.4, 48).mesh();
    SphereCoverOptions few, many;
    few.maxSpheres = 3;
    many.maxSpheres = 40;
    const SphereCover coarse = coverMesh(cylinder, few), fine = coverMesh(cylinder, many);
    EXPECT_LT(fine.slackAtMost, 0.6 * coarse.slackAtMost);

    SphereCoverOptions tolerance;
    tolerance.tolerance = 0.01;
    tolerance.maxSpheres = 500;
    const SphereCover met = coverMesh(cylinder, tolerance);
    EXPECT_LE(met.slackAtMost, 0.01);
    expectCovered(cylinder, met, "cylinder within 1 cm");

    tolerance.maxSpheres = 2;
    EXPECT_THROW(coverMesh(cylinder, tolerance), std::runtime_error);
    SphereCoverOptions none;
    none.maxSpheres = 0;
    EXPECT_THROW(coverMesh(cylinder, none), std::invalid_argument);
    none.maxSpheres = 4;
    none.tolerance = -1.0;
    EXPECT_THROW(coverMesh(cylinder, none), std::invalid_argument);
}

class Spherize : public TemporaryDirectoryTest
{
protected:
    std::string path(const std::string &relative) const { return (dir_ / relative).string(); }

    /// A two-joint arm: a box mesh base, a scaled cylinder mesh with an offset origin, a notched block (open
    /// mesh) hand beside a primitive sphere, and a visual mesh that is never read.
    std::string writeArm()
    {
        std::filesystem::create_directories(path("meshes"));
        writeBinaryStl(path("meshes/base.stl"), boxMesh({0.3, 0.3, 0.1}));
        writeAsciiStl(path("meshes/upper.stl"), cylinderMesh(0.05, 0.2, 32));
        TriangleSoup hand = notchedBlockMesh();
        hand.triangles.pop_back();
        writeObj(path("meshes/hand.obj"), hand);
        const std::string urdf = path("arm.urdf");
        std::ofstream(urdf)
            << "<?xml version=\"1.0\"?>\n<robot name=\"arm\">\n"
               "<link name=\"base\"><visual><geometry><mesh filename=\"meshes/missing.dae\"/></geometry></visual>"
               "<collision><geometry><mesh filename=\"meshes/base.stl\"/></geometry></collision></link>\n"
               "<link name=\"upper\"><collision name=\"tube\"><origin xyz=\"0 0.02 0.2\" rpy=\"0.3 0.2 0.1\"/>"
               "<geometry><mesh filename=\"meshes/upper.stl\" scale=\"1 1 2\"/></geometry></collision></link>\n"
               "<link name=\"hand\"><collision><origin xyz=\"0.1 0 0\"/><geometry><sphere radius=\"0.02\"/>"
               "</geometry></collision><collision><origin xyz=\"0 0 0.05\" rpy=\"0 0 1\"/><geometry>"
               "<mesh filename=\"meshes/hand.obj\" scale=\"0.05 0.05 0.05\"/></geometry></collision></link>\n"
               "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"upper\"/>"
               "<origin xyz=\"0 0 0.05\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"1\" "
               "velocity=\"1\"/></joint>\n"
               "<joint name=\"j2\" type=\"revolute\"><parent link=\"upper\"/><child link=\"hand\"/>"
               "<origin xyz=\"0 0 0.45\"/><axis xyz=\"0 1 0\"/><limit lower=\"-2\" upper=\"2\" effort=\"1\" "
               "velocity=\"1\"/></joint>\n</robot>\n";
        return urdf;
    }
};

TEST_F(Spherize, TheWrittenSpheresHoldEveryMeshInItsLinkFrame)
{
    const std::string urdf = writeArm();
    SpherizeOptions options;
    options.cover.maxSpheres = 10;
    const SpherizedRobot result = spherizeRobot(urdf, options);
    ASSERT_EQ(result.meshes.size(), 3u);
    EXPECT_EQ(result.meshes[2].link, "hand");
    EXPECT_EQ(result.meshes[2].collision, 1u);
    EXPECT_FALSE(result.meshes[2].cover.solid) << "the hand's mesh is open";
    EXPECT_NE(result.urdf.find("meshes/missing.dae"), std::string::npos) << "visual elements are kept";
    EXPECT_NE(result.urdf.find("beyond it"), std::string::npos) << "each mesh's slack is noted";

    std::ofstream(path("arm_spheres.urdf")) << result.urdf;
    const auto spheres = loadRobot(path("arm_spheres.urdf"));
    const auto meshes = loadRobot(urdf);
    ASSERT_EQ(spheres->linkCount(), meshes->linkCount());
    std::size_t sphereCount = 0;
    for (const Link &link : spheres->links())
        for (const Shape &shape : link.shapes)
        {
            EXPECT_EQ(shape.type, ShapeType::Sphere) << link.name;
            ++sphereCount;
        }
    EXPECT_EQ(sphereCount, 1 + result.meshes[0].cover.spheres.size() + result.meshes[1].cover.spheres.size() +
                               result.meshes[2].cover.spheres.size());

    // At random configurations every point of every mesh (vertices and triangle samples, in the world) lies
    // in a sphere of its link; the radii were written rounded outwards, so no margin is needed.
    std::mt19937 rng(23);
    for (int trial = 0; trial < 5; ++trial)
    {
        std::vector<double> q;
        for (const Joint &joint : meshes->joints())
            q.push_back(std::uniform_real_distribution<double>(joint.lower, joint.upper)(rng));
        const auto meshPoses = meshes->forwardKinematics(q);
        const auto spherePoses = spheres->forwardKinematics(q);
        for (std::size_t k = 0; k < meshes->linkCount(); ++k)
        {
            std::vector<BoundingSphere> world;
            for (const Shape &shape : spheres->links()[k].shapes)
                world.push_back({spherePoses[k] * shape.pose.translation(), shape.size.x()});
            for (const Shape &shape : meshes->links()[k].shapes)
            {
                if (shape.type != ShapeType::Mesh)
                    continue;
                for (const Eigen::Vector3d &p : surfacePoints(*shape.mesh, rng, 3))
                    ASSERT_TRUE(inUnion(world, meshPoses[k] * shape.pose * p))
                        << meshes->links()[k].name << " " << numbers(p);
            }
        }
    }
}

TEST_F(Spherize, TheToolWritesTheUrdfAndReportsEachMesh)
{
    const std::string urdf = writeArm();
    const CliResult result =
        runCliIn(dir_.string(), {"spherize", urdf, "--out", "out.urdf", "--tolerance", "0.02"}, 120.0);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const auto lines = linesOf(result.out);
    ASSERT_EQ(lines.size(), 4u) << result.out;
    EXPECT_NE(lines[0].find("link 'base' collision 0 'meshes/base.stl' (12 triangles, closed: solid covered)"),
              std::string::npos)
        << lines[0];
    EXPECT_NE(lines[2].find("open: surface covered"), std::string::npos) << lines[2];
    EXPECT_NE(lines[3].find("3 meshes replaced by"), std::string::npos) << lines[3];
    const auto robot = loadRobot(path("out.urdf"));
    EXPECT_EQ(robot->dof(), 2u);

    // Without --out the URDF goes to stdout and the report to stderr.
    const CliResult piped = runCliIn(dir_.string(), {"spherize", urdf, "--max-spheres", "2"}, 120.0);
    ASSERT_EQ(piped.exitCode, 0) << piped.err;
    EXPECT_NE(piped.out.find("<robot name=\"arm\">"), std::string::npos);
    EXPECT_EQ(linesOf(piped.err).size(), 4u) << piped.err;

    for (const auto &[arguments, code, named] :
         std::vector<std::tuple<std::vector<std::string>, int, std::string>>{
             {{"spherize", urdf, "--max-spheres", "0"}, 1, "--max-spheres"},
             {{"spherize", urdf, "--tolerance", "-1"}, 1, "--tolerance"},
             {{"spherize", urdf, "--tolerance", "0.0001", "--max-spheres", "3"}, 1, "link 'base' collision mesh"},
             {{"spherize"}, 2, "missing the URDF"},
             {{"spherize", "missing.urdf"}, 1, "missing.urdf"}})
    {
        const CliResult bad = runCliIn(dir_.string(), arguments, 120.0);
        EXPECT_EQ(bad.exitCode, code) << bad.err;
        EXPECT_NE(bad.err.find(named), std::string::npos) << bad.err;
        EXPECT_EQ(linesOf(bad.err).size(), 1u) << bad.err;
    }
}
