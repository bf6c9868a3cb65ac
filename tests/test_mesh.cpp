// The mesh value type (closedness, bounding sphere, inside test, distances, farthest point from a line) and the
// mesh files the loader reads (STL ASCII and binary, OBJ, COLLADA with units, up axis and node transforms).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "burstar/error.h"
#include "burstar/robot/mesh.h"
#include "burstar/robot/mesh_loader.h"
#include "expect_input_error.h"
#include "mesh_files.h"
#include "temporary_directory.h"

using namespace burstar;
using namespace burstar_test;

namespace
{
    const std::string kSharedDir = BURSTAR_SHARED_DIR;

    std::vector<Eigen::Vector3d> sortedVertices(std::vector<Eigen::Vector3d> vertices)
    {
        std::sort(vertices.begin(), vertices.end(), [](const Eigen::Vector3d &a, const Eigen::Vector3d &b) {
            return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
        });
        return vertices;
    }

    /// Exact distance from p to an axis-aligned box of half sides h at the origin (0 inside).
    double boxDistance(const Eigen::Vector3d &p, const Eigen::Vector3d &h)
    {
        return (p.cwiseAbs() - h).cwiseMax(0.0).norm();
    }
}  // namespace

TEST(Mesh, BoxIsClosedWithItsSmallestBall)
{
    const Mesh box = boxMesh({2.0, 1.0, 0.5}, {1.0, 2.0, 3.0}).mesh();
    EXPECT_TRUE(box.closed());
    EXPECT_EQ(box.vertices().size(), 8u);
    EXPECT_EQ(box.triangles().size(), 12u);
    // The smallest ball of a box is the one through its corners.
    EXPECT_NEAR(box.boundingSphere().radius, 0.5 * Eigen::Vector3d(2.0, 1.0, 0.5).norm(), 1e-12);
    EXPECT_LT((box.boundingSphere().centre - Eigen::Vector3d(1.0, 2.0, 3.0)).norm(), 1e-12);
    EXPECT_NEAR(box.originRadius(), Eigen::Vector3d(2.0, 2.5, 3.25).norm(), 1e-12);
    EXPECT_EQ(box.bounds().min(), Eigen::Vector3d(0.0, 1.5, 2.75));
}

TEST(Mesh, TriangleSoupIsWeldedAndStraysDropped)
{
    // An STL-like soup: every triangle with corners of its own, plus a vertex no triangle uses and a
    // triangle that names one vertex twice.
    const TriangleSoup box = boxMesh({1.0, 1.0, 1.0});
    TriangleSoup soup;
    for (const auto &t : box.triangles)
    {
        const auto first = static_cast<std::uint32_t>(soup.vertices.size());
        for (const std::uint32_t v : t)
            soup.vertices.push_back(box.vertices[v]);
        soup.triangles.push_back({first, first + 1, first + 2});
    }
    soup.vertices.emplace_back(50.0, 50.0, 50.0);
    soup.triangles.push_back({0, 0, 1});
    const Mesh mesh = soup.mesh();
    EXPECT_EQ(mesh.vertices().size(), 8u);
    EXPECT_EQ(mesh.triangles().size(), 12u);
    EXPECT_TRUE(mesh.closed());
    EXPECT_NEAR(mesh.boundingSphere().radius, 0.5 * std::sqrt(3.0), 1e-12);  // the stray vertex is gone
}

TEST(Mesh, ClosednessNeedsEveryEdgeTwiceInOppositeDirections)
{
    TriangleSoup open = boxMesh({1.0, 1.0, 1.0});
    open.triangles.pop_back();
    EXPECT_FALSE(open.mesh().closed());

    TriangleSoup fin = boxMesh({1.0, 1.0, 1.0});
    fin.vertices.emplace_back(0.0, 0.0, 3.0);
    fin.triangles.push_back({4, 5, 8});  // a third triangle on the edge between corners 4 and 5
    EXPECT_FALSE(fin.mesh().closed()) << "an edge shared by three triangles";
    EXPECT_FALSE(fin.mesh().contains(Eigen::Vector3d::Zero()));
}

TEST(Mesh, TrianglesAreTurnedToAgreeAndFaceOutwards)
{
    // A triangle facing inwards is turned round: the surface is still watertight.
    TriangleSoup flipped = boxMesh({1.0, 1.0, 1.0});
    std::swap(flipped.triangles[3][1], flipped.triangles[3][2]);
    const Mesh repaired = flipped.mesh();
    EXPECT_TRUE(repaired.closed());
    EXPECT_NEAR((TriangleSoup{repaired.vertices(), repaired.triangles()}.signedVolume()), 1.0, 1e-12);

    // All inside out: turned outwards.
    TriangleSoup inverted = notchedBlockMesh();
    for (auto &t : inverted.triangles)
        std::swap(t[1], t[2]);
    const Mesh outwards = inverted.mesh();
    EXPECT_TRUE(outwards.closed());
    EXPECT_NEAR((TriangleSoup{outwards.vertices(), outwards.triangles()}.signedVolume()), 2.5, 1e-12);

    // Double-sided faces, as OMPL.app's COLLADA files have them: each triangle twice, once per side.
    TriangleSoup twoSided = boxMesh({1.0, 1.0, 1.0});
    const std::size_t faces = twoSided.triangles.size();
    for (std::size_t t = 0; t < faces; ++t)
        twoSided.triangles.push_back({twoSided.triangles[t][0], twoSided.triangles[t][2], twoSided.triangles[t][1]});
    const Mesh single = twoSided.mesh();
    EXPECT_EQ(single.triangles().size(), faces);
    EXPECT_TRUE(single.closed());

    EXPECT_TRUE(cylinderMesh(0.1, 0.4, 24).mesh().closed());
    EXPECT_TRUE(notchedBlockMesh().mesh().closed());
    EXPECT_GT(notchedBlockMesh().signedVolume(), 0.0);
    EXPECT_NEAR(notchedBlockMesh().signedVolume(), 2.5, 1e-12);
}

TEST(Mesh, BadConstructionThrows)
{
    TriangleSoup soup = boxMesh({1.0, 1.0, 1.0});
    soup.vertices[2].y() = std::nan("");
    EXPECT_THROW(soup.mesh(), std::invalid_argument);
    soup = boxMesh({1.0, 1.0, 1.0});
    soup.triangles[4][1] = 8;
    EXPECT_THROW(soup.mesh(), std::invalid_argument);
    EXPECT_THROW(Mesh({}, {}), std::invalid_argument);
    EXPECT_THROW(Mesh({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()}, {{0, 1, 1}}), std::invalid_argument);
}

TEST(Mesh, ContainsMatchesTheSolidOfANonConvexMesh)
{
    const Mesh block = notchedBlockMesh().mesh();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> x(-0.5, 3.5), yz(-0.5, 1.5);
    int inside = 0;
    for (int i = 0; i < 20000; ++i)
    {
        const Eigen::Vector3d p(x(rng), yz(rng), yz(rng));
        // Points within 1e-9 of a face may go either way.
        const Eigen::Vector3d frac = p - p.array().round().matrix();
        const bool nearFace = (frac.cwiseAbs().array() < 1e-9).any() || std::abs(p.z() - 0.5) < 1e-9;
        if (nearFace)
            continue;
        ASSERT_EQ(block.contains(p), insideNotchedBlock(p)) << numbers(p);
        inside += insideNotchedBlock(p);
    }
    EXPECT_GT(inside, 2000);
    // Points whose first ray (the direction Mesh::contains tries first) runs through a vertex: that count is
    // unreliable, so another direction must decide.
    const Eigen::Vector3d firstRay = Eigen::Vector3d(0.5773, 0.6289, 0.5207).normalized();
    int checked = 0;
    for (const Eigen::Vector3d &vertex : block.vertices())
        for (const double back : {0.05, 0.2, 0.45})
        {
            const Eigen::Vector3d p = vertex - back * firstRay;
            const Eigen::Vector3d frac = p - p.array().round().matrix();
            if ((frac.cwiseAbs().array() < 1e-6).any() || std::abs(p.z() - 0.5) < 1e-6)
                continue;
            EXPECT_EQ(block.contains(p), insideNotchedBlock(p)) << numbers(p);
            ++checked;
        }
    EXPECT_GT(checked, 30);

    TriangleSoup open = boxMesh({1.0, 1.0, 1.0});
    open.triangles.pop_back();
    EXPECT_FALSE(open.mesh().contains(Eigen::Vector3d::Zero())) << "an open mesh bounds no solid";
}

TEST(Mesh, DistancesEqualTheBoxDistance)
{
    const Eigen::Vector3d half(0.3, 0.2, 0.1);
    const Mesh box = boxMesh(2.0 * half).mesh();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
    for (int i = 0; i < 2000; ++i)
    {
        const Eigen::Vector3d p(coordinate(rng), coordinate(rng), coordinate(rng));
        const double exact = boxDistance(p, half);
        EXPECT_NEAR(box.distanceToSolid(p), exact, 1e-12) << numbers(p);
        if (exact > 0.0)
            EXPECT_NEAR(box.surfaceDistance(p), exact, 1e-12);
        else  // inside: the surface is as far as the nearest face
            EXPECT_NEAR(box.surfaceDistance(p), (half - p.cwiseAbs()).minCoeff(), 1e-12);
    }
}

TEST(Mesh, FarthestFromLineIsTheFarthestVertex)
{
    // Many triangles, so that the tree prunes.
    const Mesh cylinder = cylinderMesh(0.05, 0.3, 200).mesh();
    std::mt19937 rng(9);
    std::normal_distribution<double> normal;
    for (int i = 0; i < 300; ++i)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.rotate(Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized());
        pose.translation() = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
        const Eigen::Vector3d a(normal(rng), normal(rng), normal(rng));
        const Eigen::Vector3d u = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
        double brute = 0.0;
        for (const Eigen::Vector3d &v : cylinder.vertices())
            brute = std::max(brute, (pose * v - a).cross(u).norm());
        EXPECT_NEAR(cylinder.farthestFromLine(pose, a, u), brute, 1e-12);
    }
}

class MeshFiles : public TemporaryDirectoryTest
{
protected:
    std::string path(const std::string &name) const { return (dir_ / name).string(); }
};

TEST_F(MeshFiles, EveryFormatGivesTheSameMesh)
{
    const TriangleSoup block = notchedBlockMesh();
    writeAsciiStl(path("a.stl"), block);
    writeBinaryStl(path("b.stl"), block);
    writeObj(path("c.obj"), block);
    writeCollada(path("d.dae"), block, -1.0, "Z_UP");
    const auto expected = sortedVertices(block.vertices);
    for (const std::string name : {"a.stl", "b.stl", "c.obj", "d.dae"})
    {
        SCOPED_TRACE(name);
        const auto mesh = loadMesh(path(name));
        EXPECT_EQ(mesh->triangles().size(), block.triangles.size());
        EXPECT_TRUE(mesh->closed()) << "corners repeated per triangle are merged";
        const auto vertices = sortedVertices(mesh->vertices());
        ASSERT_EQ(vertices.size(), expected.size());
        for (std::size_t i = 0; i < vertices.size(); ++i)
            EXPECT_LT((vertices[i] - expected[i]).norm(), 1e-6);  // STL and assimp hold floats
        // Orientation kept: the inside test agrees with the solid.
        EXPECT_TRUE(mesh->contains({0.5, 0.5, 0.75}));
        EXPECT_FALSE(mesh->contains({1.5, 0.5, 0.75}));
    }
}

TEST_F(MeshFiles, ScaleAppliesPerAxisAndAMirrorKeepsTheTrianglesOutwards)
{
    writeBinaryStl(path("box.stl"), boxMesh({1.0, 1.0, 1.0}, {1.0, 1.0, 1.0}));
    MeshFileOptions options;
    options.scale = {0.001, 2.0, 3.0};
    const auto scaled = loadMesh(path("box.stl"), options);
    EXPECT_LT((scaled->bounds().min() - Eigen::Vector3d(0.0005, 1.0, 1.5)).norm(), 1e-9);
    EXPECT_LT((scaled->bounds().max() - Eigen::Vector3d(0.0015, 3.0, 4.5)).norm(), 1e-9);
    EXPECT_TRUE(scaled->contains({0.001, 2.0, 3.0}));

    options.scale = {-1.0, 1.0, 1.0};
    const auto mirrored = loadMesh(path("box.stl"), options);
    EXPECT_TRUE(mirrored->closed());
    TriangleSoup soup{mirrored->vertices(), mirrored->triangles()};
    EXPECT_NEAR(soup.signedVolume(), 1.0, 1e-6);
    EXPECT_TRUE(mirrored->contains({-1.0, 1.0, 1.0}));

    options.scale = {1.0, 0.0, 1.0};
    expectInputError([&] { loadMesh(path("box.stl"), options); }, {"box.stl", "scale", "non-zero"});
}

TEST_F(MeshFiles, ColladaUnitsAreMetresAndTheUpAxisIsTheFilesOwnUnlessAsked)
{
    const TriangleSoup box = boxMesh({10.0, 20.0, 30.0}, {100.0, 200.0, 300.0});
    writeCollada(path("mm_z.dae"), box, 0.001, "Z_UP");
    writeCollada(path("mm_y.dae"), box, 0.001, "Y_UP");
    writeCollada(path("inch_x.dae"), box, 0.0254, "X_UP");
    const Eigen::Vector3d low(95.0, 190.0, 285.0), high(105.0, 210.0, 315.0);
    for (const std::string name : {"mm_z.dae", "mm_y.dae"})
    {
        const auto mesh = loadMesh(path(name));
        // COLLADA holds doubles, assimp floats.
        EXPECT_LT((mesh->bounds().min() - 0.001 * low).norm(), 1e-6) << name;
        EXPECT_LT((mesh->bounds().max() - 0.001 * high).norm(), 1e-6) << name;
    }
    const auto inches = loadMesh(path("inch_x.dae"));
    EXPECT_LT((inches->bounds().min() - 0.0254 * low).norm(), 1e-6);

    // assimp's own convention, which OMPL.app's problem files use: Z_UP turns into y up, (x, y, z) -> (x, z, -y).
    MeshFileOptions yUp;
    yUp.colladaUpAxisToY = true;
    const auto turned = loadMesh(path("mm_z.dae"), yUp);
    EXPECT_LT((turned->bounds().min() - 0.001 * Eigen::Vector3d(95.0, 285.0, -210.0)).norm(), 1e-6);
    EXPECT_LT((turned->bounds().max() - 0.001 * Eigen::Vector3d(105.0, 315.0, -190.0)).norm(), 1e-6);
    EXPECT_TRUE(turned->closed());
    EXPECT_TRUE(turned->contains(0.001 * Eigen::Vector3d(100.0, 300.0, -200.0)));
}

TEST_F(MeshFiles, ColladaNodeTransformsApplyAndMirrorsKeepTheOrientation)
{
    const TriangleSoup box = boxMesh({1.0, 2.0, 3.0});
    // Rotate 90 degrees about z, then move by (5, 0, 0); with unit cm.
    writeCollada(path("moved.dae"), box, 0.01, "Z_UP", "0 -1 0 5  1 0 0 0  0 0 1 0  0 0 0 1");
    const auto moved = loadMesh(path("moved.dae"));
    EXPECT_LT((moved->bounds().center() - Eigen::Vector3d(0.05, 0.0, 0.0)).norm(), 1e-6);
    EXPECT_LT((moved->bounds().sizes() - Eigen::Vector3d(0.02, 0.01, 0.03)).norm(), 1e-6);
    writeCollada(path("mirror.dae"), box, -1.0, "Z_UP", "-1 0 0 0  0 1 0 0  0 0 1 0  0 0 0 1");
    const auto mirrored = loadMesh(path("mirror.dae"));
    TriangleSoup soup{mirrored->vertices(), mirrored->triangles()};
    EXPECT_NEAR(soup.signedVolume(), 6.0, 1e-5);
}

TEST_F(MeshFiles, OmplAppWorldsFitTheirConfigsVolumeInAssimpsFrame)
{
    const std::string folder = kSharedDir + "/datasets/omplapp/3D";
    if (!std::ifstream(folder + "/Easy_env.dae"))
        GTEST_SKIP() << folder << " is not present";
    // Easy.cfg: volume.min = (14.46, -24.25, -504.86), volume.max = (457.96, 321.25, -72.86): the world's bounds
    // once its Z_UP file is turned y up, as OMPL.app (assimp's default) loads it.
    MeshFileOptions yUp;
    yUp.colladaUpAxisToY = true;
    const auto world = loadMesh(folder + "/Easy_env.dae", yUp);
    EXPECT_LT((world->bounds().min() - Eigen::Vector3d(14.4604492188, -24.25, -504.855102539)).norm(), 1e-3);
    EXPECT_LT((world->bounds().max() - Eigen::Vector3d(457.960449219, 321.25, -72.8550872803)).norm(), 1e-3);
    // As ROS reads it: the file's own coordinates, z up.
    const auto asStored = loadMesh(folder + "/Easy_env.dae");
    EXPECT_NEAR(asStored->bounds().min().z(), -24.25, 1e-3);
    for (const std::string name : {"Easy_robot", "Abstract_robot", "Home_robot", "Twistycool_robot"})
    {
        const auto robot = loadMesh(folder + "/" + name + ".dae");
        EXPECT_GT(robot->triangles().size(), 10u) << name;
        EXPECT_GT(robot->boundingSphere().radius, 0.0) << name;
        // Every face is in the file twice, once per side; counted once, the robots are closed solids.
        EXPECT_TRUE(robot->closed()) << name;
    }
    EXPECT_TRUE(loadMesh(folder + "/Home_env.dae")->closed());
    EXPECT_FALSE(asStored->closed()) << "Easy's world has edges of one triangle and edges of three";
}

TEST_F(MeshFiles, BadFilesAreInputErrorsNamingTheFile)
{
    expectInputError([&] { loadMesh(path("missing.stl")); }, {"missing.stl", "cannot read file"});
    expectInputError([&] { loadMesh(dir_.string()); }, {"cannot read file"});
    std::ofstream(path("empty.stl")).flush();
    expectInputError([&] { loadMesh(path("empty.stl")); }, {"empty.stl", "assimp"});
    std::ofstream(path("junk.stl")) << "hello world\n";
    expectInputError([&] { loadMesh(path("junk.stl")); }, {"junk.stl", "assimp"});
    std::ofstream(path("nothing.stl")) << "solid t\nendsolid t\n";
    expectInputError([&] { loadMesh(path("nothing.stl")); }, {"nothing.stl", "at least one triangle"});
    std::ofstream(path("nan.stl")) << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 0 0\n"
                                      "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
    expectInputError([&] { loadMesh(path("nan.stl")); }, {"nan.stl", "vertex 1", "finite", "nan"});
    std::ofstream(path("inf.obj")) << "v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n";
    expectInputError([&] { loadMesh(path("inf.obj")); }, {"inf.obj", "vertex 1", "finite"});
    std::ofstream(path("range.obj")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n";
    expectInputError([&] { loadMesh(path("range.obj")); }, {"range.obj", "index out of range"});
    std::ofstream(path("flat.obj")) << "v 0 0 0\nv 1 0 0\nf 1 2 2\n";
    expectInputError([&] { loadMesh(path("flat.obj")); }, {"flat.obj", "three distinct corners"});
}
