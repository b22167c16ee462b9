// A fresh directory for one test, under the test temp directory, named by the process too: two
// runs of the suite at once (a developer's and CI's) never remove each other's files.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace speculum::test {

inline std::filesystem::path freshTestDir(const std::string& prefix) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(testing::TempDir()) /
                         (prefix + std::to_string(::getpid()) + "_" +
                          testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

}  // namespace speculum::test
