// A mesh robot against its primitive twin (issue 17): a UR5-sized six-joint arm whose links are boxes and
// cylinders, and the same arm with every link a triangle mesh of the same solid (boxes exactly, cylinders with 24
// segments), among boxes and a cylinder; and the primitive arm among the same obstacles given as meshes. Timed:
// the clearance query (full profile) and the state check, over a fixed set of random states.
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <ompl/base/SpaceInformation.h>

#include "burstar/collision/clearance_checker.h"
#include "burstar/problem/planning_problem.h"
#include "burstar/robot/robot_model.h"
#include "micro_meshes.h"

namespace burstar::micro
{
    namespace
    {
        Eigen::Isometry3d at(double x, double y, double z, double rx = 0.0)
        {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translation() = Eigen::Vector3d(x, y, z);
            pose.linear() = Eigen::AngleAxisd(rx, Eigen::Vector3d::UnitX()).toRotationMatrix();
            return pose;
        }

        std::shared_ptr<const Mesh> boxMesh(const Eigen::Vector3d &sides)
        {
            std::vector<Eigen::Vector3d> vertices;
            for (int corner = 0; corner < 8; ++corner)
                vertices.push_back(0.5 * Eigen::Vector3d((corner & 1) ? sides.x() : -sides.x(),
                                                         (corner & 2) ? sides.y() : -sides.y(),
                                                         (corner & 4) ? sides.z() : -sides.z()));
            std::vector<Mesh::Triangle> triangles;
            const auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d)
            {
                triangles.push_back({a, b, c});
                triangles.push_back({a, c, d});
            };
            quad(0, 2, 3, 1), quad(4, 5, 7, 6), quad(0, 1, 5, 4), quad(2, 6, 7, 3), quad(0, 4, 6, 2), quad(1, 3, 7, 5);
            return std::make_shared<const Mesh>(vertices, triangles);
        }

        std::shared_ptr<const Mesh> cylinderMesh(double radius, double length, std::uint32_t segments)
        {
            std::vector<Eigen::Vector3d> vertices;
            for (int end = 0; end < 2; ++end)
                for (std::uint32_t k = 0; k < segments; ++k)
                {
                    const double angle = 2.0 * M_PI * k / segments;
                    vertices.emplace_back(radius * std::cos(angle), radius * std::sin(angle),
                                          end ? 0.5 * length : -0.5 * length);
                }
            vertices.emplace_back(0.0, 0.0, -0.5 * length);
            vertices.emplace_back(0.0, 0.0, 0.5 * length);
            std::vector<Mesh::Triangle> triangles;
            for (std::uint32_t k = 0; k < segments; ++k)
            {
                const std::uint32_t next = (k + 1) % segments;
                triangles.push_back({k, next, segments + next});
                triangles.push_back({k, segments + next, segments + k});
                triangles.push_back({2 * segments, next, k});
                triangles.push_back({2 * segments + 1, segments + k, segments + next});
            }
            return std::make_shared<const Mesh>(vertices, triangles);
        }

        Shape box(const Eigen::Vector3d &sides, const Eigen::Isometry3d &pose, bool mesh)
        {
            return mesh ? Shape::triangleMesh(boxMesh(sides), pose) : Shape::box(sides, pose);
        }

        Shape cylinder(double radius, double length, const Eigen::Isometry3d &pose, bool mesh)
        {
            return mesh ? Shape::triangleMesh(cylinderMesh(radius, length, 24), pose)
                        : Shape::cylinder(radius, length, pose);
        }

        /// UR5 dimensions: base, shoulder, upper arm (0.425), forearm (0.39225), three wrist links.
        std::shared_ptr<const RobotModel> ur5(bool meshes)
        {
            const double half = M_PI / 2;
            std::vector<Link> links(7);
            std::vector<Joint> joints(6);
            const char *names[] = {"base", "shoulder", "upper_arm", "forearm", "wrist_1", "wrist_2", "wrist_3"};
            const Eigen::Isometry3d origins[] = {at(0, 0, 0),       at(0, 0, 0.089159), at(0, 0.13585, 0),
                                                 at(0, -0.1197, 0.425), at(0, 0, 0.39225), at(0, 0.093, 0),
                                                 at(0, 0, 0.09465)};
            const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(),
                                            Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()};
            const std::vector<Shape> shapes[] = {
                {cylinder(0.075, 0.08, at(0, 0, 0.04), meshes)},
                {cylinder(0.06, 0.12, at(0, 0.02, 0, half), meshes)},
                {box({0.09, 0.09, 0.425}, at(0, 0, 0.2125), meshes)},
                {cylinder(0.04, 0.39, at(0, 0, 0.196), meshes)},
                {cylinder(0.045, 0.11, at(0, 0, 0, half), meshes)},
                {cylinder(0.045, 0.11, at(0, 0, 0), meshes)},
                {box({0.06, 0.06, 0.06}, at(0, 0.04, 0), meshes)}};
            for (int k = 0; k < 7; ++k)
            {
                links[k].name = names[k];
                links[k].parent = k - 1;
                links[k].origin = origins[k];
                links[k].joint = k - 1;
                links[k].shapes = shapes[k];
                if (k > 0)
                    joints[k - 1] = {std::string(names[k]) + "_joint", JointType::Revolute, axes[k - 1], -3.14, 3.14, k};
            }
            return std::make_shared<const RobotModel>("ur5_like", links, joints);
        }

        Scene shelf(bool meshes)
        {
            Scene scene;
            scene.obstacles.push_back({"table", box({1.6, 1.6, 0.04}, at(0, 0, -0.03), meshes)});
            scene.obstacles.push_back({"shelf", box({0.3, 0.8, 0.03}, at(0.55, 0, 0.45), meshes)});
            scene.obstacles.push_back({"side", box({0.3, 0.03, 0.6}, at(0.55, 0.4, 0.3), meshes)});
            scene.obstacles.push_back({"back", box({0.03, 0.8, 0.9}, at(0.72, 0, 0.45), meshes)});
            scene.obstacles.push_back({"post", cylinder(0.05, 0.8, at(-0.45, 0.35, 0.4), meshes)});
            return scene;
        }

        struct MeshScenario
        {
            std::shared_ptr<ClearanceValidityChecker> checker;
            std::vector<std::vector<double>> states;
        };

        // 0: primitive arm, primitive scene; 1: mesh arm, primitive scene; 2: primitive arm, mesh scene.
        const MeshScenario &meshScenario(int variant)
        {
            static const std::vector<MeshScenario> variants = []
            {
                std::vector<MeshScenario> made;
                std::mt19937 random(17);
                std::uniform_real_distribution<double> angle(-3.0, 3.0);
                std::vector<std::vector<double>> states(500, std::vector<double>(6));
                for (auto &q : states)
                    for (double &v : q)
                        v = angle(random);
                for (int v = 0; v < 3; ++v)
                {
                    const auto robot = ur5(v == 1);
                    auto si = std::make_shared<ompl::base::SpaceInformation>(makeJointStateSpace(*robot));
                    auto checker = std::make_shared<ClearanceValidityChecker>(si, robot, shelf(v == 2));
                    made.push_back({checker, states});
                }
                return made;
            }();
            return variants[static_cast<std::size_t>(variant)];
        }

        void meshClearance(benchmark::State &state, int variant)
        {
            const MeshScenario &s = meshScenario(variant);
            ClearanceReport report;
            std::size_t i = 0;
            double sink = 0.0;
            for (auto _ : state)
            {
                s.checker->computeClearance(s.states[i].data(), report);
                sink += report.clearance;
                i = (i + 1) % s.states.size();
            }
            benchmark::DoNotOptimize(sink);
            state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
        }

        void meshStateCheck(benchmark::State &state, int variant)
        {
            const MeshScenario &s = meshScenario(variant);
            std::size_t i = 0, valid = 0;
            for (auto _ : state)
            {
                valid += s.checker->isCollisionFree(s.states[i].data());
                i = (i + 1) % s.states.size();
            }
            state.counters["valid_fraction"] = double(valid) / double(state.iterations());
            state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
        }
    }  // namespace

    void registerMeshBenchmarks(benchmark::IterationCount iterations)
    {
        const char *variants[] = {"UR5_primitives", "UR5_meshes", "UR5_mesh_scene"};
        for (int v = 0; v < 3; ++v)
        {
            const std::string prefix = std::string(variants[v]) + "/";
            for (auto *b : {benchmark::RegisterBenchmark((prefix + "Clearance").c_str(), meshClearance, v),
                            benchmark::RegisterBenchmark((prefix + "StateCheck").c_str(), meshStateCheck, v)})
                if (iterations > 0)
                    b->Iterations(iterations);
        }
    }
}  // namespace burstar::micro
