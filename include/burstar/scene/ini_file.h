#pragma once

#include <string>
#include <vector>

namespace burstar
{
    /// The INI layout that boost::program_options reads, as OMPL's benchmark files and OMPL.app's problem files
    /// are written: `[section]` headers, `key = value` lines, `#` starting a comment anywhere and `;` a comment
    /// line. Shared by burstar bench's own .cfg files and OMPL.app's: the lines, and the values' checks, each
    /// failure an InputError naming FILE:LINE, the qualified key and what was expected.
    class IniFile
    {
    public:
        struct Entry
        {
            std::string section;  ///< lower-cased
            std::string key;      ///< lower-cased, without the section
            std::string value;
            int line;

            std::string qualifiedKey() const { return section + "." + key; }
        };

        /// sections: the allowed section names (lower case); sectionsExpected: what an error says of them.
        IniFile(std::string path, std::vector<std::string> sections, std::string sectionsExpected);

        /// The whole text of the file at path; an InputError naming path and what (a readable what) when it is
        /// missing, unreadable or a directory (which an ifstream would open and read as empty).
        static std::string readText(const std::string &path, const std::string &what);

        /// Splits text into entries; headers and syntax are checked here, keys by the caller.
        std::vector<Entry> entries(const std::string &text) const;

        const std::string &path() const { return path_; }
        /// FILE:LINE.
        std::string at(int line) const;
        [[noreturn]] void fail(const Entry &entry, const std::string &expected) const;

        /// A finite number.
        double number(const Entry &entry) const;
        /// A finite number > 0 (>= 0 with allowZero).
        double positive(const Entry &entry, bool allowZero = false) const;
        /// A whole number from minimum to 10^8.
        unsigned count(const Entry &entry, unsigned minimum) const;
        /// true/false, 1/0, yes/no, on/off (what boost::program_options takes for a bool).
        bool boolean(const Entry &entry) const;
        /// An existing regular file, relative to the file's folder unless absolute; what names it in the error
        /// ("file", "mesh file").
        std::string existingFile(const Entry &entry, const std::string &what = "file") const;

        /// Keys and sections are compared in lower case.
        static std::string lowerCase(std::string text);

    private:
        std::string path_;
        std::vector<std::string> sections_;
        std::string sectionsExpected_;
    };
}  // namespace burstar
