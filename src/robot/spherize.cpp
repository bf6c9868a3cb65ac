#include "burstar/robot/spherize.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <tinyxml.h>

#include "burstar/error.h"

namespace burstar
{
    namespace
    {
        std::string text(double value)
        {
            std::ostringstream out;
            out.precision(9);
            out << value;
            return out.str();
        }

        /// value written with 9 significant digits, rounded up so that reading it back gives at least value.
        std::string textAtLeast(double value)
        {
            for (double candidate = value;; candidate = std::nextafter(candidate + std::abs(candidate) * 1e-9, 1e300))
            {
                const std::string written = text(candidate);
                if (std::strtod(written.c_str(), nullptr) >= value)
                    return written;
            }
        }

        std::string millimetres(double metres)
        {
            std::ostringstream out;
            out.precision(3);
            out << metres * 1000.0 << " mm";
            return out.str();
        }

        /// XML comments may not hold "--".
        std::string commentSafe(std::string text)
        {
            for (std::size_t at; (at = text.find("--")) != std::string::npos;)
                text.replace(at, 2, "- -");
            return text;
        }

        std::string readText(const std::string &path)
        {
            std::ifstream in(path, std::ios::binary);
            if (!in)
                throw InputError(path, "", "cannot read file");
            return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        }

        /// One <collision> with a sphere at centre (link frame), its radius written outwards.
        TiXmlElement sphereCollision(const std::string &name, const Eigen::Vector3d &centre, double radius)
        {
            TiXmlElement collision("collision");
            collision.SetAttribute("name", name);
            TiXmlElement origin("origin");
            Eigen::Vector3d written;
            std::string xyz;
            for (int axis = 0; axis < 3; ++axis)
            {
                const std::string coordinate = text(centre[axis]);
                written[axis] = std::strtod(coordinate.c_str(), nullptr);
                xyz += (axis ? " " : "") + coordinate;
            }
            origin.SetAttribute("xyz", xyz);
            origin.SetAttribute("rpy", "0 0 0");
            collision.InsertEndChild(origin);
            // The written centre moved by its rounding: the radius grows by as much, and by a hair for the
            // rounding of the link-frame transform that placed it.
            const double grown = radius + (written - centre).norm() + 1e-12 * (1.0 + centre.norm());
            TiXmlElement geometry("geometry");
            TiXmlElement sphere("sphere");
            sphere.SetAttribute("radius", textAtLeast(grown));
            geometry.InsertEndChild(sphere);
            collision.InsertEndChild(geometry);
            return collision;
        }
    }  // namespace

    SpherizedRobot spherizeRobot(const std::string &urdfPath, const SpherizeOptions &options)
    {
        // The loader's checks and mesh search decide what the meshes are; the XML is only rewritten.
        const auto robot = loadRobot(urdfPath, "", options.loading);
        TiXmlDocument document;
        document.Parse(readText(urdfPath).c_str());
        TiXmlElement *root = document.RootElement();
        if (document.Error() || !root)
            throw InputError(urdfPath, "", "an XML document tinyxml can read");

        SpherizedRobot result;
        TiXmlComment banner;
        banner.SetValue(" Collision meshes replaced by spheres by burstar spherize: the spheres of each former "
                        "mesh hold every point of it (its solid when closed, else its surface). ");
        root->InsertBeforeChild(root->FirstChild(), banner);
        for (TiXmlElement *linkElement = root->FirstChildElement("link"); linkElement;
             linkElement = linkElement->NextSiblingElement("link"))
        {
            const char *linkName = linkElement->Attribute("name");
            const int linkIndex = linkName ? robot->linkIndex(linkName) : -1;
            if (linkIndex < 0)
                continue;
            const Link &link = robot->links()[static_cast<std::size_t>(linkIndex)];
            std::size_t index = 0;
            TiXmlElement *collision = linkElement->FirstChildElement("collision");
            while (collision)
            {
                TiXmlElement *following = collision->NextSiblingElement("collision");
                if (index >= link.shapes.size())
                    throw InputError(urdfPath, "link '" + link.name + "'",
                                     "as many collision elements as the loader read");
                const Shape &shape = link.shapes[index];
                if (shape.type == ShapeType::Mesh)
                {
                    SpherizedMesh spherized;
                    spherized.link = link.name;
                    spherized.collision = index;
                    const TiXmlElement *geometry = collision->FirstChildElement("geometry");
                    const TiXmlElement *mesh = geometry ? geometry->FirstChildElement("mesh") : nullptr;
                    const char *filename = mesh ? mesh->Attribute("filename") : nullptr;
                    spherized.filename = filename ? filename : "";
                    spherized.triangles = shape.mesh->triangles().size();
                    try
                    {
                        spherized.cover = coverMesh(*shape.mesh, options.cover);
                    }
                    catch (const std::runtime_error &error)
                    {
                        throw InputError(urdfPath, "link '" + link.name + "' collision mesh '" + spherized.filename +
                                                       "'",
                                         error.what());
                    }
                    const SphereCover &cover = spherized.cover;
                    TiXmlComment note;
                    note.SetValue(commentSafe(" mesh '" + spherized.filename + "' (" +
                                              std::to_string(spherized.triangles) + " triangles, " +
                                              (cover.solid ? "closed" : "open") + "): " +
                                              std::to_string(cover.spheres.size()) + " spheres; they reach " +
                                              millimetres(cover.slackAtLeast) + " to " +
                                              millimetres(cover.slackAtMost) + " beyond it "));
                    linkElement->InsertBeforeChild(collision, note);
                    const char *name = collision->Attribute("name");
                    const std::string stem =
                        name && *name ? std::string(name) : link.name + "_collision" + std::to_string(index);
                    for (std::size_t s = 0; s < cover.spheres.size(); ++s)
                        linkElement->InsertBeforeChild(
                            collision, sphereCollision(stem + "_sphere" + std::to_string(s),
                                                       shape.pose * cover.spheres[s].centre, cover.spheres[s].radius));
                    linkElement->RemoveChild(collision);
                    result.meshes.push_back(std::move(spherized));
                }
                collision = following;
                ++index;
            }
        }
        TiXmlPrinter printer;
        printer.SetIndent("  ");
        document.Accept(&printer);
        result.urdf = printer.Str();
        return result;
    }
}  // namespace burstar
