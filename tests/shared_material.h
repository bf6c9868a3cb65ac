#pragma once

// The material beside the checkout (BURSTAR_SHARED_DIR, ../shared by default: the paper's datasets, the robots, the
// paper), which the project copied what it ships from. A user's clone does not have it, so the tests that cross-check
// the copies against it skip, naming the folder; CI has it and sets BURSTAR_REQUIRE_SHARED=1, which turns the skip
// into a failure so that the cross-checks cannot silently stop running there.

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace burstar_test
{
    inline std::string sharedDir()
    {
        return BURSTAR_SHARED_DIR;
    }

    inline bool sharedDirRequired()
    {
        const char *required = std::getenv("BURSTAR_REQUIRE_SHARED");
        return required && *required && std::string(required) != "0";
    }
}  // namespace burstar_test

/// At the top of a test that reads the shared material: skips it (fails it under BURSTAR_REQUIRE_SHARED) when the
/// folder is not there.
#define BURSTAR_NEEDS_SHARED_DIR()                                                                                    \
    do                                                                                                                \
    {                                                                                                                 \
        if (!std::filesystem::is_directory(burstar_test::sharedDir()))                                              \
        {                                                                                                             \
            if (burstar_test::sharedDirRequired())                                                                    \
                FAIL() << burstar_test::sharedDir() << " is not there, and BURSTAR_REQUIRE_SHARED is set";            \
            GTEST_SKIP() << "cross-check against " << burstar_test::sharedDir()                                       \
                         << ", which is not there (a clone without the material beside the checkout)";               \
        }                                                                                                             \
    } while (false)
