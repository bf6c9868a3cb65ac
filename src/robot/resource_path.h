#pragma once

// Internal to src/robot: turns the filename of a URDF <mesh> into a path, as ROS tools resolve them.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace burstar::detail
{
    /// Why a filename names no file we can look for; the caller adds the URDF, link and field.
    struct ResourceError : std::runtime_error
    {
        using std::runtime_error::runtime_error;
    };

    class ResourceLocator
    {
    public:
        /// searchPath: the directories package:// names are looked up in, in order.
        ResourceLocator(std::string baseDirectory, std::vector<std::string> searchPath);

        /// "package://NAME/REST" -> ROOT/REST for the first package root of that name on the search path;
        /// "file:///abs" and "/abs" as they are; any other relative name against the base directory. Other URI
        /// schemes and unknown packages throw ResourceError. Whether the file exists is left to the reader.
        std::string resolve(const std::string &filename);

        const std::vector<std::string> &searchPath() const { return searchPath_; }

    private:
        std::string packageRoot(const std::string &name);

        std::string baseDirectory_;
        std::vector<std::string> searchPath_;
        std::map<std::string, std::string> roots_;  ///< packages found so far
    };

    /// "a:b::c" -> {"a", "b", "c"}: the entries of a colon-separated search path, empty ones dropped.
    std::vector<std::string> splitSearchPath(const std::string &text);
}  // namespace burstar::detail
