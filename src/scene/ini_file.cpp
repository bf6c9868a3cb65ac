#include "burstar/scene/ini_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <boost/filesystem.hpp>

#include "burstar/error.h"

namespace fs = boost::filesystem;

namespace burstar
{
    namespace
    {
        std::string trim(const std::string &text)
        {
            const auto begin = text.find_first_not_of(" \t\r\n");
            if (begin == std::string::npos)
                return "";
            const auto end = text.find_last_not_of(" \t\r\n");
            return text.substr(begin, end - begin + 1);
        }

    }  // namespace

    std::string IniFile::lowerCase(std::string text)
    {
        std::transform(text.begin(), text.end(), text.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        return text;
    }

    IniFile::IniFile(std::string path, std::vector<std::string> sections, std::string sectionsExpected)
      : path_(std::move(path)), sections_(std::move(sections)), sectionsExpected_(std::move(sectionsExpected))
    {
    }

    std::string IniFile::readText(const std::string &path, const std::string &what)
    {
        boost::system::error_code error;
        if (fs::is_directory(path, error))
            throw InputError(path, "", "a readable " + what + " (this is a directory)");
        std::ifstream in(path);
        if (!in)
            throw InputError(path, "", "a readable " + what);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

    std::string IniFile::at(int line) const
    {
        return path_ + ":" + std::to_string(line);
    }

    void IniFile::fail(const Entry &entry, const std::string &expected) const
    {
        throw InputError(at(entry.line), entry.qualifiedKey(), expected);
    }

    std::vector<IniFile::Entry> IniFile::entries(const std::string &text) const
    {
        std::vector<Entry> result;
        std::istringstream lines(text);
        std::string raw, section;
        int number = 0;
        while (std::getline(lines, raw))
        {
            ++number;
            const std::string line = trim(raw.substr(0, raw.find('#')));
            if (line.empty() || line[0] == ';')
                continue;
            if (line.front() == '[')
            {
                if (line.back() != ']')
                    throw InputError(at(number), "", "a section header '[name]', got '" + line + "'");
                section = lowerCase(trim(line.substr(1, line.size() - 2)));
                if (std::find(sections_.begin(), sections_.end(), section) == sections_.end())
                    throw InputError(at(number), "[" + section + "]", sectionsExpected_);
                continue;
            }
            const auto equals = line.find('=');
            if (equals == std::string::npos)
                throw InputError(at(number), "", "'key = value', got '" + line + "'");
            Entry entry{section, lowerCase(trim(line.substr(0, equals))), trim(line.substr(equals + 1)), number};
            if (entry.key.empty())
                throw InputError(at(number), "", "a key before '='");
            if (section.empty())
                throw InputError(at(number), entry.key, "the key inside a section ([problem], [benchmark] or [planner])");
            result.push_back(std::move(entry));
        }
        return result;
    }

    double IniFile::number(const Entry &entry) const
    {
        char *stop = nullptr;
        errno = 0;
        const double value = std::strtod(entry.value.c_str(), &stop);
        if (entry.value.empty() || stop != entry.value.c_str() + entry.value.size() || errno == ERANGE ||
            !std::isfinite(value))
            fail(entry, "a finite number, got '" + entry.value + "'");
        return value;
    }

    double IniFile::positive(const Entry &entry, bool allowZero) const
    {
        char *stop = nullptr;
        errno = 0;
        const double value = std::strtod(entry.value.c_str(), &stop);
        const bool parsed = !entry.value.empty() && stop == entry.value.c_str() + entry.value.size() &&
                            errno != ERANGE && std::isfinite(value);
        if (!parsed || value < 0.0 || (!allowZero && value == 0.0))
            fail(entry, std::string("a finite number ") + (allowZero ? ">= 0" : "> 0") + ", got '" + entry.value +
                            "'");
        return value;
    }

    unsigned IniFile::count(const Entry &entry, unsigned minimum) const
    {
        const bool digits = !entry.value.empty() && std::all_of(entry.value.begin(), entry.value.end(),
                                                                [](unsigned char c) { return std::isdigit(c); });
        errno = 0;
        const unsigned long value = digits ? std::strtoul(entry.value.c_str(), nullptr, 10) : 0;
        if (!digits || errno == ERANGE || value < minimum || value > 100'000'000ul)
            fail(entry, "a whole number >= " + std::to_string(minimum) + ", got '" + entry.value + "'");
        return static_cast<unsigned>(value);
    }

    bool IniFile::boolean(const Entry &entry) const
    {
        const std::string value = lowerCase(entry.value);
        if (value == "1" || value == "true" || value == "yes" || value == "on")
            return true;
        if (value == "0" || value == "false" || value == "no" || value == "off")
            return false;
        fail(entry, "true or false (1/0, yes/no, on/off), got '" + entry.value + "'");
    }

    std::string IniFile::existingFile(const Entry &entry, const std::string &what) const
    {
        if (entry.value.empty())
            fail(entry, "a " + what + " path (relative to the config file)");
        fs::path file(entry.value);
        if (file.is_relative())
            file = fs::absolute(fs::path(path_)).parent_path() / file;
        file = file.lexically_normal();
        // The error-code overload: the throwing one aborts the tool on a name too long for the system.
        boost::system::error_code error;
        const fs::file_status status = fs::status(file, error);
        if (fs::is_regular_file(status))
            return file.string();
        std::string problem = "does not exist";
        if (fs::is_directory(status))
            problem = "is a directory";
        else if (error && error != boost::system::errc::no_such_file_or_directory)
            problem = "cannot be read (" + error.message() + ")";
        fail(entry, "an existing " + what + "; '" + file.string() + "' " + problem);
    }
}  // namespace burstar
