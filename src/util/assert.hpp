// SPECULUM_ASSERT(condition, "message"): an internal invariant, checked whenever NDEBUG is not
// defined (the dev and ci presets; CMakePresets.json "assertions"). On failure it prints
// file:line, the condition and the message to stderr and aborts, like Dear ImGui's IM_ASSERT or
// pbrt's CHECK. For programming mistakes only: what a user's input can cause is a
// speculum::Error (include/speculum/error.hpp). With NDEBUG the condition is not evaluated (only
// named, so that a variable used by an assertion alone draws no warning): no side effects in it.
#pragma once

#ifdef NDEBUG
#define SPECULUM_ASSERT(condition, message) ((void)sizeof((condition) ? 1 : 0))
#else
#include <cstdio>
#include <cstdlib>

namespace speculum::detail {
[[noreturn]] inline void assertionFailed(const char* file, int line, const char* condition,
                                         const char* message) {
    std::fprintf(stderr, "%s:%d: assertion failed: %s: %s\n", file, line, condition, message);
    std::fflush(stderr);
    std::abort();
}
}  // namespace speculum::detail

#define SPECULUM_ASSERT(condition, message)                                                    \
    ((condition) ? (void)0 : ::speculum::detail::assertionFailed(__FILE__, __LINE__, #condition, \
                                                                 message))
#endif
