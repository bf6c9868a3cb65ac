#include "burstar/robot/urdf_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include <boost/math/constants/constants.hpp>
#include <console_bridge/console.h>
#include <ompl/util/Console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "burstar/error.h"
#include "burstar/robot/mesh_loader.h"
#include "resource_path.h"

namespace burstar
{
    namespace
    {
        std::string quoted(const std::string &kind, const std::string &name)
        {
            return kind + " '" + name + "'";
        }

        std::string numberText(double value)
        {
            std::ostringstream out;
            out << value;
            return out.str();
        }

        bool isMovable(int urdfType)
        {
            return urdfType == urdf::Joint::REVOLUTE || urdfType == urdf::Joint::CONTINUOUS ||
                   urdfType == urdf::Joint::PRISMATIC;
        }

        /// urdfdom explains why it rejects a document through console_bridge, a few stderr lines per problem; while
        /// this lives its first error is kept for our one-line message instead, and lesser messages pass through.
        /// console_bridge's handler is process-wide, hence the lock.
        class UrdfdomMessages : public console_bridge::OutputHandler
        {
        public:
            UrdfdomMessages() : lock_(mutex()), previous_(console_bridge::getOutputHandler())
            {
                console_bridge::useOutputHandler(this);
            }
            ~UrdfdomMessages() override
            {
                console_bridge::useOutputHandler(previous_);
            }
            UrdfdomMessages(const UrdfdomMessages &) = delete;
            UrdfdomMessages &operator=(const UrdfdomMessages &) = delete;

            void log(const std::string &text, console_bridge::LogLevel level, const char *filename, int line) override
            {
                if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
                {
                    if (previous_)
                        previous_->log(text, level, filename, line);
                }
                else if (firstError_.empty())
                    firstError_ = text;
            }

            /// " (urdfdom: ...)" with the first error, or nothing.
            std::string explanation() const
            {
                return firstError_.empty() ? "" : " (urdfdom: " + firstError_ + ")";
            }

        private:
            static std::mutex &mutex()
            {
                static std::mutex shared;
                return shared;
            }

            std::lock_guard<std::mutex> lock_;
            console_bridge::OutputHandler *previous_;
            std::string firstError_;
        };

        std::string readFile(const std::string &path)
        {
            std::error_code ignored;
            if (!std::filesystem::is_regular_file(path, ignored))
                throw InputError(path, "", "cannot read file");
            std::ifstream in(path, std::ios::binary);
            if (!in)
                throw InputError(path, "", "cannot read file");
            std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            if (in.bad())
                throw InputError(path, "", "cannot read file");
            return text;
        }

        /// Turns a parsed URDF (and SRDF) into a RobotModel, naming file and element for anything it cannot use.
        class RobotBuilder
        {
        public:
            RobotBuilder(const urdf::ModelInterface &model, std::map<std::string, int> collisionCounts,
                         std::string urdfdomExplanation, const std::string &urdfName, const std::string &srdfName,
                         detail::ResourceLocator locator)
              : model_(model), collisionCounts_(std::move(collisionCounts)),
                urdfdomExplanation_(std::move(urdfdomExplanation)), urdfName_(urdfName), srdfName_(srdfName),
                locator_(std::move(locator))
            {
            }

            std::shared_ptr<const RobotModel> build(const TiXmlElement *srdfRoot)
            {
                collectLinks(model_.getRoot());
                // urdfdom accepts a joint whose child is its own parent: that link and all below it hang off the
                // tree, and planning without them would silently ignore part of the robot.
                for (const auto &entry : model_.links_)
                    if (!index_.count(entry.first))
                        throw InputError(urdfName_, quoted("link", entry.first),
                                         "a link connected to the root link '" + model_.getRoot()->name +
                                             "' (its parent joints form a loop)");
                rejectUnsupportedJoints();

                const TiXmlElement *group = srdfRoot ? srdfRoot->FirstChildElement("group") : nullptr;
                if (group)
                    chainFromGroup(*srdfRoot, *group);
                else
                    chainFromLongestPath();

                std::vector<Link> links;
                std::vector<Joint> joints;
                std::vector<std::string> frozen;
                links.reserve(order_.size());
                for (const auto &urdfLink : order_)
                    links.push_back(makeLink(*urdfLink, joints, frozen));
                if (joints.empty())
                    throw InputError(urdfName_, quoted("robot", model_.getName()),
                                     "at least one revolute, continuous or prismatic joint to plan for");
                if (!frozen.empty())
                {
                    std::string list;
                    for (const auto &entry : frozen)
                        list += (list.empty() ? "" : ", ") + entry;
                    OMPL_INFORM("burstar: robot '%s': joints outside the planning chain are held fixed at: %s",
                                model_.getName().c_str(), list.c_str());
                }

                std::vector<std::pair<int, int>> disabled;
                if (srdfRoot)
                    disabled = disabledPairs(*srdfRoot);
                return std::make_shared<const RobotModel>(model_.getName(), std::move(links), std::move(joints),
                                                          std::move(disabled));
            }

        private:
            /// Depth-first preorder: parents first, and the links of one branch stay together.
            void collectLinks(const urdf::LinkConstSharedPtr &link)
            {
                // urdfdom also accepts a link that is the child of two joints; this walk would then never end.
                if (!index_.emplace(link->name, static_cast<int>(order_.size())).second)
                    throw InputError(urdfName_, quoted("link", link->name),
                                     "the child of one joint only (its joints form a loop)");
                order_.push_back(link);
                for (const auto &child : link->child_links)
                    collectLinks(child);
            }

            void rejectUnsupportedJoints() const
            {
                for (const auto &link : order_)
                {
                    const auto &joint = link->parent_joint;
                    if (joint && (joint->type == urdf::Joint::FLOATING || joint->type == urdf::Joint::PLANAR))
                        throw InputError(urdfName_, quoted("joint", joint->name),
                                         std::string(joint->type == urdf::Joint::FLOATING ? "floating" : "planar") +
                                             " joints are not supported (use revolute, continuous, prismatic or "
                                             "fixed)");
                }
            }

            /// The first SRDF group names the chain; MoveIt accepts <chain>, <joint>, <link> and <group>
            /// children, and so do we. Fixed joints named in the group carry no motion and are skipped.
            void chainFromGroup(const TiXmlElement &srdfRoot, const TiXmlElement &group)
            {
                std::set<std::string> named;
                collectGroup(srdfRoot, group, named, 0);
                for (const auto &name : named)
                {
                    const auto joint = model_.getJoint(name);
                    if (joint && isMovable(joint->type))
                        chain_.insert(name);
                }
                if (chain_.empty())
                    throw InputError(srdfName_, quoted("group", attribute(group, "name")),
                                     "at least one revolute, continuous or prismatic joint");
            }

            static std::string attribute(const TiXmlElement &element, const char *name)
            {
                const char *value = element.Attribute(name);
                return value ? value : "";
            }

            std::string requiredAttribute(const TiXmlElement &element, const char *name,
                                          const std::string &field) const
            {
                const char *value = element.Attribute(name);
                if (!value || !*value)
                    throw InputError(srdfName_, field, std::string("a '") + name + "' attribute");
                return value;
            }

            urdf::LinkConstSharedPtr requiredLink(const std::string &name, const std::string &field) const
            {
                auto link = model_.getLink(name);
                if (!link)
                    throw InputError(srdfName_, field, "a link of " + urdfName_);
                return link;
            }

            void collectGroup(const TiXmlElement &srdfRoot, const TiXmlElement &group, std::set<std::string> &named,
                              int depth) const
            {
                const std::string groupField = quoted("group", attribute(group, "name"));
                if (depth > 16)
                    throw InputError(srdfName_, groupField, "subgroups that do not include each other in a cycle");
                for (const TiXmlElement *element = group.FirstChildElement(); element;
                     element = element->NextSiblingElement())
                {
                    const std::string kind = element->ValueStr();
                    if (kind == "chain")
                    {
                        const std::string base = requiredAttribute(*element, "base_link", groupField + " chain");
                        const std::string tip = requiredAttribute(*element, "tip_link", groupField + " chain");
                        requiredLink(base, groupField + " chain " + quoted("base_link", base));
                        auto link = requiredLink(tip, groupField + " chain " + quoted("tip_link", tip));
                        for (; link && link->name != base; link = link->getParent())
                            if (link->parent_joint)
                                named.insert(link->parent_joint->name);
                        if (!link)
                            throw InputError(srdfName_, groupField + " chain " + quoted("tip_link", tip),
                                             "a link below base_link '" + base + "'");
                    }
                    else if (kind == "joint")
                    {
                        const std::string name = requiredAttribute(*element, "name", groupField + " joint");
                        if (!model_.getJoint(name))
                            throw InputError(srdfName_, groupField + " " + quoted("joint", name),
                                             "a joint of " + urdfName_);
                        named.insert(name);
                    }
                    else if (kind == "link")
                    {
                        const std::string name = requiredAttribute(*element, "name", groupField + " link");
                        auto link = requiredLink(name, groupField + " " + quoted("link", name));
                        if (link->parent_joint)
                            named.insert(link->parent_joint->name);
                    }
                    else if (kind == "group")
                    {
                        const std::string name = requiredAttribute(*element, "name", groupField + " group");
                        const TiXmlElement *subgroup = srdfRoot.FirstChildElement("group");
                        while (subgroup && attribute(*subgroup, "name") != name)
                            subgroup = subgroup->NextSiblingElement("group");
                        if (!subgroup)
                            throw InputError(srdfName_, groupField + " " + quoted("group", name),
                                             "a group defined in the same file");
                        collectGroup(srdfRoot, *subgroup, named, depth + 1);
                    }
                }
            }

            /// Without a group, plan for the root-to-leaf path with the most movable joints; the first such path
            /// in depth-first order wins a tie, so the choice does not depend on anything but the file.
            void chainFromLongestPath()
            {
                std::vector<std::string> path, best;
                longestPath(model_.getRoot(), path, best);
                chain_.insert(best.begin(), best.end());
            }

            void longestPath(const urdf::LinkConstSharedPtr &link, std::vector<std::string> &path,
                             std::vector<std::string> &best) const
            {
                const auto &joint = link->parent_joint;
                const bool counted = joint && isMovable(joint->type);
                if (counted)
                    path.push_back(joint->name);
                if (link->child_links.empty() && path.size() > best.size())
                    best = path;
                for (const auto &child : link->child_links)
                    longestPath(child, path, best);
                if (counted)
                    path.pop_back();
            }

            Eigen::Isometry3d toIsometry(const urdf::Pose &pose, const std::string &field) const
            {
                const auto &p = pose.position;
                const auto &r = pose.rotation;
                const Eigen::Quaterniond rotation(r.w, r.x, r.y, r.z);
                if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
                    !rotation.coeffs().allFinite() || rotation.norm() < 1e-9)
                    throw InputError(urdfName_, field, "a finite position and orientation");
                Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
                result.linear() = rotation.normalized().toRotationMatrix();
                result.translation() = Eigen::Vector3d(p.x, p.y, p.z);
                return result;
            }

            double positiveSize(double value, const std::string &field) const
            {
                if (!std::isfinite(value) || value <= 0.0)
                    throw InputError(urdfName_, field, "a positive finite size (got " + numberText(value) + ")");
                return value;
            }

            /// The mesh a <mesh> element names, scaled; one Mesh per file and scale, shared by every shape using it.
            std::shared_ptr<const Mesh> collisionMesh(const urdf::Mesh &element, const std::string &field)
            {
                const std::string filename = element.filename;
                const std::string meshField = field + " mesh '" + filename + "'";
                const Eigen::Vector3d scale(element.scale.x, element.scale.y, element.scale.z);
                if (!scale.allFinite() || (scale.array() == 0.0).any())
                    throw InputError(urdfName_, meshField + " scale",
                                     "three non-zero finite factors (got " + numberText(scale.x()) + " " +
                                         numberText(scale.y()) + " " + numberText(scale.z()) + ")");
                std::string path;
                try
                {
                    path = locator_.resolve(filename);
                }
                catch (const detail::ResourceError &error)
                {
                    throw InputError(urdfName_, meshField, error.what());
                }
                // One file read once however it is named (relative, absolute, file://, package://).
                std::error_code ignored;
                const std::string canonical = std::filesystem::weakly_canonical(path, ignored).string();
                auto &cached = meshes_[{canonical.empty() ? path : canonical, scale.x(), scale.y(), scale.z()}];
                if (cached)
                    return cached;
                MeshFileOptions options;
                options.scale = scale;
                try
                {
                    cached = loadMesh(path, options);
                }
                catch (const InputError &error)
                {
                    throw InputError(urdfName_, meshField, error.what());
                }
                return cached;
            }

            std::vector<Shape> collisionShapes(const urdf::Link &link)
            {
                std::vector<urdf::CollisionSharedPtr> collisions = link.collision_array;
                if (collisions.empty() && link.collision)
                    collisions.push_back(link.collision);
                const std::string field = quoted("link", link.name) + " collision";
                // urdfdom logs a <collision> it cannot read and drops it; a robot missing a piece of its geometry
                // would collide silently, so refuse the file instead.
                const auto written = collisionCounts_.find(link.name);
                if (written != collisionCounts_.end() && written->second != static_cast<int>(collisions.size()))
                    throw InputError(urdfName_, field,
                                     "a <geometry> with one sphere, box, cylinder or mesh and numeric sizes, scale "
                                     "and origin "
                                     "(urdfdom could not read one of the link's collision elements)" +
                                         urdfdomExplanation_);
                std::vector<Shape> shapes;
                for (const auto &collision : collisions)
                {
                    if (!collision->geometry)
                        throw InputError(urdfName_, field, "a geometry element");
                    const Eigen::Isometry3d pose = toIsometry(collision->origin, field + " origin");
                    switch (collision->geometry->type)
                    {
                        case urdf::Geometry::SPHERE:
                        {
                            const auto &sphere = static_cast<const urdf::Sphere &>(*collision->geometry);
                            const double radius = positiveSize(sphere.radius, field + " sphere radius");
                            shapes.push_back(Shape::sphere(radius, pose));
                            break;
                        }
                        case urdf::Geometry::BOX:
                        {
                            const auto &dim = static_cast<const urdf::Box &>(*collision->geometry).dim;
                            const Eigen::Vector3d sides(positiveSize(dim.x, field + " box size"),
                                                        positiveSize(dim.y, field + " box size"),
                                                        positiveSize(dim.z, field + " box size"));
                            shapes.push_back(Shape::box(sides, pose));
                            break;
                        }
                        case urdf::Geometry::CYLINDER:
                        {
                            const auto &cylinder = static_cast<const urdf::Cylinder &>(*collision->geometry);
                            shapes.push_back(Shape::cylinder(positiveSize(cylinder.radius, field + " cylinder radius"),
                                                             positiveSize(cylinder.length, field + " cylinder length"),
                                                             pose));
                            break;
                        }
                        case urdf::Geometry::MESH:
                            shapes.push_back(Shape::triangleMesh(
                                collisionMesh(static_cast<const urdf::Mesh &>(*collision->geometry), field), pose));
                            break;
                    }
                }
                return shapes;
            }

            Link makeLink(const urdf::Link &urdfLink, std::vector<Joint> &joints, std::vector<std::string> &frozen)
            {
                Link link;
                link.name = urdfLink.name;
                link.shapes = collisionShapes(urdfLink);
                const auto &urdfJoint = urdfLink.parent_joint;
                if (!urdfJoint)
                    return link;
                link.parent = index_.at(urdfJoint->parent_link_name);
                const std::string field = quoted("joint", urdfJoint->name);
                link.origin = toIsometry(urdfJoint->parent_to_joint_origin_transform, field + " origin");
                if (!isMovable(urdfJoint->type))
                    return link;

                Joint joint;
                joint.name = urdfJoint->name;
                joint.type = urdfJoint->type == urdf::Joint::REVOLUTE     ? JointType::Revolute
                             : urdfJoint->type == urdf::Joint::CONTINUOUS ? JointType::Continuous
                                                                          : JointType::Prismatic;
                const auto &a = urdfJoint->axis;
                const Eigen::Vector3d axis(a.x, a.y, a.z);
                if (!axis.allFinite() || axis.norm() < 1e-9)
                    throw InputError(urdfName_, field + " axis", "a non-zero finite vector");
                joint.axis = axis.normalized();

                const bool inChain = chain_.count(joint.name) > 0;
                if (joint.type == JointType::Continuous)
                {
                    joint.lower = -boost::math::constants::pi<double>();
                    joint.upper = boost::math::constants::pi<double>();
                }
                else
                {
                    if (!urdfJoint->limits)
                        throw InputError(urdfName_, field + " limit", "a <limit> element with lower and upper");
                    joint.lower = urdfJoint->limits->lower;
                    joint.upper = urdfJoint->limits->upper;
                    // A joint held fixed may be pinned by lower == upper; a planned one needs room to move.
                    const bool ordered = inChain ? joint.lower < joint.upper : joint.lower <= joint.upper;
                    if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper) || !ordered)
                        throw InputError(urdfName_, field + " limit",
                                         std::string(inChain ? "lower < upper" : "lower <= upper") + " (got lower=" +
                                             numberText(joint.lower) + ", upper=" + numberText(joint.upper) + ")");
                }

                if (inChain)
                {
                    joint.link = index_.at(urdfLink.name);
                    link.joint = static_cast<int>(joints.size());
                    joints.push_back(joint);
                    return link;
                }

                // Off the chain: fold the motion at the held position into the fixed origin.
                const double held = std::clamp(0.0, joint.lower, joint.upper);
                if (joint.type == JointType::Prismatic)
                    link.origin.translate(held * joint.axis);
                else
                    link.origin.rotate(Eigen::AngleAxisd(held, joint.axis));
                frozen.push_back(joint.name + "=" + numberText(held));
                return link;
            }

            std::vector<std::pair<int, int>> disabledPairs(const TiXmlElement &srdfRoot) const
            {
                std::vector<std::pair<int, int>> pairs;
                for (const TiXmlElement *element = srdfRoot.FirstChildElement("disable_collisions"); element;
                     element = element->NextSiblingElement("disable_collisions"))
                {
                    const std::string first = requiredAttribute(*element, "link1", "disable_collisions");
                    const std::string second = requiredAttribute(*element, "link2", "disable_collisions");
                    const auto a = index_.find(first);
                    if (a == index_.end())
                        throw InputError(srdfName_, "disable_collisions " + quoted("link1", first),
                                         "a link of " + urdfName_);
                    const auto b = index_.find(second);
                    if (b == index_.end())
                        throw InputError(srdfName_, "disable_collisions " + quoted("link2", second),
                                         "a link of " + urdfName_);
                    pairs.emplace_back(a->second, b->second);
                }
                return pairs;
            }

            const urdf::ModelInterface &model_;
            const std::map<std::string, int> collisionCounts_;  ///< <collision> elements per link in the XML
            const std::string urdfdomExplanation_;  ///< what urdfdom said about the elements it dropped
            const std::string &urdfName_;
            const std::string &srdfName_;
            detail::ResourceLocator locator_;
            std::map<std::tuple<std::string, double, double, double>, std::shared_ptr<const Mesh>> meshes_;
            std::vector<urdf::LinkConstSharedPtr> order_;
            std::map<std::string, int> index_;
            std::set<std::string> chain_;
        };

        /// urdfdom builds its tree from the joints without looking for loops: a link that is its own parent, the
        /// child of two joints or a ring of links leaves its objects owning each other (leaked even when urdfdom then
        /// rejects the file) and the tree walks below going round in circles. Refused here, on the XML, first.
        void rejectJointLoops(const TiXmlElement &robot, const std::string &urdfName)
        {
            std::map<std::string, std::pair<std::string, std::string>> parentOf;  // child link -> (joint, parent)
            for (const TiXmlElement *joint = robot.FirstChildElement("joint"); joint;
                 joint = joint->NextSiblingElement("joint"))
            {
                const TiXmlElement *parent = joint->FirstChildElement("parent");
                const TiXmlElement *child = joint->FirstChildElement("child");
                const char *name = joint->Attribute("name");
                const char *parentLink = parent ? parent->Attribute("link") : nullptr;
                const char *childLink = child ? child->Attribute("link") : nullptr;
                if (!name || !parentLink || !childLink)
                    continue;  // urdfdom names what is missing
                if (std::string(parentLink) == childLink)
                    throw InputError(urdfName, quoted("joint", name),
                                     "a child link other than its parent link '" + std::string(parentLink) + "'");
                const auto [previous, fresh] = parentOf.emplace(childLink, std::make_pair(name, parentLink));
                if (!fresh)
                    throw InputError(urdfName, quoted("link", childLink),
                                     "the child of one joint only (joints '" + previous->second.first + "' and '" +
                                         name + "' both name it)");
            }
            for (const auto &entry : parentOf)
            {
                std::string link = entry.first;
                for (std::size_t step = 0; step <= parentOf.size(); ++step)
                {
                    const auto up = parentOf.find(link);
                    if (up == parentOf.end())
                        break;
                    link = up->second.second;
                    if (link == entry.first)
                        throw InputError(urdfName, quoted("link", entry.first),
                                         "a link below the root (its parent joints form a loop)");
                }
            }
        }

        /// The package path of the options, then ROS_PACKAGE_PATH's entries.
        std::vector<std::string> packageSearchPath(const RobotLoadOptions &options)
        {
            std::vector<std::string> path = options.packagePath;
            const char *ros = options.useRosPackagePath ? std::getenv("ROS_PACKAGE_PATH") : nullptr;
            if (ros)
                for (const std::string &entry : detail::splitSearchPath(ros))
                    path.push_back(entry);
            return path;
        }

        std::shared_ptr<const RobotModel> buildRobot(const std::string &urdfXml, const std::string *srdfXml,
                                                     const std::string &urdfName, const std::string &srdfName,
                                                     const std::string &meshDirectory,
                                                     const RobotLoadOptions &options)
        {
            TiXmlDocument urdfDocument;
            urdfDocument.Parse(urdfXml.c_str());
            if (const TiXmlElement *robot = urdfDocument.RootElement())
                rejectJointLoops(*robot, urdfName);

            urdf::ModelInterfaceSharedPtr model;
            std::string urdfdomExplanation;
            {
                const UrdfdomMessages messages;
                try
                {
                    model = urdf::parseURDF(urdfXml);
                }
                catch (const std::exception &)
                {
                    model.reset();
                }
                urdfdomExplanation = messages.explanation();
            }
            if (!model || !model->getRoot())
                throw InputError(urdfName, "", "not a valid URDF document" + urdfdomExplanation);
            // In a file whose joints form a loop, urdfdom's links own each other through child_links and would
            // never be freed; the model is ours alone, so cut those links when done.
            struct CutLinksWhenDone
            {
                urdf::ModelInterface &model;
                ~CutLinksWhenDone()
                {
                    for (auto &entry : model.links_)
                    {
                        entry.second->child_links.clear();
                        entry.second->child_joints.clear();
                    }
                }
            } const cutLinks{*model};

            std::map<std::string, int> collisionCounts;
            if (const TiXmlElement *robot = urdfDocument.RootElement())
                for (const TiXmlElement *link = robot->FirstChildElement("link"); link;
                     link = link->NextSiblingElement("link"))
                {
                    int count = 0;
                    for (const TiXmlElement *collision = link->FirstChildElement("collision"); collision;
                         collision = collision->NextSiblingElement("collision"))
                        ++count;
                    if (const char *name = link->Attribute("name"))
                        collisionCounts[name] = count;
                }

            TiXmlDocument srdf;
            const TiXmlElement *srdfRoot = nullptr;
            if (srdfXml)
            {
                srdf.Parse(srdfXml->c_str());
                if (srdf.Error())
                    throw InputError(srdfName, "", std::string("not a valid SRDF document (") + srdf.ErrorDesc() + ")");
                srdfRoot = srdf.RootElement();
                if (!srdfRoot || srdfRoot->ValueStr() != "robot")
                    throw InputError(srdfName, "", "not a valid SRDF document (the root element must be <robot>)");
            }
            return RobotBuilder(*model, std::move(collisionCounts), urdfdomExplanation, urdfName, srdfName,
                                detail::ResourceLocator(meshDirectory, packageSearchPath(options)))
                .build(srdfRoot);
        }
    }  // namespace

    std::shared_ptr<const RobotModel> loadRobot(const std::string &urdfPath, const std::string &srdfPath,
                                                const RobotLoadOptions &options)
    {
        const std::string urdfXml = readFile(urdfPath);
        // Relative mesh names are relative to the URDF, as for ROS tools that read it from a file.
        const std::string meshDirectory = std::filesystem::path(urdfPath).parent_path().string();
        const std::string base = meshDirectory.empty() ? "." : meshDirectory;
        if (srdfPath.empty())
            return buildRobot(urdfXml, nullptr, urdfPath, srdfPath, base, options);
        const std::string srdfXml = readFile(srdfPath);
        return buildRobot(urdfXml, &srdfXml, urdfPath, srdfPath, base, options);
    }

    std::shared_ptr<const RobotModel> parseRobot(const std::string &urdfXml, const std::string &srdfXml,
                                                 const std::string &urdfName, const std::string &srdfName,
                                                 const RobotLoadOptions &options)
    {
        const std::string base = options.baseDirectory.empty() ? "." : options.baseDirectory;
        return buildRobot(urdfXml, srdfXml.empty() ? nullptr : &srdfXml, urdfName, srdfName, base, options);
    }

    std::vector<std::string> splitPackagePath(const std::string &text)
    {
        return detail::splitSearchPath(text);
    }
}  // namespace burstar
