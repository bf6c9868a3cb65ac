#pragma once

// Meshes the tests make themselves, and writers for the file formats the loader reads: ASCII and binary STL, OBJ
// and COLLADA. Every solid is triangulated counter-clockwise seen from outside.

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "burstar/robot/mesh.h"

namespace burstar_test
{
    struct TriangleSoup
    {
        std::vector<Eigen::Vector3d> vertices;
        std::vector<burstar::Mesh::Triangle> triangles;

        void addQuad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d)
        {
            triangles.push_back({a, b, c});
            triangles.push_back({a, c, d});
        }

        burstar::Mesh mesh() const { return burstar::Mesh(vertices, triangles); }

        /// Enclosed volume by the divergence theorem: positive when the triangles face outwards.
        double signedVolume() const
        {
            double sum = 0.0;
            for (const auto &t : triangles)
                sum += vertices[t[0]].dot(vertices[t[1]].cross(vertices[t[2]]));
            return sum / 6.0;
        }
    };

    /// An axis-aligned box with full side lengths sides, centred at centre: 8 vertices, 12 triangles.
    inline TriangleSoup boxMesh(const Eigen::Vector3d &sides, const Eigen::Vector3d &centre = Eigen::Vector3d::Zero())
    {
        TriangleSoup soup;
        for (int corner = 0; corner < 8; ++corner)
            soup.vertices.push_back(centre + 0.5 * Eigen::Vector3d((corner & 1) ? sides.x() : -sides.x(),
                                                                   (corner & 2) ? sides.y() : -sides.y(),
                                                                   (corner & 4) ? sides.z() : -sides.z()));
        // Corner bits: 1 = +x, 2 = +y, 4 = +z.
        soup.addQuad(0, 2, 3, 1);  // -z
        soup.addQuad(4, 5, 7, 6);  // +z
        soup.addQuad(0, 1, 5, 4);  // -y
        soup.addQuad(2, 6, 7, 3);  // +y
        soup.addQuad(0, 4, 6, 2);  // -x
        soup.addQuad(1, 3, 7, 5);  // +x
        return soup;
    }

    /// A cylinder of radius r and length l along z, centred at the origin, with segments side quads and two
    /// fan-triangulated caps. Its vertices lie on the true cylinder, so the mesh is inscribed in it.
    inline TriangleSoup cylinderMesh(double r, double l, int segments)
    {
        TriangleSoup soup;
        for (int end = 0; end < 2; ++end)
            for (int k = 0; k < segments; ++k)
            {
                const double angle = 2.0 * M_PI * k / segments;
                soup.vertices.emplace_back(r * std::cos(angle), r * std::sin(angle), end ? 0.5 * l : -0.5 * l);
            }
        const auto bottomCentre = static_cast<std::uint32_t>(soup.vertices.size());
        soup.vertices.emplace_back(0.0, 0.0, -0.5 * l);
        soup.vertices.emplace_back(0.0, 0.0, 0.5 * l);
        const std::uint32_t topCentre = bottomCentre + 1;
        const auto n = static_cast<std::uint32_t>(segments);
        for (std::uint32_t k = 0; k < n; ++k)
        {
            const std::uint32_t next = (k + 1) % n;
            soup.addQuad(k, next, n + next, n + k);
            soup.triangles.push_back({bottomCentre, next, k});
            soup.triangles.push_back({topCentre, n + k, n + next});
        }
        return soup;
    }

    /// A closed, non-convex "U": a 3 x 1 x 1 block with a 1 x 1 notch cut from the middle of its top (x in
    /// [1, 2], z in [0.5, 1] is outside), extruded along y in [0, 1]. Built from the U's outline in the x-z plane.
    inline TriangleSoup notchedBlockMesh()
    {
        // Outline counter-clockwise seen from -y (x right, z up).
        const std::vector<Eigen::Vector2d> outline = {{0, 0}, {3, 0}, {3, 1},   {2, 1},
                                                      {2, 0.5}, {1, 0.5}, {1, 1}, {0, 1}};
        TriangleSoup soup;
        const auto n = static_cast<std::uint32_t>(outline.size());
        for (int side = 0; side < 2; ++side)
            for (const auto &p : outline)
                soup.vertices.emplace_back(p.x(), side ? 1.0 : 0.0, p.y());
        for (std::uint32_t k = 0; k < n; ++k)
            soup.addQuad(k, n + k, n + (k + 1) % n, (k + 1) % n);
        // The two U faces as three convex pieces: left post, bottom bar, right post (fan triangles). An outline
        // counter-clockwise in (x, z) faces -y, which is outwards for the front (y = 0); the back is reversed.
        const std::vector<std::vector<std::uint32_t>> pieces = {{0, 5, 6, 7}, {0, 1, 4, 5}, {1, 2, 3, 4}};
        for (const auto &piece : pieces)
        {
            soup.triangles.push_back({piece[0], piece[1], piece[2]});
            soup.triangles.push_back({piece[0], piece[2], piece[3]});
            soup.triangles.push_back({n + piece[0], n + piece[2], n + piece[1]});
            soup.triangles.push_back({n + piece[0], n + piece[3], n + piece[2]});
        }
        return soup;
    }

    /// Whether p lies inside the notched block (analytic, for comparison with Mesh::contains).
    inline bool insideNotchedBlock(const Eigen::Vector3d &p)
    {
        if (p.x() < 0 || p.x() > 3 || p.y() < 0 || p.y() > 1 || p.z() < 0 || p.z() > 1)
            return false;
        return !(p.x() > 1 && p.x() < 2 && p.z() > 0.5);
    }

    inline std::string numbers(const Eigen::Vector3d &v)
    {
        std::ostringstream out;
        out.precision(17);
        out << v.x() << " " << v.y() << " " << v.z();
        return out.str();
    }

    inline void writeAsciiStl(const std::string &path, const TriangleSoup &soup)
    {
        std::ofstream out(path);
        out << "solid test\n";
        for (const auto &t : soup.triangles)
        {
            out << "facet normal 0 0 0\n outer loop\n";
            for (const std::uint32_t v : t)
                out << "  vertex " << numbers(soup.vertices[v]) << "\n";
            out << " endloop\nendfacet\n";
        }
        out << "endsolid test\n";
    }

    inline void writeBinaryStl(const std::string &path, const TriangleSoup &soup)
    {
        std::ofstream out(path, std::ios::binary);
        const std::string header(80, ' ');
        out.write(header.data(), 80);
        const auto count = static_cast<std::uint32_t>(soup.triangles.size());
        out.write(reinterpret_cast<const char *>(&count), 4);
        for (const auto &t : soup.triangles)
        {
            float values[12] = {0, 0, 0};
            for (int c = 0; c < 3; ++c)
                for (int k = 0; k < 3; ++k)
                    values[3 + 3 * c + k] = static_cast<float>(soup.vertices[t[c]][k]);
            out.write(reinterpret_cast<const char *>(values), sizeof(values));
            const std::uint16_t attributes = 0;
            out.write(reinterpret_cast<const char *>(&attributes), 2);
        }
    }

    inline void writeObj(const std::string &path, const TriangleSoup &soup)
    {
        std::ofstream out(path);
        for (const auto &v : soup.vertices)
            out << "v " << numbers(v) << "\n";
        for (const auto &t : soup.triangles)
            out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
    }

    /// COLLADA 1.4.1 with one geometry; unitMeter <= 0 writes no <unit>, nodeMatrix (row-major 4x4 text, empty for
    /// none) goes on the node that instantiates the geometry.
    inline void writeCollada(const std::string &path, const TriangleSoup &soup, double unitMeter,
                             const std::string &upAxis, const std::string &nodeMatrix = "")
    {
        std::ofstream out(path);
        out.precision(17);
        out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
               "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n  <asset>";
        if (unitMeter > 0)
            out << "<unit meter=\"" << unitMeter << "\" name=\"unit\"/>";
        out << "<up_axis>" << upAxis << "</up_axis></asset>\n"
            << "  <library_geometries><geometry id=\"g\"><mesh>\n"
            << "    <source id=\"p\"><float_array id=\"pa\" count=\"" << 3 * soup.vertices.size() << "\">";
        for (const auto &v : soup.vertices)
            out << numbers(v) << " ";
        out << "</float_array><technique_common><accessor source=\"#pa\" count=\"" << soup.vertices.size()
            << "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
               "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
               "    <vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices>\n"
            << "    <triangles count=\"" << soup.triangles.size()
            << "\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>";
        for (const auto &t : soup.triangles)
            out << t[0] << " " << t[1] << " " << t[2] << " ";
        out << "</p></triangles>\n  </mesh></geometry></library_geometries>\n"
               "  <library_visual_scenes><visual_scene id=\"s\"><node id=\"n\">";
        if (!nodeMatrix.empty())
            out << "<matrix>" << nodeMatrix << "</matrix>";
        out << "<instance_geometry url=\"#g\"/></node></visual_scene></library_visual_scenes>\n"
               "  <scene><instance_visual_scene url=\"#s\"/></scene>\n</COLLADA>\n";
    }
}  // namespace burstar_test
