#pragma once

// Command-line options of the form --name VALUE or --name=VALUE, shared by the subcommands.

#include <map>
#include <string>
#include <vector>

#include "burstar/robot/urdf_loader.h"

namespace burstar::cli
{
    struct OptionSpec
    {
        std::string name;         ///< with the dashes: "--robot"
        bool repeatable{false};   ///< may be given several times (--set)
        bool flag{false};         ///< takes no value
    };

    class Options
    {
    public:
        /// Parses argv[1..argc); throws UsageError for an unknown option or a missing value. Returns false when
        /// --help was given (the caller prints its usage).
        bool parse(int argc, char **argv, const std::vector<OptionSpec> &specs, const std::string &command);

        bool has(const std::string &name) const { return values_.count(name) != 0; }
        /// The value of a single-valued option; fallback when absent.
        std::string get(const std::string &name, const std::string &fallback = "") const;
        const std::vector<std::string> &all(const std::string &name) const;
        /// Throws UsageError naming the first missing option.
        void require(const std::vector<std::string> &names, const std::string &command) const;
        /// Positional arguments, in order.
        const std::vector<std::string> &positional() const { return positional_; }

    private:
        std::map<std::string, std::vector<std::string>> values_;
        std::vector<std::string> positional_;
    };

    /// A number from the command line, or an InputError on that option saying what was expected.
    double parseNumber(const std::string &text, const std::string &option, const std::string &expected);

    /// The robot loader's options from the values of --package-path (each DIR[:DIR...], in the order given).
    RobotLoadOptions robotLoadOptions(const std::vector<std::string> &packagePaths);
}  // namespace burstar::cli
