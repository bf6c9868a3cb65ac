#pragma once

// Internal to src/planners: strict readers for the planners' whole-number and true/false parameters.
// OMPL 1.5.2 reads those with std::stoi and std::stoul, which take "5abc" as 5 and "2.5" as 2 and wrap "-5" around
// to a huge unsigned count; a typo in a benchmark config would silently change the search. Real-valued parameters
// are read strictly by OMPL already.

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>

#include <ompl/base/Planner.h>
#include <ompl/util/Exception.h>

namespace burstar::planner_params
{
    /// Digits only (no sign, no point, nothing after them), at least minimum; throws ompl::Exception naming the
    /// planner and the parameter otherwise.
    template <typename Integer>
    Integer parseWholeNumber(const std::string &planner, const std::string &name, const std::string &text,
                             Integer minimum)
    {
        bool digits = !text.empty();
        for (const char c : text)
            digits = digits && std::isdigit(static_cast<unsigned char>(c));
        errno = 0;
        const unsigned long long value = digits ? std::strtoull(text.c_str(), nullptr, 10) : 0;
        if (!digits || errno == ERANGE ||
            value > static_cast<unsigned long long>(std::numeric_limits<Integer>::max()) ||
            static_cast<Integer>(value) < minimum)
            throw ompl::Exception(planner + ": " + name + ": expected a whole number >= " + std::to_string(minimum) +
                                  " (at most " + std::to_string(std::numeric_limits<Integer>::max()) + "), got '" +
                                  text + "'");
        return static_cast<Integer>(value);
    }

    inline bool parseTrueFalse(const std::string &planner, const std::string &name, const std::string &text)
    {
        std::string lower;
        for (const char c : text)
            lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (lower == "1" || lower == "true")
            return true;
        if (lower == "0" || lower == "false")
            return false;
        throw ompl::Exception(planner + ": " + name + ": expected 0, 1, true or false, got '" + text + "'");
    }

    /// Declares a whole-number parameter read with parseWholeNumber; its value reads back as the number.
    template <typename Integer>
    void declareWholeNumber(ompl::base::Planner &planner, const std::string &name, std::function<void(Integer)> set,
                            std::function<Integer()> get, Integer minimum, const std::string &rangeSuggestion = "")
    {
        planner.params().declareParam<std::string>(
            name,
            [&planner, name, set, minimum](const std::string &text) {
                set(parseWholeNumber<Integer>(planner.getName(), name, text, minimum));
            },
            [get] { return std::to_string(get()); });
        if (!rangeSuggestion.empty())
            planner.params()[name].setRangeSuggestion(rangeSuggestion);
    }

    /// Declares a true/false parameter read with parseTrueFalse; its value reads back as 0 or 1, as OMPL's do.
    inline void declareTrueFalse(ompl::base::Planner &planner, const std::string &name, std::function<void(bool)> set,
                                 std::function<bool()> get)
    {
        planner.params().declareParam<std::string>(
            name,
            [&planner, name, set](const std::string &text) { set(parseTrueFalse(planner.getName(), name, text)); },
            [get] { return std::string(get() ? "1" : "0"); });
        planner.params()[name].setRangeSuggestion("0,1");
    }
}  // namespace burstar::planner_params
