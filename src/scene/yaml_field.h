#pragma once

// Internal to src/scene: typed access to a YAML tree that reports every problem as an InputError naming the file
// and the dotted path of the offending entry, so that no YAML::Exception reaches a caller.

#include <cstddef>
#include <exception>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "burstar/error.h"

namespace burstar
{
    namespace yaml_input
    {
        /// Reads and parses a whole file. Throws InputError(file, "", "cannot read file") or, for malformed text,
        /// InputError(file, "line N", "expected valid YAML (...)").
        YAML::Node loadFile(const std::string &file);
        YAML::Node parseText(const std::string &text, const std::string &file);

        /// A YAML node and the path that names it, e.g. "world.collision_objects[2].primitives[0]".
        /// A field may be absent (the key is missing or its value is null); the typed readers then fail, which
        /// lets callers chain lookups through optional parents and decide at the leaf whether absence is fine.
        class Field
        {
        public:
            Field(YAML::Node node, std::string file, std::string path);

            /// True when the key exists and its value is not null: `pose:` with nothing after it counts as absent.
            bool present() const;
            const std::string &path() const { return path_; }
            const std::string &file() const { return file_; }

            /// The value under key. This field must be a map or absent; an absent field has absent children.
            Field operator[](const std::string &key) const;

            bool isMap() const;
            bool isSequence() const;
            bool isScalar() const;

            /// The elements of a sequence; fails unless this is a sequence. what names the elements in the
            /// error, e.g. "a list of numbers".
            std::vector<Field> elements(const std::string &what = "a list") const;
            /// Like elements(), but an absent field is an empty list.
            std::vector<Field> optionalElements(const std::string &what = "a list") const;

            void requireMap(const std::string &what = "a map") const;

            double number() const;  ///< a finite number
            double nonNegativeNumber() const;
            double positiveNumber() const;
            double numberOr(double fallback) const;  ///< fallback when absent
            bool boolean() const;
            int integer() const;
            std::string text() const;  ///< any scalar, as written
            std::string textOr(const std::string &fallback) const;

            /// Throws InputError(file, path, message); message is the whole complaint, e.g. "cones are not supported".
            [[noreturn]] void fail(const std::string &message) const;
            /// Throws InputError(file, path, "expected WHAT, got ...") describing what the file holds instead.
            [[noreturn]] void expected(const std::string &what) const;

        private:
            Field child(const YAML::Node &node, std::string path) const;
            std::string describe() const;  ///< what the node is, for "expected X, got Y"

            YAML::Node node_;
            std::string file_;
            std::string path_;
        };

        /// Runs read() and turns whatever escapes it into an InputError naming file: the parsers promise callers
        /// a single exception type, and a yaml-cpp or library exception would otherwise lose the file name.
        template <typename Read>
        auto withInputErrors(const std::string &file, Read &&read) -> decltype(read())
        {
            try
            {
                return read();
            }
            catch (const InputError &)
            {
                throw;
            }
            catch (const YAML::Exception &error)
            {
                throw InputError(file, "", "expected valid input (" + error.msg + ")");
            }
            catch (const std::exception &error)
            {
                throw InputError(file, "", std::string("cannot be read (") + error.what() + ")");
            }
        }
    }  // namespace yaml_input
}  // namespace burstar
