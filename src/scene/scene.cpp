#include "burstar/scene/scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <Eigen/Geometry>

#include "burstar/error.h"
#include "yaml_field.h"

namespace burstar
{
    void AllowedCollisionMatrix::allow(const std::string &a, const std::string &b, bool allowed)
    {
        entries_[{a, b}] = allowed;
        entries_[{b, a}] = allowed;
    }

    void AllowedCollisionMatrix::setDefault(const std::string &name, bool allowed)
    {
        defaults_[name] = allowed;
    }

    bool AllowedCollisionMatrix::allowed(const std::string &a, const std::string &b) const
    {
        const auto entry = entries_.find({a, b});
        if (entry != entries_.end())
            return entry->second;
        const auto defaultOfA = defaults_.find(a);
        const auto defaultOfB = defaults_.find(b);
        const bool aHasDefault = defaultOfA != defaults_.end();
        const bool bHasDefault = defaultOfB != defaults_.end();
        // MoveIt lets a "never" default win over an "always" one, so a link can be made to collide with
        // everything by its default alone.
        if (aHasDefault && bHasDefault)
            return defaultOfA->second && defaultOfB->second;
        if (aHasDefault)
            return defaultOfA->second;
        if (bHasDefault)
            return defaultOfB->second;
        return false;
    }

    namespace
    {
        using yaml_input::Field;

        std::string upperCase(std::string text)
        {
            std::transform(text.begin(), text.end(), text.begin(),
                           [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
            return text;
        }

        // Both spellings occur: MoveIt's own YAML (robowflex, MotionBenchMaker) writes [x, y, z], a dump of the
        // ROS message writes {x: .., y: .., z: ..}.
        Eigen::Vector3d readPosition(const Field &field)
        {
            if (!field.present())
                return Eigen::Vector3d::Zero();
            if (field.isMap())
                return {field["x"].number(), field["y"].number(), field["z"].number()};
            const std::vector<Field> values = field.elements("a position [x, y, z]");
            if (values.size() != 3)
                field.expected("a position [x, y, z]");
            return {values[0].number(), values[1].number(), values[2].number()};
        }

        Eigen::Quaterniond readOrientation(const Field &field)
        {
            if (!field.present())
                return Eigen::Quaterniond::Identity();
            Eigen::Vector4d xyzw;
            if (field.isMap())
                xyzw = {field["x"].number(), field["y"].number(), field["z"].number(), field["w"].number()};
            else
            {
                const std::vector<Field> values = field.elements("an orientation quaternion [x, y, z, w]");
                if (values.size() != 4)
                    field.expected("an orientation quaternion [x, y, z, w]");
                xyzw = {values[0].number(), values[1].number(), values[2].number(), values[3].number()};
            }
            // Hand-written and rounded quaternions are rarely exactly unit length; MoveIt normalises them too.
            // stableNorm() keeps huge but finite components from overflowing to infinity.
            const double norm = xyzw.stableNorm();
            const double smallestUsableNorm = 1e-9;
            if (!std::isfinite(norm) || norm < smallestUsableNorm)
                field.fail("expected a non-zero orientation quaternion [x, y, z, w]");
            xyzw /= norm;
            return Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
        }

        Eigen::Isometry3d readPose(const Field &field)
        {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            if (!field.present())
                return pose;
            field.requireMap("a pose (a map with position and orientation)");
            pose.translate(readPosition(field["position"]));
            pose.rotate(readOrientation(field["orientation"]));
            return pose;
        }

        enum class PrimitiveType
        {
            Box,
            Sphere,
            Cylinder,
            Cone
        };

        PrimitiveType readPrimitiveType(const Field &field)
        {
            // moveit_msgs/SolidPrimitive numbers the types; YAML exports write either the name or the number.
            const std::string type = upperCase(field.text());
            if (type == "BOX" || type == "1")
                return PrimitiveType::Box;
            if (type == "SPHERE" || type == "2")
                return PrimitiveType::Sphere;
            if (type == "CYLINDER" || type == "3")
                return PrimitiveType::Cylinder;
            if (type == "CONE" || type == "4")
                return PrimitiveType::Cone;
            field.expected("a primitive type (box, sphere or cylinder)");
        }

        std::vector<double> readDimensions(const Field &field, std::size_t count, const std::string &layout)
        {
            const std::vector<Field> values = field.elements("a list of " + std::to_string(count) + " " + layout);
            if (values.size() != count)
                field.expected("a list of " + std::to_string(count) + " " + layout);
            std::vector<double> dimensions;
            for (const Field &value : values)
                dimensions.push_back(value.positiveNumber());
            return dimensions;
        }

        Shape readPrimitive(const Field &primitive, const Eigen::Isometry3d &worldPose)
        {
            primitive.requireMap("a primitive (a map with type and dimensions)");
            const Field typeField = primitive["type"];
            const Field dimensionsField = primitive["dimensions"];
            switch (readPrimitiveType(typeField))
            {
                case PrimitiveType::Box:
                {
                    const auto sides = readDimensions(dimensionsField, 3, "side lengths [x, y, z]");
                    return Shape::box({sides[0], sides[1], sides[2]}, worldPose);
                }
                case PrimitiveType::Sphere:
                    return Shape::sphere(readDimensions(dimensionsField, 1, "radius [r]")[0], worldPose);
                case PrimitiveType::Cylinder:
                {
                    // MoveIt orders a cylinder's dimensions height first; Shape wants the radius first.
                    const auto heightRadius = readDimensions(dimensionsField, 2, "dimensions [height, radius]");
                    return Shape::cylinder(heightRadius[1], heightRadius[0], worldPose);
                }
                case PrimitiveType::Cone:
                    break;
            }
            typeField.fail("cones are not supported (expected box, sphere or cylinder)");
        }

        enum class Operation
        {
            Add,
            Append
        };

        Operation readOperation(const Field &field)
        {
            if (!field.present())
                return Operation::Add;
            // moveit_msgs/CollisionObject: ADD = 0, REMOVE = 1, APPEND = 2, MOVE = 3.
            const std::string operation = upperCase(field.text());
            if (operation == "ADD" || operation == "0")
                return Operation::Add;
            if (operation == "APPEND" || operation == "2")
                return Operation::Append;
            field.expected("ADD or APPEND (REMOVE and MOVE are not supported)");
        }

        /// A shape_msgs/Mesh: vertices as {x, y, z} maps or [x, y, z] lists (readPosition), triangles as
        /// {vertex_indices: [a, b, c]} (the message's layout) or [a, b, c].
        std::shared_ptr<const Mesh> readMesh(const Field &field)
        {
            field.requireMap("a mesh (a map with vertices and triangles)");
            const Field verticesField = field["vertices"];
            const Field trianglesField = field["triangles"];
            std::vector<Eigen::Vector3d> vertices;
            for (const Field &vertex : verticesField.elements("a list of vertices"))
            {
                if (!vertex.present())
                    vertex.expected("a vertex {x, y, z} or [x, y, z]");
                vertices.push_back(readPosition(vertex));
            }
            std::vector<Mesh::Triangle> triangles;
            for (const Field &triangle : trianglesField.elements("a list of triangles"))
            {
                const Field indicesField = triangle.isMap() ? triangle["vertex_indices"] : triangle;
                const std::vector<Field> indices = indicesField.elements("three vertex indices [a, b, c]");
                if (indices.size() != 3)
                    indicesField.expected("three vertex indices [a, b, c]");
                Mesh::Triangle corners;
                for (int corner = 0; corner < 3; ++corner)
                {
                    const int index = indices[corner].integer();
                    if (index < 0 || static_cast<std::size_t>(index) >= vertices.size())
                        indices[corner].fail("expected a vertex index from 0 to " +
                                             std::to_string(static_cast<long>(vertices.size()) - 1) + " (" +
                                             std::to_string(vertices.size()) + " vertices), got " +
                                             std::to_string(index));
                    corners[corner] = static_cast<std::uint32_t>(index);
                }
                triangles.push_back(corners);
            }
            if (triangles.empty())
                trianglesField.fail("expected at least one triangle");
            try
            {
                return std::make_shared<const Mesh>(std::move(vertices), std::move(triangles));
            }
            catch (const std::invalid_argument &)
            {
                // Coordinates and indices were checked above: what is left is a mesh whose triangles all collapsed.
                trianglesField.fail("expected at least one triangle with three distinct vertices");
            }
        }

        void rejectPlanes(const Field &object, const std::string &id)
        {
            if (!object["planes"].optionalElements("a list of planes").empty())
                object["planes"].fail("object '" + id + "': planes are not supported (expected primitives or meshes)");
        }

        void readCollisionObject(const Field &object, std::vector<Obstacle> &obstacles)
        {
            object.requireMap("a collision object (a map with id, primitives and primitive_poses or meshes and "
                              "mesh_poses)");
            const std::string id = object["id"].text();
            const Operation operation = readOperation(object["operation"]);
            rejectPlanes(object, id);
            // header.frame_id is not resolved: every object is taken to be given in the planning frame, the
            // robot's root, which is what the data sets this library reads use.

            // Since MoveIt Noetic an object has a pose of its own and its primitives are posed relative to it.
            const Eigen::Isometry3d objectPose = readPose(object["pose"]);
            const Field primitivesField = object["primitives"];
            const Field posesField = object["primitive_poses"];
            const std::vector<Field> primitives = primitivesField.optionalElements("a list of primitives");
            const std::vector<Field> poses = posesField.optionalElements("a list of poses");
            if (poses.size() != primitives.size())
                posesField.fail("expected one pose per primitive (" + std::to_string(primitives.size()) +
                                " primitives, " + std::to_string(poses.size()) + " poses)");

            const Field meshesField = object["meshes"];
            const Field meshPosesField = object["mesh_poses"];
            const std::vector<Field> meshes = meshesField.optionalElements("a list of meshes");
            const std::vector<Field> meshPoses = meshPosesField.optionalElements("a list of poses");
            if (meshPoses.size() != meshes.size())
                meshPosesField.fail("expected one pose per mesh (" + std::to_string(meshes.size()) + " meshes, " +
                                    std::to_string(meshPoses.size()) + " poses)");

            std::vector<Obstacle> shapes;
            for (std::size_t index = 0; index < primitives.size(); ++index)
                shapes.push_back({id, readPrimitive(primitives[index], objectPose * readPose(poses[index]))});
            for (std::size_t index = 0; index < meshes.size(); ++index)
                shapes.push_back({id, Shape::triangleMesh(readMesh(meshes[index]),
                                                          objectPose * readPose(meshPoses[index]))});

            // MoveIt replaces an existing object of the same id on ADD and extends it on APPEND.
            if (operation == Operation::Add)
                obstacles.erase(std::remove_if(obstacles.begin(), obstacles.end(),
                                               [&id](const Obstacle &obstacle) { return obstacle.id == id; }),
                                obstacles.end());
            obstacles.insert(obstacles.end(), shapes.begin(), shapes.end());
        }

        std::vector<std::string> readNames(const Field &field)
        {
            std::vector<std::string> names;
            for (const Field &name : field.optionalElements("a list of names"))
                names.push_back(name.text());
            return names;
        }

        /// One row of entry_values: a plain list, or the ROS message's {enabled: [...]}.
        std::vector<bool> readAcmRow(const Field &row, std::size_t expectedLength)
        {
            const Field values = row.isMap() ? row["enabled"] : row;
            const std::vector<Field> elements = values.elements("a list of true/false");
            if (elements.size() != expectedLength)
                values.fail("expected " + std::to_string(expectedLength) + " values, one per entry name, got " +
                            std::to_string(elements.size()));
            std::vector<bool> result;
            for (const Field &element : elements)
                result.push_back(element.boolean());
            return result;
        }

        void readAllowedCollisionMatrix(const Field &field, AllowedCollisionMatrix &acm)
        {
            if (!field.present())
                return;
            field.requireMap("an allowed collision matrix (a map with entry_names and entry_values)");

            const std::vector<std::string> names = readNames(field["entry_names"]);
            const Field rowsField = field["entry_values"];
            const std::vector<Field> rows = rowsField.optionalElements("a list of rows");
            if (rows.size() != names.size())
                rowsField.fail("expected " + std::to_string(names.size()) + " rows, one per entry name, got " +
                               std::to_string(rows.size()));
            for (std::size_t i = 0; i < rows.size(); ++i)
            {
                const std::vector<bool> row = readAcmRow(rows[i], names.size());
                // Like MoveIt, a later row overwrites the mirrored entry of an asymmetric matrix.
                for (std::size_t j = 0; j < row.size(); ++j)
                    acm.allow(names[i], names[j], row[j]);
            }

            const std::vector<std::string> defaultNames = readNames(field["default_entry_names"]);
            const Field defaultValuesField = field["default_entry_values"];
            const std::vector<Field> defaultValues = defaultValuesField.optionalElements("a list of true/false");
            if (defaultValues.size() != defaultNames.size())
                defaultValuesField.fail("expected " + std::to_string(defaultNames.size()) +
                                        " values, one per default entry name, got " +
                                        std::to_string(defaultValues.size()));
            for (std::size_t i = 0; i < defaultNames.size(); ++i)
                acm.setDefault(defaultNames[i], defaultValues[i].boolean());
        }

        // robot_state, robot_model_name, fixed_frame_transforms, link_padding, link_scale, object_colors, is_diff
        // and world.octomap carry nothing the planner uses and are not read.
        Scene readScene(const Field &document)
        {
            document.requireMap("a MoveIt PlanningScene (a map with world and allowed_collision_matrix)");
            Scene scene;
            scene.name = document["name"].textOr("");
            const Field world = document["world"];
            if (world.present())
                world.requireMap("a map with collision_objects");
            for (const Field &object : world["collision_objects"].optionalElements("a list of collision objects"))
                readCollisionObject(object, scene.obstacles);
            readAllowedCollisionMatrix(document["allowed_collision_matrix"], scene.acm);
            return scene;
        }
    }  // namespace

    Scene loadScene(const std::string &path)
    {
        return yaml_input::withInputErrors(
            path, [&] { return readScene(Field(yaml_input::loadFile(path), path, "")); });
    }

    Scene parseScene(const std::string &yaml, const std::string &name)
    {
        return yaml_input::withInputErrors(
            name, [&] { return readScene(Field(yaml_input::parseText(yaml, name), name, "")); });
    }
}  // namespace burstar
