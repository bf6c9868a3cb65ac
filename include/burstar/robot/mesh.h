#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

namespace burstar
{
    /// A ball: every point within radius of centre.
    struct BoundingSphere
    {
        Eigen::Vector3d centre{Eigen::Vector3d::Zero()};
        double radius{0.0};
    };

    /// A triangle mesh in its own frame (metres): vertices and triangles indexing them, counter-clockwise seen
    /// from outside when the mesh bounds a solid. Immutable once built; shapes share one mesh through
    /// std::shared_ptr<const Mesh>, and every query is const and thread-safe.
    ///
    /// Construction merges vertices with identical coordinates (STL files repeat every corner per triangle),
    /// drops triangles that name one vertex twice (they have no area), vertices no triangle uses, and all but
    /// one of triangles with the same three vertices (double-sided files list each face once per side), and
    /// turns triangles so that neighbours agree and each connected part encloses a positive volume. The queries
    /// answer for what is left.
    class Mesh
    {
    public:
        using Triangle = std::array<std::uint32_t, 3>;

        /// Throws std::invalid_argument for a non-finite vertex, an index out of range or no triangle with
        /// three distinct vertices. The file readers check these first and name the file and the entry.
        Mesh(std::vector<Eigen::Vector3d> vertices, std::vector<Triangle> triangles);

        const std::vector<Eigen::Vector3d> &vertices() const { return vertices_; }
        const std::vector<Triangle> &triangles() const { return triangles_; }

        /// A small ball containing every vertex, hence the whole mesh (Welzl's smallest ball up to rounding).
        const BoundingSphere &boundingSphere() const { return boundingSphere_; }
        /// The largest distance of a vertex from the mesh frame's origin: the ball about the origin that holds
        /// the mesh, as Shape::boundingRadius() needs it.
        double originRadius() const { return originRadius_; }
        const Eigen::AlignedBox3d &bounds() const { return bounds_; }

        /// True when every edge is shared by exactly two triangles that traverse it in opposite directions (after
        /// the clean-up above): the surface is watertight and orientable, so it bounds a solid and contains()
        /// applies.
        bool closed() const { return closed_; }

        /// The largest distance from the line through a with unit direction u of any point of the mesh placed at
        /// pose (a rigid transform into the frame of a and u). Exact: the distance to a line is convex, so it
        /// peaks at a vertex; a bounding-volume tree prunes the vertices that cannot be farthest.
        double farthestFromLine(const Eigen::Isometry3d &pose, const Eigen::Vector3d &a,
                                const Eigen::Vector3d &u) const;

        /// One vertex (an index into vertices()) of each connected part of the surface: a shape that meets no
        /// surface of a closed mesh lies inside it when one of these points does (the containment tests of the
        /// collision checker).
        const std::vector<std::uint32_t> &partVertices() const { return partVertices_; }

        /// Distance from a point (mesh frame) to the nearest point of the surface.
        double surfaceDistance(const Eigen::Vector3d &point) const;
        /// The nearest point of the surface to point (mesh frame).
        Eigen::Vector3d closestSurfacePoint(const Eigen::Vector3d &point) const;

        /// For a closed mesh: whether the point (mesh frame) lies inside the solid it bounds (points on the
        /// surface may go either way). Always false for an open mesh, which bounds no solid.
        bool contains(const Eigen::Vector3d &point) const;

        /// Distance to the solid for a closed mesh (0 inside), to the surface for an open one.
        double distanceToSolid(const Eigen::Vector3d &point) const;

    private:
        struct Node
        {
            Eigen::AlignedBox3d box;
            Eigen::Vector3d centre{Eigen::Vector3d::Zero()};  ///< of the ball around the vertices below
            double radius{0.0};
            std::uint32_t first{0};  ///< leaf: first entry of order_; inner node: its right child (the left one
                                     ///< follows it)
            std::uint32_t count{0};  ///< leaf: number of triangles; 0 for an inner node
        };

        std::uint32_t buildTree(std::uint32_t begin, std::uint32_t end, const std::vector<Eigen::Vector3d> &centroids);
        /// Crossings of the ray point + t * direction (t > 0) with the surface, or -1 when the ray passes too
        /// close to an edge or a vertex to count them reliably.
        int crossings(const Eigen::Vector3d &point, const Eigen::Vector3d &direction) const;

        std::vector<Eigen::Vector3d> vertices_;
        std::vector<Triangle> triangles_;
        BoundingSphere boundingSphere_;
        double originRadius_{0.0};
        Eigen::AlignedBox3d bounds_;
        bool closed_{false};
        std::vector<Node> nodes_;
        std::vector<std::uint32_t> order_;  ///< triangle indices, leaf by leaf
        std::vector<std::uint32_t> partVertices_;
    };
}  // namespace burstar
