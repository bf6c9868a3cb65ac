#pragma once

// A fixture with a fresh directory for each test's files: removed after a test that passed, kept and named on
// stderr after one that failed, so that its inputs and outputs can be read.

#include <unistd.h>

#include <iostream>

#include <boost/filesystem.hpp>
#include <gtest/gtest.h>

namespace burstar_test
{
    class TemporaryDirectoryTest : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            char pattern[] = "/tmp/burstar_test_XXXXXX";
            ASSERT_NE(::mkdtemp(pattern), nullptr);
            dir_ = pattern;
        }

        void TearDown() override
        {
            if (!HasFailure())
                boost::filesystem::remove_all(dir_);
            else
                std::cerr << "test files kept in " << dir_ << "\n";
        }

        boost::filesystem::path dir_;
    };
}  // namespace burstar_test
