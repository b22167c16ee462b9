// The build the tests run in checks assertions: assert and SPECULUM_ASSERT are on (the ci and
// ci-sanitize presets keep them in an optimised build; CMakePresets.json "assertions").
#include <gtest/gtest.h>

#include <cassert>

#include "util/assert.hpp"

namespace speculum {
namespace {

TEST(Build, AssertionsAreOn) {
#ifdef NDEBUG
    FAIL() << "NDEBUG is defined: assert and SPECULUM_ASSERT are compiled out in this build";
#else
    SUCCEED();
#endif
}

TEST(BuildDeathTest, SpeculumAssertAbortsWithFileLineConditionAndMessage) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const int mirrors = 2;
    EXPECT_DEATH(SPECULUM_ASSERT(mirrors == 3, "three mirrors expected"),
                 "assert_test\\.cpp:[0-9]+: assertion failed: mirrors == 3: three mirrors expected");
}

TEST(BuildDeathTest, StandardAssertAborts) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const bool invariant = false;
    EXPECT_DEATH(assert(invariant), "invariant");
}

TEST(Build, SpeculumAssertThatHoldsDoesNothing) {
    int evaluated = 0;
    SPECULUM_ASSERT(++evaluated == 1, "evaluated once");
    EXPECT_EQ(evaluated, 1);
}

}  // namespace
}  // namespace speculum
