// Pass scopes: per-pass timing (GL timer queries on a GPU, wall clock around glFinish on
// software rasterisers, whose timer queries measure only command submission), and the debug
// group that names the pass in GL error reports.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "gl/debug.hpp"
#include "gl/objects.hpp"
#include "speculum/renderer.hpp"

namespace speculum {

class Profiler {
public:
    void setKind(TimerKind kind) { kind_ = kind; }
    void beginFrame();
    // Times are summed by name over the frame. A scope opened inside another is part of the
    // outer one's time (probe captures draw whole views, whose passes count as "probes").
    void begin(const char* name);
    void end();
    std::vector<PassTime> endFrame();
    gl::DebugOutput& debugOutput() { return debug_; }

private:
    struct Sample {
        std::string name;
        gl::Query query;
        double wall_ms = 0.0;
    };
    TimerKind kind_ = TimerKind::None;
    std::vector<Sample> samples_;
    std::chrono::steady_clock::time_point started_;
    int depth_ = 0;
    gl::DebugOutput debug_;
};

// Times the enclosing block as one pass.
class ScopedPass {
public:
    ScopedPass(Profiler& p, const char* name) : p_(p) { p_.begin(name); }
    ~ScopedPass() { p_.end(); }
    ScopedPass(const ScopedPass&) = delete;
    ScopedPass& operator=(const ScopedPass&) = delete;

private:
    Profiler& p_;
};

}  // namespace speculum
