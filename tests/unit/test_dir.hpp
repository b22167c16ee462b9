// Directories for the files a test writes, under the test temp directory and named by the
// process too: two runs of the suite at once (a developer's and CI's) never remove each other's
// files. Each is removed when its test (or, for processTestDir, the test program) ends, so a
// suite run leaves nothing behind in the temp directory.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace speculum::test {

namespace detail {

// Removes, as each test ends, the directories freshTestDir made during it. Installed by the
// first call; googletest owns it from then on.
class TestDirSweeper final : public testing::EmptyTestEventListener {
public:
    static TestDirSweeper& installed() {
        static TestDirSweeper* const sweeper = [] {
            auto* created = new TestDirSweeper;
            testing::UnitTest::GetInstance()->listeners().Append(created);
            return created;
        }();
        return *sweeper;
    }
    void removeAtTestEnd(std::filesystem::path dir) { dirs_.push_back(std::move(dir)); }
    void OnTestEnd(const testing::TestInfo&) override {
        for (const std::filesystem::path& dir : dirs_) {
            std::error_code ignored;  // a test that removed its own directory already is fine
            std::filesystem::remove_all(dir, ignored);
        }
        dirs_.clear();
    }

private:
    std::vector<std::filesystem::path> dirs_;
};

}  // namespace detail

// An empty directory for the running test, removed when the test ends.
inline std::filesystem::path freshTestDir(const std::string& prefix) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(testing::TempDir()) /
                         (prefix + std::to_string(::getpid()) + "_" +
                          testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    detail::TestDirSweeper::installed().removeAtTestEnd(dir);
    return dir;
}

// One directory for files the whole test program shares (written once, read by many tests),
// removed when the program exits.
inline const std::filesystem::path& processTestDir() {
    namespace fs = std::filesystem;
    struct RemovedAtExit {
        fs::path dir;
        RemovedAtExit() : dir(fs::path(testing::TempDir()) / ("speculum_tests_" + std::to_string(::getpid()))) {
            fs::remove_all(dir);
            fs::create_directories(dir);
        }
        ~RemovedAtExit() {
            std::error_code ignored;
            fs::remove_all(dir, ignored);
        }
    };
    static const RemovedAtExit shared;
    return shared.dir;
}

}  // namespace speculum::test
