#include "yaml_field.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "burstar/error.h"

namespace burstar
{
    namespace yaml_input
    {
        YAML::Node loadFile(const std::string &file)
        {
            std::error_code ignored;
            // An ifstream opens a directory without complaint on Linux and then reads nothing, which would look
            // like an empty document rather than a wrong path.
            if (std::filesystem::is_directory(file, ignored))
                throw InputError(file, "", "cannot read file (it is a directory)");
            std::ifstream stream(file, std::ios::binary);
            if (!stream)
                throw InputError(file, "", "cannot read file");
            std::ostringstream text;
            text << stream.rdbuf();
            if (stream.bad())
                throw InputError(file, "", "cannot read file");
            return parseText(text.str(), file);
        }

        YAML::Node parseText(const std::string &text, const std::string &file)
        {
            try
            {
                return YAML::Load(text);
            }
            catch (const YAML::ParserException &error)
            {
                const std::string where = error.mark.is_null() ? "" : "line " + std::to_string(error.mark.line + 1);
                throw InputError(file, where, "expected valid YAML (" + error.msg + ")");
            }
            catch (const YAML::Exception &error)
            {
                throw InputError(file, "", "expected valid YAML (" + error.msg + ")");
            }
        }

        Field::Field(YAML::Node node, std::string file, std::string path)
          : node_(std::move(node)), file_(std::move(file)), path_(std::move(path))
        {
        }

        bool Field::present() const
        {
            return node_.IsDefined() && !node_.IsNull();
        }

        bool Field::isMap() const
        {
            return present() && node_.IsMap();
        }

        bool Field::isSequence() const
        {
            return present() && node_.IsSequence();
        }

        bool Field::isScalar() const
        {
            return present() && node_.IsScalar();
        }

        Field Field::child(const YAML::Node &node, std::string path) const
        {
            return Field(node, file_, std::move(path));
        }

        Field Field::operator[](const std::string &key) const
        {
            const std::string childPath = path_.empty() ? key : path_ + "." + key;
            if (!present())
                return child(YAML::Node(YAML::NodeType::Undefined), childPath);
            requireMap();
            try
            {
                // Subscripting a const node never inserts the key, so lookups leave the document unchanged.
                const YAML::Node &constNode = node_;
                return child(constNode[key], childPath);
            }
            catch (const YAML::Exception &error)
            {
                fail("cannot be read (" + error.msg + ")");
            }
        }

        void Field::requireMap(const std::string &what) const
        {
            if (!isMap())
                expected(what);
        }

        std::vector<Field> Field::elements(const std::string &what) const
        {
            if (!isSequence())
                expected(what);
            std::vector<Field> result;
            result.reserve(node_.size());
            for (std::size_t index = 0; index < node_.size(); ++index)
            {
                const YAML::Node &constNode = node_;
                result.push_back(child(constNode[index], path_ + "[" + std::to_string(index) + "]"));
            }
            return result;
        }

        std::vector<Field> Field::optionalElements(const std::string &what) const
        {
            if (!present())
                return {};
            return elements(what);
        }

        double Field::number() const
        {
            if (!isScalar())
                expected("a number");
            double value = 0.0;
            try
            {
                value = node_.as<double>();
            }
            catch (const YAML::Exception &)
            {
                expected("a number");
            }
            if (!std::isfinite(value))
                expected("a finite number");
            return value;
        }

        double Field::nonNegativeNumber() const
        {
            const double value = number();
            if (value < 0.0)
                expected("a number >= 0");
            return value;
        }

        double Field::positiveNumber() const
        {
            const double value = number();
            if (value <= 0.0)
                expected("a number > 0");
            return value;
        }

        double Field::numberOr(double fallback) const
        {
            return present() ? number() : fallback;
        }

        bool Field::boolean() const
        {
            if (!isScalar())
                expected("true or false");
            try
            {
                return node_.as<bool>();
            }
            catch (const YAML::Exception &)
            {
                expected("true or false");
            }
        }

        int Field::integer() const
        {
            if (!isScalar())
                expected("an integer");
            try
            {
                return node_.as<int>();
            }
            catch (const YAML::Exception &)
            {
                expected("an integer");
            }
        }

        std::string Field::text() const
        {
            if (!isScalar())
                expected("a string");
            return node_.Scalar();
        }

        std::string Field::textOr(const std::string &fallback) const
        {
            return present() ? text() : fallback;
        }

        void Field::fail(const std::string &message) const
        {
            throw InputError(file_, path_, message);
        }

        void Field::expected(const std::string &what) const
        {
            fail("expected " + what + ", got " + describe());
        }

        std::string Field::describe() const
        {
            if (!present())
                return "nothing";
            if (node_.IsMap())
                return "a map";
            if (node_.IsSequence())
                return "a list of " + std::to_string(node_.size());
            // Quote the scalar so that an empty string or trailing blanks stay visible; cut long ones short.
            const std::size_t maxShown = 40;
            const std::string &scalar = node_.Scalar();
            if (scalar.size() > maxShown)
                return "'" + scalar.substr(0, maxShown) + "...'";
            return "'" + scalar + "'";
        }
    }  // namespace yaml_input
}  // namespace burstar
