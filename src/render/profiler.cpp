// Pass timing by timer queries or by wall clock.
#include "render/profiler.hpp"

#include <algorithm>
#include <cassert>

namespace speculum {

void Profiler::beginFrame() { samples_.clear(); }

void Profiler::begin(const char* name) {
    debug_.pushGroup(name);
    if (kind_ == TimerKind::None) return;
    if (depth_++ > 0) return;  // inside another scope: counted there
    Sample s{name, {}, 0.0};
    if (kind_ == TimerKind::Gpu) {
        s.query = gl::Query(GL_TIME_ELAPSED);
        s.query.begin();
    } else {
        gl::finish();  // the work queued before this pass is not its cost
        started_ = std::chrono::steady_clock::now();
    }
    samples_.push_back(std::move(s));
}

void Profiler::end() {
    debug_.popGroup();
    if (kind_ == TimerKind::None) return;
    assert(depth_ > 0 && "end() without begin()");
    if (--depth_ > 0) return;
    if (kind_ == TimerKind::Gpu) {
        gl::Query::end();
    } else {
        gl::finish();
        samples_.back().wall_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started_).count();
    }
}

std::vector<PassTime> Profiler::endFrame() {
    std::vector<PassTime> out;
    for (Sample& s : samples_) {
        double ms = s.wall_ms;
        if (kind_ == TimerKind::Gpu) {
            ms = static_cast<double>(s.query.nanoseconds()) * 1e-6;
        }
        auto it = std::find_if(out.begin(), out.end(), [&](const PassTime& p) { return p.name == s.name; });
        if (it == out.end()) out.push_back({s.name, ms});
        else it->ms += ms;
    }
    samples_.clear();
    return out;
}

}  // namespace speculum
