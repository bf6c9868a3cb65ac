#include "options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "burstar/error.h"
#include "commands.h"

namespace burstar::cli
{
    bool Options::parse(int argc, char **argv, const std::vector<OptionSpec> &specs, const std::string &command)
    {
        for (int i = 1; i < argc; ++i)
        {
            std::string argument = argv[i];
            if (argument == "--help" || argument == "-h")
                return false;
            if (argument.rfind("--", 0) != 0)
            {
                positional_.push_back(argument);
                continue;
            }
            std::string value;
            bool inlineValue = false;
            const std::size_t equals = argument.find('=');
            if (equals != std::string::npos)
            {
                value = argument.substr(equals + 1);
                argument = argument.substr(0, equals);
                inlineValue = true;
            }
            const OptionSpec *spec = nullptr;
            for (const OptionSpec &candidate : specs)
                if (candidate.name == argument)
                    spec = &candidate;
            if (!spec)
                throw UsageError("unknown option '" + argument + "' (try burstar " + command + " --help)");
            if (spec->flag)
            {
                if (inlineValue)
                    throw UsageError("option " + argument + " takes no value");
            }
            else if (!inlineValue)
            {
                // Take the next word whatever it looks like: a joint value may start with a minus sign.
                if (i + 1 >= argc)
                    throw UsageError("option " + argument + " needs a value");
                value = argv[++i];
            }
            auto &slot = values_[argument];
            if (!slot.empty() && !spec->repeatable)
                throw UsageError("option " + argument + " given twice");
            slot.push_back(value);
        }
        return true;
    }

    std::string Options::get(const std::string &name, const std::string &fallback) const
    {
        const auto it = values_.find(name);
        return it == values_.end() ? fallback : it->second.front();
    }

    const std::vector<std::string> &Options::all(const std::string &name) const
    {
        static const std::vector<std::string> none;
        const auto it = values_.find(name);
        return it == values_.end() ? none : it->second;
    }

    void Options::require(const std::vector<std::string> &names, const std::string &command) const
    {
        for (const std::string &name : names)
            if (!has(name))
                throw UsageError("missing option " + name + " (try burstar " + command + " --help)");
    }

    double parseNumber(const std::string &text, const std::string &option, const std::string &expected)
    {
        char *stop = nullptr;
        errno = 0;
        const double value = std::strtod(text.c_str(), &stop);
        if (text.empty() || stop != text.c_str() + text.size() || errno == ERANGE || std::isnan(value))
            throw InputError("command line", option, expected + ", got '" + text + "'");
        return value;
    }

    RobotLoadOptions robotLoadOptions(const std::vector<std::string> &packagePaths)
    {
        RobotLoadOptions options;
        for (const std::string &value : packagePaths)
            for (const std::string &directory : splitPackagePath(value))
                options.packagePath.push_back(directory);
        return options;
    }
}  // namespace burstar::cli
