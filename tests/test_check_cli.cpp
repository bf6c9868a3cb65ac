// `burstar check` end to end: the starts and goals of the paper's six scenarios are valid, and the printed clearance
// equals an independent sphere-box computation over the URDF's spheres; bad input and usage give the right exits.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "burstar/scene/scene.h"
#include "../src/cli/json.h"

namespace
{
    const std::string kConfigs = std::string(BURSTAR_SOURCE_DIR) + "/configs/";

    struct RunResult
    {
        int exitCode;
        std::string out, err;
    };

    std::string readFile(const std::string &path)
    {
        std::ifstream in(path);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

    RunResult runCli(const std::string &arguments)
    {
        // ctest runs the tests of this file as parallel processes: one file per process.
        const std::string errPath =
            ::testing::TempDir() + "burstar_check_stderr_" + std::to_string(getpid()) + ".txt";
        const std::string command = std::string(BURSTAR_CLI) + " " + arguments + " 2>" + errPath;
        RunResult result{-1, "", ""};
        FILE *pipe = popen(command.c_str(), "r");
        if (!pipe)
            return result;
        char buffer[4096];
        std::size_t n;
        while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0)
            result.out.append(buffer, n);
        const int status = pclose(pipe);
        result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        result.err = readFile(errPath);
        std::remove(errPath.c_str());
        return result;
    }

    // ---- A small JSON reader, enough for the command's output ------------------------------------------------

    struct Json
    {
        enum Kind
        {
            Null,
            Bool,
            Number,
            String,
            Array,
            Object
        } kind{Null};
        bool boolean{false};
        double number{0.0};
        std::string text;
        std::vector<Json> items;
        std::map<std::string, Json> members;

        bool has(const std::string &key) const { return kind == Object && members.count(key) > 0; }
        const Json &operator[](const std::string &key) const { return members.at(key); }
    };

    class JsonReader
    {
    public:
        explicit JsonReader(const std::string &text) : text_(text) {}

        Json document()
        {
            Json value = parse();
            skipSpace();
            if (position_ != text_.size())
                throw std::runtime_error("trailing text at " + std::to_string(position_));
            return value;
        }

    private:
        void skipSpace()
        {
            while (position_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[position_])))
                ++position_;
        }
        char peek()
        {
            skipSpace();
            if (position_ >= text_.size())
                throw std::runtime_error("unexpected end");
            return text_[position_];
        }
        void expect(char c)
        {
            if (peek() != c)
                throw std::runtime_error(std::string("expected '") + c + "' at " + std::to_string(position_));
            ++position_;
        }
        bool literal(const char *word)
        {
            const std::size_t length = std::char_traits<char>::length(word);
            if (text_.compare(position_, length, word) != 0)
                return false;
            position_ += length;
            return true;
        }
        std::string string()
        {
            expect('"');
            std::string out;
            while (position_ < text_.size() && text_[position_] != '"')
            {
                char c = text_[position_++];
                if (c == '\\')
                {
                    const char escaped = text_.at(position_++);
                    switch (escaped)
                    {
                        case 'n':
                            c = '\n';
                            break;
                        case 't':
                            c = '\t';
                            break;
                        case 'u':
                            c = static_cast<char>(std::stoi(text_.substr(position_, 4), nullptr, 16));
                            position_ += 4;
                            break;
                        default:
                            c = escaped;
                    }
                }
                out += c;
            }
            expect('"');
            return out;
        }
        Json parse()
        {
            Json value;
            const char c = peek();
            if (c == '{')
            {
                value.kind = Json::Object;
                ++position_;
                if (peek() == '}')
                {
                    ++position_;
                    return value;
                }
                do
                {
                    const std::string key = string();
                    expect(':');
                    value.members[key] = parse();
                } while (peek() == ',' && ++position_);
                expect('}');
            }
            else if (c == '[')
            {
                value.kind = Json::Array;
                ++position_;
                if (peek() == ']')
                {
                    ++position_;
                    return value;
                }
                do
                    value.items.push_back(parse());
                while (peek() == ',' && ++position_);
                expect(']');
            }
            else if (c == '"')
            {
                value.kind = Json::String;
                value.text = string();
            }
            else if (literal("true"))
            {
                value.kind = Json::Bool;
                value.boolean = true;
            }
            else if (literal("false"))
                value.kind = Json::Bool;
            else if (literal("null"))
                value.kind = Json::Null;
            else
            {
                std::size_t used = 0;
                value.kind = Json::Number;
                value.number = std::stod(text_.substr(position_), &used);
                position_ += used;
            }
            return value;
        }

        const std::string &text_;
        std::size_t position_{0};
    };

    Json parseJson(const std::string &text) { return JsonReader(text).document(); }

    // ---- Independent model of a planar arm, read from the URDF text -------------------------------------------

    struct Sphere
    {
        Eigen::Vector3d centre;  // in the link frame
        double radius;
    };
    struct PlanarModel
    {
        std::vector<std::string> linkNames;             // file order; parents come first in these files
        std::map<std::string, std::vector<Sphere>> spheres;
        struct Revolute
        {
            std::string parent, child;
            Eigen::Vector3d origin;
        };
        std::vector<Revolute> joints;  // file order = chain order
        std::map<std::string, std::pair<std::string, Eigen::Vector3d>> fixed;  // child -> parent, origin
    };

    Eigen::Vector3d parseVector(const std::string &text)
    {
        std::istringstream in(text);
        Eigen::Vector3d v;
        in >> v.x() >> v.y() >> v.z();
        return v;
    }

    PlanarModel readPlanarUrdf(const std::string &path)
    {
        const std::string xml = readFile(path);
        PlanarModel model;
        const std::regex linkPattern(R"re(<link\s+name="([^"]+)"\s*>([\s\S]*?)</link>)re");
        const std::regex collisionPattern(R"re(<collision[^>]*>([\s\S]*?)</collision>)re");
        const std::regex radiusPattern(R"re(<sphere\s+radius="([^"]+)")re");
        const std::regex originPattern(R"re(<origin\s+xyz="([^"]+)"(\s+rpy="([^"]+)")?)re");
        for (std::sregex_iterator link(xml.begin(), xml.end(), linkPattern), end; link != end; ++link)
        {
            const std::string name = (*link)[1];
            const std::string body = (*link)[2];
            model.linkNames.push_back(name);
            for (std::sregex_iterator c(body.begin(), body.end(), collisionPattern); c != end; ++c)
            {
                const std::string collision = (*c)[1];
                std::smatch radius, origin;
                if (!std::regex_search(collision, radius, radiusPattern))
                    throw std::runtime_error("a collision element that is not a sphere in " + path);
                std::regex_search(collision, origin, originPattern);
                model.spheres[name].push_back({parseVector(origin[1]), std::stod(radius[1])});
            }
        }
        const std::regex jointPattern(R"re(<joint\s+name="[^"]+"\s+type="([a-z]+)"\s*>([\s\S]*?)</joint>)re");
        const std::regex parentPattern(R"re(<parent\s+link="([^"]+)")re");
        const std::regex childPattern(R"re(<child\s+link="([^"]+)")re");
        for (std::sregex_iterator joint(xml.begin(), xml.end(), jointPattern), end; joint != end; ++joint)
        {
            const std::string type = (*joint)[1];
            const std::string body = (*joint)[2];
            std::smatch parent, child, origin;
            std::regex_search(body, parent, parentPattern);
            std::regex_search(body, child, childPattern);
            std::regex_search(body, origin, originPattern);
            if (origin[3].matched && parseVector(origin[3]).norm() != 0.0)
                throw std::runtime_error("this reference handles joint origins without rotation only");
            if (type == "revolute")
                model.joints.push_back({parent[1], child[1], parseVector(origin[1])});
            else
                model.fixed[child[1]] = {parent[1], parseVector(origin[1])};
        }
        return model;
    }

    // Per-link distance of the arm's spheres to the scene's boxes, and its minimum: every joint turns about z.
    std::map<std::string, double> linkDistances(const PlanarModel &model, const burstar::Scene &scene,
                                                const std::vector<double> &q)
    {
        std::map<std::string, Eigen::Isometry3d> frames;
        frames[model.linkNames.front()] = Eigen::Isometry3d::Identity();
        for (std::size_t j = 0; j < model.joints.size(); ++j)
        {
            const auto &joint = model.joints[j];
            frames[joint.child] = frames.at(joint.parent) * Eigen::Translation3d(joint.origin) *
                                  Eigen::AngleAxisd(q[j], Eigen::Vector3d::UnitZ());
        }
        for (const auto &[child, attachment] : model.fixed)
            frames[child] = frames.at(attachment.first) * Eigen::Translation3d(attachment.second);

        std::map<std::string, double> distances;
        for (const auto &[link, spheres] : model.spheres)
        {
            double best = std::numeric_limits<double>::infinity();
            for (const Sphere &sphere : spheres)
            {
                const Eigen::Vector3d centre = frames.at(link) * sphere.centre;
                for (const burstar::Obstacle &obstacle : scene.obstacles)
                {
                    EXPECT_EQ(obstacle.shape.type, burstar::ShapeType::Box);
                    const Eigen::Vector3d local = obstacle.shape.pose.inverse() * centre;
                    double squared = 0.0;
                    for (int axis = 0; axis < 3; ++axis)
                    {
                        const double outside = std::max(std::abs(local[axis]) - 0.5 * obstacle.shape.size[axis], 0.0);
                        squared += outside * outside;
                    }
                    best = std::min(best, std::sqrt(squared) - sphere.radius);
                }
            }
            distances[link] = std::max(best, 0.0);
        }
        return distances;
    }

    std::string joinState(const std::vector<double> &q, const char *separator)
    {
        std::ostringstream out;
        out.precision(17);
        for (std::size_t i = 0; i < q.size(); ++i)
            out << (i ? separator : "") << q[i];
        return out.str();
    }

    std::vector<double> requestState(const burstar::PlanRequest &request, const PlanarModel &model, bool goal)
    {
        std::vector<double> q;
        for (const auto &joint : model.joints)
        {
            const std::string name = "joint" + joint.child.substr(4);  // link3 is moved by joint3 in these files
            if (goal)
            {
                for (const auto &constraint : request.goal)
                    if (constraint.joint == name)
                        q.push_back(constraint.position);
            }
            else
            {
                for (std::size_t i = 0; i < request.startNames.size(); ++i)
                    if (request.startNames[i] == name)
                        q.push_back(request.startPositions[i]);
            }
        }
        return q;
    }

    std::string robotOption(int dof)
    {
        return "--robot " + kConfigs + "robots/planar_" + std::to_string(dof) + "dof/planar_" + std::to_string(dof) +
               "dof.urdf";
    }
    std::string scenePath(int dof, int number)
    {
        return kConfigs + "scenarios/planar_" + std::to_string(dof) + "dof/scene000" + std::to_string(number) + ".yaml";
    }
}  // namespace

TEST(CheckCli, StartsAndGoalsOfThePaperScenariosAreValidWithTheExactClearance)
{
    int checked = 0;
    for (int dof : {2, 7})
    {
        const std::string urdf =
            kConfigs + "robots/planar_" + std::to_string(dof) + "dof/planar_" + std::to_string(dof) + "dof.urdf";
        const PlanarModel model = readPlanarUrdf(urdf);
        ASSERT_EQ(model.joints.size(), static_cast<std::size_t>(dof));
        for (int number = 1; number <= 3; ++number)
        {
            const burstar::Scene scene = burstar::loadScene(scenePath(dof, number));
            const burstar::PlanRequest request = burstar::loadRequest(
                kConfigs + "scenarios/planar_" + std::to_string(dof) + "dof/request000" + std::to_string(number) +
                ".yaml");
            for (bool goal : {false, true})
            {
                const std::vector<double> q = requestState(request, model, goal);
                ASSERT_EQ(q.size(), static_cast<std::size_t>(dof));
                const std::string label = std::to_string(dof) + "DoF scene " + std::to_string(number) +
                                          (goal ? " goal" : " start");
                // Both separators, and a leading minus sign in the value.
                const RunResult run = runCli("check " + robotOption(dof) + " --scene " + scenePath(dof, number) +
                                             " --state '" + joinState(q, goal ? ", " : ",") + "'");
                ASSERT_EQ(run.exitCode, 0) << label << ": " << run.err;
                const Json json = parseJson(run.out);
                ASSERT_TRUE(json.has("valid") && json["valid"].kind == Json::Bool) << run.out;
                ASSERT_TRUE(json.has("clearance") && json["clearance"].kind == Json::Number) << run.out;
                ASSERT_TRUE(json.has("links") && json["links"].kind == Json::Array) << run.out;
                ASSERT_TRUE(json.has("radii") && json["radii"].kind == Json::Array) << run.out;
                EXPECT_TRUE(json["valid"].boolean) << label;

                const std::map<std::string, double> expected = linkDistances(model, scene, q);
                double minimum = std::numeric_limits<double>::infinity();
                for (const auto &[link, distance] : expected)
                    minimum = std::min(minimum, distance);
                EXPECT_NEAR(json["clearance"].number, minimum, 1e-4) << label;
                EXPECT_GT(json["clearance"].number, 0.0) << label;

                ASSERT_EQ(json["links"].items.size(), expected.size()) << "links with geometry only";
                for (const Json &link : json["links"].items)
                {
                    ASSERT_EQ(link["name"].kind, Json::String);
                    ASSERT_EQ(expected.count(link["name"].text), 1u) << link["name"].text;
                    ASSERT_EQ(link["distance"].kind, Json::Number);
                    EXPECT_NEAR(link["distance"].number, expected.at(link["name"].text), 1e-4) << label;
                }
                ASSERT_EQ(json["radii"].items.size(), static_cast<std::size_t>(dof));
                for (const Json &radius : json["radii"].items)
                    EXPECT_GT(radius.number, 0.0);
                ++checked;
            }
        }
    }
    EXPECT_EQ(checked, 12);
}

TEST(CheckCli, EmptyWorldPrintsNullForInfinity)
{
    const std::string scene = ::testing::TempDir() + "burstar_empty_scene_" + std::to_string(getpid()) + ".yaml";
    std::ofstream(scene) << "name: empty\nworld:\n  collision_objects: []\n";
    const RunResult run = runCli("check " + robotOption(2) + " --scene " + scene + " --state=-0.5,1");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const Json json = parseJson(run.out);
    EXPECT_EQ(json["clearance"].kind, Json::Null);
    for (const Json &link : json["links"].items)
        EXPECT_EQ(link["distance"].kind, Json::Null);
    EXPECT_TRUE(json["valid"].boolean);
}

TEST(CheckCli, InvalidStatesAreReportedNotRejected)
{
    // The 2-DoF arm straight through the box at (0, 0.3) of scene 1.
    const RunResult run = runCli("check " + robotOption(2) + " --scene " + scenePath(2, 1) + " --state 1.5707963,0");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const Json json = parseJson(run.out);
    EXPECT_FALSE(json["valid"].boolean);
    EXPECT_LE(json["clearance"].number, 0.0);
}

TEST(CheckCli, BadStateIsAnInputErrorNamingTheOption)
{
    const std::string base = "check " + robotOption(7) + " --scene " + scenePath(7, 3);
    for (const std::string &state : {"0,0,0", "0,0,0,0,0,0,0,0", "0,0,0,x,0,0,0", "''", "0,0,0,0,0,0,nan"})
    {
        const RunResult run = runCli(base + " --state " + state);
        EXPECT_EQ(run.exitCode, 1) << state;
        EXPECT_NE(run.err.find("--state"), std::string::npos) << run.err;
        EXPECT_NE(run.err.find('7'), std::string::npos) << "names the expected count: " << run.err;
        EXPECT_TRUE(run.out.empty()) << run.out;
    }
}

TEST(CheckCli, UsageErrorsExitWithTwo)
{
    const std::string files = robotOption(7) + " --scene " + scenePath(7, 3);
    RunResult run = runCli("check " + files + " --state 0,0,0,0,0,0,0 --bogus 1");
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.err.find("--bogus"), std::string::npos) << run.err;
    run = runCli("check " + files);
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.err.find("--state"), std::string::npos) << run.err;
    run = runCli("check " + robotOption(7) + " --state 0,0,0,0,0,0,0");
    EXPECT_EQ(run.exitCode, 2);
    run = runCli("check " + files + " --state");
    EXPECT_EQ(run.exitCode, 2);

    run = runCli("check --help");
    EXPECT_EQ(run.exitCode, 0);
    EXPECT_NE(run.out.find("--robot"), std::string::npos);
    EXPECT_NE(run.out.find("--state"), std::string::npos);
}

TEST(CheckCli, VoxelPrintsTheAuthorsFieldClearanceBesideTheExactOne)
{
    // The 2-DoF start of scene 1: the field's cells reach past the box's faces, so its clearance is lower.
    const std::string request = kConfigs + "scenarios/planar_2dof/request0001.yaml";
    const RunResult run = runCli("check " + robotOption(2) + " --scene " + scenePath(2, 1) +
                                 " --state 0.5,-0.3 --voxel --request " + request);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const Json json = parseJson(run.out);
    const Json &voxel = json["voxel"];
    EXPECT_TRUE(voxel["valid"].boolean);
    EXPECT_LT(voxel["clearance"].number, json["clearance"].number);
    EXPECT_GT(voxel["clearance"].number, json["clearance"].number - 0.035);
    ASSERT_EQ(voxel["workspace"].items.size(), 6u);
    EXPECT_EQ(voxel["workspace"].items[0].number, -1.0);
    EXPECT_EQ(voxel["workspace"].items[5].number, 1.0);
    EXPECT_EQ(voxel["voxel_size"].number, 0.02);
    // The authors' planar radii equal the axis radii on the planar arm.
    ASSERT_EQ(json["authors_radii"].items.size(), 2u);
    for (std::size_t j = 0; j < 2; ++j)
        EXPECT_NEAR(json["authors_radii"].items[j].number, json["radii"].items[j].number, 1e-12);

    // Without --voxel there is no voxel block; the field's options need --voxel; a bad box prints nothing.
    EXPECT_EQ(parseJson(runCli("check " + robotOption(2) + " --scene " + scenePath(2, 1) + " --state 0.5,-0.3").out)
                  .members.count("voxel"),
              0u);
    RunResult bad = runCli("check " + robotOption(2) + " --scene " + scenePath(2, 1) + " --state 0.5,-0.3 --request " +
                           request);
    EXPECT_EQ(bad.exitCode, 2) << bad.err;
    bad = runCli("check " + robotOption(2) + " --scene " + scenePath(2, 1) +
                 " --state 0.5,-0.3 --voxel --workspace 1,2");
    EXPECT_EQ(bad.exitCode, 1) << bad.err;
    EXPECT_NE(bad.err.find("--workspace"), std::string::npos) << bad.err;
    EXPECT_TRUE(bad.out.empty()) << bad.out;
}

TEST(CheckCli, MissingFilesAreInputErrors)
{
    const RunResult run = runCli("check --robot /nonexistent.urdf --scene " + scenePath(7, 3) + " --state 0");
    EXPECT_EQ(run.exitCode, 1) << run.err;
    EXPECT_NE(run.err.find("/nonexistent.urdf"), std::string::npos) << run.err;
}

TEST(JsonWriter, WritesNestedValuesThatReadBack)
{
    std::ostringstream out;
    burstar::cli::JsonWriter json(out);
    json.beginObject()
        .member("name", "a \"quoted\"\\ name\n\x01")
        .member("pi", 3.141592653589793)
        .member("tiny", 1e-300)
        .member("inf", std::numeric_limits<double>::infinity())
        .member("count", 42)
        .member("flag", false);
    json.key("empty").beginArray().endArray();
    json.key("nested").beginArray().beginObject().key("x").null().endObject().value(0.1).endArray();
    json.key("numbers").numbers(std::vector<double>{1.0, -2.5, 0.30000000000000004});
    json.endObject();
    EXPECT_EQ(out.str().find('\n'), std::string::npos) << "compact by default";

    const Json read = parseJson(out.str());
    EXPECT_EQ(read["name"].text, "a \"quoted\"\\ name\n\x01");
    EXPECT_EQ(read["pi"].number, 3.141592653589793);
    EXPECT_EQ(read["tiny"].number, 1e-300);
    EXPECT_EQ(read["inf"].kind, Json::Null);
    EXPECT_EQ(read["count"].number, 42.0);
    EXPECT_EQ(read["flag"].kind, Json::Bool);
    EXPECT_FALSE(read["flag"].boolean);
    EXPECT_TRUE(read["empty"].items.empty());
    ASSERT_EQ(read["nested"].items.size(), 2u);
    EXPECT_EQ(read["nested"].items[0]["x"].kind, Json::Null);
    EXPECT_EQ(read["numbers"].items[2].number, 0.30000000000000004);

    std::ostringstream pretty;
    burstar::cli::JsonWriter indented(pretty, 2);
    indented.beginObject().key("a").beginArray().value(1).value(2).endArray().endObject();
    EXPECT_EQ(pretty.str(), "{\n  \"a\": [\n    1,\n    2\n  ]\n}\n");
}
