// The build the tests run in checks assertions: assert and SPECULUM_ASSERT are on (the ci and
// ci-sanitize presets keep them in an optimised build; CMakePresets.json "assertions"). In a
// build that promises assertions (SPECULUM_REQUIRE_ASSERTIONS, set by those presets) but defines
// NDEBUG, Build.AssertionsAreOn fails; in the release preset it and the death tests are skipped.
#include <gtest/gtest.h>

#include <cassert>

#include "util/assert.hpp"

namespace speculum {
namespace {

TEST(Build, AssertionsAreOn) {
#if defined(NDEBUG) && defined(SPECULUM_REQUIRE_ASSERTIONS)
    FAIL() << "NDEBUG is defined: assert and SPECULUM_ASSERT are compiled out in this build";
#elif defined(NDEBUG)
    GTEST_SKIP() << "a release build: assertions are off by design";
#else
    SUCCEED();
#endif
}

TEST(BuildDeathTest, SpeculumAssertAbortsWithFileLineConditionAndMessage) {
#ifdef NDEBUG
    GTEST_SKIP() << "NDEBUG: SPECULUM_ASSERT is compiled out";
#else
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const int mirrors = 2;
    EXPECT_DEATH(SPECULUM_ASSERT(mirrors == 3, "three mirrors expected"),
                 "assert_test\\.cpp:[0-9]+: assertion failed: mirrors == 3: three mirrors expected");
#endif
}

TEST(BuildDeathTest, StandardAssertAborts) {
#ifdef NDEBUG
    GTEST_SKIP() << "NDEBUG: assert is compiled out";
#else
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const bool invariant = false;
    EXPECT_DEATH(assert(invariant), "invariant");
#endif
}

TEST(Build, SpeculumAssertEvaluatesItsConditionOnlyWhenOn) {
    int evaluated = 0;
    SPECULUM_ASSERT(++evaluated == 1, "evaluated once");
#ifdef NDEBUG
    EXPECT_EQ(evaluated, 0);
#else
    EXPECT_EQ(evaluated, 1);
#endif
}

}  // namespace
}  // namespace speculum
