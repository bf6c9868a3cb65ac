#include "burstar/robot/mesh_loader.h"

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "burstar/error.h"

namespace burstar
{
    namespace
    {
        std::string coordinatesText(double x, double y, double z)
        {
            std::ostringstream out;
            out << "(" << x << ", " << y << ", " << z << ")";
            return out.str();
        }

        Eigen::Matrix4d toEigen(const aiMatrix4x4 &m)
        {
            Eigen::Matrix4d result;
            result << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
            return result;
        }

        /// Collects the triangles of every mesh below node, in the file frame scaled by options.scale.
        class TriangleCollector
        {
        public:
            TriangleCollector(const aiScene &scene, const std::string &path, const Eigen::Vector3d &scale)
              : scene_(scene), path_(path), scale_(scale)
            {
            }

            void collect(const aiNode &node, const Eigen::Matrix4d &parent, int depth)
            {
                // assimp builds the tree from the file; a deeply nested one is refused rather than recursed into.
                if (depth > 256)
                    throw InputError(path_, "", "a node tree at most 256 levels deep");
                const Eigen::Matrix4d transform = parent * toEigen(node.mTransformation);
                if (!transform.allFinite())
                    throw InputError(path_, std::string("node '") + node.mName.C_Str() + "'",
                                     "a finite transformation");
                const Eigen::Matrix3d linear = Eigen::Vector3d(scale_).asDiagonal() * transform.topLeftCorner<3, 3>();
                const Eigen::Vector3d offset = scale_.cwiseProduct(transform.topRightCorner<3, 1>());
                // A mirroring transform turns the triangles inside out; swapping two corners turns them back.
                const bool mirrored = linear.determinant() < 0.0;
                for (unsigned m = 0; m < node.mNumMeshes; ++m)
                {
                    if (node.mMeshes[m] >= scene_.mNumMeshes)
                        throw InputError(path_, std::string("node '") + node.mName.C_Str() + "'",
                                         "mesh indices below " + std::to_string(scene_.mNumMeshes));
                    addMesh(*scene_.mMeshes[node.mMeshes[m]], node.mMeshes[m], linear, offset, mirrored);
                }
                for (unsigned c = 0; c < node.mNumChildren; ++c)
                    collect(*node.mChildren[c], transform, depth + 1);
            }

            std::vector<Eigen::Vector3d> vertices;
            std::vector<Mesh::Triangle> triangles;

        private:
            void addMesh(const aiMesh &mesh, unsigned meshIndex, const Eigen::Matrix3d &linear,
                         const Eigen::Vector3d &offset, bool mirrored)
            {
                const std::string meshField = "mesh " + std::to_string(meshIndex);
                const auto first = static_cast<std::uint32_t>(vertices.size());
                for (unsigned v = 0; v < mesh.mNumVertices; ++v)
                {
                    const aiVector3D &p = mesh.mVertices[v];
                    const Eigen::Vector3d local(p.x, p.y, p.z);
                    if (!local.allFinite())
                        throw InputError(path_, meshField + " vertex " + std::to_string(v),
                                         "finite coordinates, got " + coordinatesText(p.x, p.y, p.z));
                    const Eigen::Vector3d placed = linear * local + offset;
                    if (!placed.allFinite())
                        throw InputError(path_, meshField + " vertex " + std::to_string(v),
                                         "finite coordinates once scaled and placed by the node transforms, got " +
                                             coordinatesText(placed.x(), placed.y(), placed.z()));
                    vertices.push_back(placed);
                }
                for (unsigned f = 0; f < mesh.mNumFaces; ++f)
                {
                    const aiFace &face = mesh.mFaces[f];
                    if (face.mNumIndices != 3)
                        continue;  // points and lines bound nothing
                    Mesh::Triangle triangle;
                    for (int corner = 0; corner < 3; ++corner)
                    {
                        const unsigned index = face.mIndices[corner];
                        if (index >= mesh.mNumVertices)
                            throw InputError(path_, meshField + " face " + std::to_string(f),
                                             "vertex indices below " + std::to_string(mesh.mNumVertices) + ", got " +
                                                 std::to_string(index));
                        triangle[corner] = first + index;
                    }
                    if (mirrored)
                        std::swap(triangle[1], triangle[2]);
                    triangles.push_back(triangle);
                }
            }

            const aiScene &scene_;
            const std::string &path_;
            const Eigen::Vector3d scale_;
        };
    }  // namespace

    std::shared_ptr<const Mesh> loadMesh(const std::string &path, const MeshFileOptions &options)
    {
        if (!options.scale.allFinite() || (options.scale.array() == 0.0).any())
            throw InputError(path, "scale", "three non-zero finite factors");
        // assimp would read a device or a directory until it fails or blocks; only regular files are meshes.
        std::error_code ignored;
        if (!std::filesystem::is_regular_file(path, ignored))
            throw InputError(path, "", "cannot read file");

        Assimp::Importer importer;
        importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, !options.colladaUpAxisToY);
        const aiScene *scene = importer.ReadFile(path, aiProcess_Triangulate);
        if (!scene || !scene->mRootNode)
            throw InputError(path, "", std::string("a mesh file assimp can read (assimp: ") +
                                           importer.GetErrorString() + ")");

        TriangleCollector collector(*scene, path, options.scale);
        collector.collect(*scene->mRootNode, Eigen::Matrix4d::Identity(), 0);
        if (collector.triangles.empty())
            throw InputError(path, "", "at least one triangle (the file holds no triangle mesh)");
        try
        {
            return std::make_shared<const Mesh>(std::move(collector.vertices), std::move(collector.triangles));
        }
        catch (const std::invalid_argument &)
        {
            // Vertices and indices were checked above: what is left is a mesh whose triangles all collapsed.
            throw InputError(path, "",
                             "at least one triangle with three distinct corners (every triangle names one twice)");
        }
    }

    Eigen::Vector3d omplAppVertexCentre(const std::string &path, const MeshFileOptions &options)
    {
        std::error_code ignored;
        if (!std::filesystem::is_regular_file(path, ignored))
            throw InputError(path, "", "cannot read file");
        Assimp::Importer importer;
        importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, !options.colladaUpAxisToY);
        // OMPL.app's import flags (RigidBodyGeometry::addRobotMesh): the vertex list depends on them.
        const aiScene *scene =
            importer.ReadFile(path, aiProcess_GenNormals | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                        aiProcess_SortByPType | aiProcess_OptimizeGraph);
        if (!scene || !scene->mRootNode)
            throw InputError(path, "", std::string("a mesh file assimp can read (assimp: ") +
                                           importer.GetErrorString() + ")");
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        std::size_t count = 0;
        // Depth first with explicit transforms, as OMPL.app's extractVertices walks the node tree.
        std::vector<std::pair<const aiNode *, Eigen::Matrix4d>> pending{
            {scene->mRootNode, Eigen::Matrix4d::Identity()}};
        while (!pending.empty())
        {
            const auto [node, parent] = pending.back();
            pending.pop_back();
            const Eigen::Matrix4d transform = parent * toEigen(node->mTransformation);
            for (unsigned m = 0; m < node->mNumMeshes; ++m)
            {
                if (node->mMeshes[m] >= scene->mNumMeshes)
                    throw InputError(path, std::string("node '") + node->mName.C_Str() + "'",
                                     "mesh indices below " + std::to_string(scene->mNumMeshes));
                const aiMesh &mesh = *scene->mMeshes[node->mMeshes[m]];
                for (unsigned v = 0; v < mesh.mNumVertices; ++v)
                {
                    const aiVector3D &p = mesh.mVertices[v];
                    const Eigen::Vector4d placed = transform * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
                    sum += options.scale.cwiseProduct(placed.head<3>());
                    ++count;
                }
            }
            for (unsigned c = 0; c < node->mNumChildren; ++c)
                pending.emplace_back(node->mChildren[c], transform);
        }
        if (count == 0 || !sum.allFinite())
            throw InputError(path, "", "at least one finite vertex");
        return sum / static_cast<double>(count);
    }
}  // namespace burstar
