#include "resource_path.h"

#include <algorithm>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <utility>

namespace fs = std::filesystem;

namespace burstar::detail
{
    namespace
    {
        // rospack crawls the whole tree below each entry; a few levels find the packages of a workspace's src/
        // folder without walking a home directory.
        constexpr int kCrawlDepth = 4;

        bool isDirectory(const fs::path &path)
        {
            std::error_code ignored;
            return fs::is_directory(path, ignored);
        }

        /// The <name> of the package.xml in directory, or "" when there is none.
        std::string manifestName(const fs::path &directory)
        {
            std::error_code ignored;
            const fs::path manifest = directory / "package.xml";
            if (!fs::is_regular_file(manifest, ignored))
                return "";
            std::ifstream in(manifest);
            const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            static const std::regex namePattern(R"(<name>\s*([^<\s]+)\s*</name>)");
            std::smatch match;
            return std::regex_search(text, match, namePattern) ? match[1].str() : "";
        }

        /// Breadth-first below root, subfolders in name order: the first folder whose package.xml names the
        /// package. Like rospack, the walk does not enter a package or a hidden folder.
        std::string crawl(const fs::path &root, const std::string &name)
        {
            std::deque<std::pair<fs::path, int>> queue{{root, 0}};
            while (!queue.empty())
            {
                const auto [directory, depth] = queue.front();
                queue.pop_front();
                const std::string found = manifestName(directory);
                if (!found.empty())
                {
                    if (found == name)
                        return directory.string();
                    continue;
                }
                if (depth == kCrawlDepth)
                    continue;
                std::vector<fs::path> children;
                std::error_code error;
                for (fs::directory_iterator it(directory, error), end; !error && it != end; it.increment(error))
                {
                    const std::string leaf = it->path().filename().string();
                    if (!leaf.empty() && leaf[0] != '.' && isDirectory(it->path()))
                        children.push_back(it->path());
                }
                std::sort(children.begin(), children.end());
                for (const fs::path &child : children)
                    queue.emplace_back(child, depth + 1);
            }
            return "";
        }
    }  // namespace

    ResourceLocator::ResourceLocator(std::string baseDirectory, std::vector<std::string> searchPath)
      : baseDirectory_(std::move(baseDirectory)), searchPath_(std::move(searchPath))
    {
    }

    std::string ResourceLocator::packageRoot(const std::string &name)
    {
        const auto known = roots_.find(name);
        if (known != roots_.end())
            return known->second;
        std::string root;
        // A folder named like the package wins, with or without a package.xml (a mesh folder copied beside a
        // robot needs none); then a package.xml naming it, as rospack finds packages.
        for (const std::string &entry : searchPath_)
        {
            const fs::path directory(entry);
            if (isDirectory(directory / name))
                root = (directory / name).string();
            else if (isDirectory(directory) && (directory.filename() == name || manifestName(directory) == name))
                root = directory.string();
            if (!root.empty())
                break;
        }
        for (std::size_t i = 0; i < searchPath_.size() && root.empty(); ++i)
            if (isDirectory(searchPath_[i]))
                root = crawl(searchPath_[i], name);
        if (root.empty())
        {
            std::string searched;
            for (const std::string &entry : searchPath_)
                searched += (searched.empty() ? "" : ", ") + entry;
            const std::string where = searched.empty() ? "the package path is empty" : "searched " + searched;
            throw ResourceError("package '" + name + "' was not found (" + where +
                                "; give --package-path DIR or set ROS_PACKAGE_PATH)");
        }
        roots_.emplace(name, root);
        return root;
    }

    std::string ResourceLocator::resolve(const std::string &filename)
    {
        if (filename.empty())
            throw ResourceError("a file name, file:// or package:// URI (got an empty name)");
        const std::string packageScheme = "package://", fileScheme = "file://";
        if (filename.rfind(packageScheme, 0) == 0)
        {
            const std::string rest = filename.substr(packageScheme.size());
            const std::size_t slash = rest.find('/');
            if (slash == 0 || slash == std::string::npos || slash + 1 == rest.size())
                throw ResourceError("package://NAME/PATH with a package name and a path inside it");
            return (fs::path(packageRoot(rest.substr(0, slash))) / rest.substr(slash + 1)).string();
        }
        std::string path = filename;
        if (filename.rfind(fileScheme, 0) == 0)
            path = filename.substr(fileScheme.size());
        else
        {
            const std::size_t scheme = filename.find("://");
            if (scheme != std::string::npos && filename.find('/') > scheme)
                throw ResourceError("a file name, file:// or package:// URI (burstar does not fetch '" +
                                    filename.substr(0, scheme) + "://' resources)");
        }
        if (path.empty())
            throw ResourceError("a path after file://");
        const fs::path candidate(path);
        if (candidate.is_absolute() || baseDirectory_.empty())
            return candidate.string();
        return (fs::path(baseDirectory_) / candidate).string();
    }

    std::vector<std::string> splitSearchPath(const std::string &text)
    {
        std::vector<std::string> entries;
        std::size_t begin = 0;
        while (begin <= text.size())
        {
            const std::size_t end = std::min(text.find(':', begin), text.size());
            if (end > begin)
                entries.push_back(text.substr(begin, end - begin));
            begin = end + 1;
        }
        return entries;
    }
}  // namespace burstar::detail
