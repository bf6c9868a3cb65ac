#pragma once
// Expects action to throw burstar::InputError whose message contains every one of parts (the file, the field,
// what was expected).
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "burstar/error.h"

namespace burstar_test
{
    inline void expectInputError(const std::function<void()> &action, const std::vector<std::string> &parts)
    {
        try
        {
            action();
            ADD_FAILURE() << "no InputError";
        }
        catch (const burstar::InputError &error)
        {
            for (const std::string &part : parts)
                EXPECT_NE(std::string(error.what()).find(part), std::string::npos)
                    << "'" << error.what() << "' does not contain '" << part << "'";
        }
    }
}  // namespace burstar_test
