#pragma once

#include <stdexcept>
#include <string>

namespace burstar
{
    /// Thrown for bad input files or values. what() reads "FILE: FIELD: expected ..." so that a user can find
    /// and fix the offending entry; file() and field() give the parts separately.
    class InputError : public std::runtime_error
    {
    public:
        InputError(std::string file, std::string field, const std::string &expected)
          : std::runtime_error(compose(file, field, expected)), file_(std::move(file)), field_(std::move(field))
        {
        }

        const std::string &file() const { return file_; }
        const std::string &field() const { return field_; }

    private:
        static std::string compose(const std::string &file, const std::string &field, const std::string &expected)
        {
            std::string message = file.empty() ? std::string("<input>") : file;
            if (!field.empty())
                message += ": " + field;
            return message + ": " + expected;
        }

        std::string file_;
        std::string field_;
    };
}  // namespace burstar
