// Scene JSON text to a document. nlohmann keeps the last of duplicate keys silently and reports
// overflowing numbers without a position, so a parse callback tracks where the parser is.
#include "scene/json_document.hpp"

#include <algorithm>
#include <set>
#include <vector>

#include "speculum/error.hpp"

namespace speculum::scene_json {

using nlohmann::json;

std::string childKey(const std::string& parent, std::string_view key) {
    return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string indexKey(const std::string& parent, std::size_t index) {
    return parent + "[" + std::to_string(index) + "]";
}

std::string inQuotes(std::string_view text) { return "\"" + std::string(text) + "\""; }

std::string typeName(const json& value) {
    if (value.is_number_integer() || value.is_number_unsigned()) return "an integer";
    if (value.is_number()) return "a number";
    if (value.is_string()) return "a string";
    if (value.is_boolean()) return "a boolean";
    if (value.is_array()) return "an array";
    if (value.is_object()) return "an object";
    return "null";
}


namespace {

// nlohmann nests without a limit, and a scene needs a handful of levels; deeper text is refused
// before it is parsed, so that a file of 100,000 "[" costs one pass and no memory.
constexpr std::size_t kMaxNestingDepth = 256;

// "line 3, column 7" (both from 1; the column counts bytes) of the byte at `offset`.
std::string positionOf(std::string_view text, std::size_t offset) {
    const std::string_view before = text.substr(0, std::min(offset, text.size()));
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t newline = before.rfind('\n');
    const std::size_t line_start = newline == std::string_view::npos ? 0 : newline + 1;
    return "line " + std::to_string(line) + ", column " + std::to_string(offset - line_start + 1);
}


class ParseTracker {
  public:
    explicit ParseTracker(const std::string& source) : source_(source) {}

    bool onEvent(json::parse_event_t event, const json& parsed) {
        switch (event) {
            case json::parse_event_t::object_start:
            case json::parse_event_t::array_start:
                frames_.push_back({event == json::parse_event_t::array_start, {}, {}, 0});
                break;
            case json::parse_event_t::object_end:
            case json::parse_event_t::array_end:
                frames_.pop_back();
                countElement();
                break;
            case json::parse_event_t::key: {
                Frame& frame = frames_.back();
                const std::string key = parsed.get<std::string>();
                if (!frame.keys.insert(key).second)
                    throw Error(source_, childKey(pathThrough(frames_.size() - 1), key), "duplicate key");
                frame.last_key = key;
                break;
            }
            case json::parse_event_t::value:
                countElement();
                break;
        }
        return true;
    }

    // The key path of the value being read now.
    std::string currentPath() const { return pathThrough(frames_.size()); }

  private:
    // Each frame holds only its own position, not its path, so that the memory and time spent
    // grow with the depth, not its square; paths are built only for messages.
    struct Frame {
        bool is_array;
        std::set<std::string> keys;
        std::string last_key;
        std::size_t next_index;
    };

    // The path of the element being read in frames_[depth - 1] ("" for depth 0).
    std::string pathThrough(std::size_t depth) const {
        std::string path;
        for (std::size_t i = 0; i < depth; ++i)
            path = frames_[i].is_array ? indexKey(path, frames_[i].next_index) : childKey(path, frames_[i].last_key);
        return path;
    }

    void countElement() {
        if (!frames_.empty() && frames_.back().is_array) ++frames_.back().next_index;
    }

    const std::string& source_;
    std::vector<Frame> frames_;
};

}  // namespace

// Counts brackets outside strings; throws at the first one past kMaxNestingDepth.
void checkNestingDepth(std::string_view text, const std::string& source, const std::string& key) {
    std::size_t depth = 0;
    bool in_string = false, escaped = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxNestingDepth)
                throw Error(source, key, "nested deeper than " + std::to_string(kMaxNestingDepth) + " levels at " +
                                             positionOf(text, i) + " (a scene needs a few)");
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
}

// What nlohmann's message says went wrong, without its "[json.exception.parse_error.101] parse
// error at line 1, column 5: " prefix (the position is given in our own words).
std::string parseProblem(const json::parse_error& e) {
    std::string what = e.what();
    const std::size_t tag_end = what.find("] ");
    const std::size_t colon = what.find(": ", tag_end == std::string::npos ? 0 : tag_end);
    return colon == std::string::npos ? what : what.substr(colon + 2);
}

json parseDocument(const std::string& text, const std::string& source) {
    checkNestingDepth(text, source, "");
    ParseTracker tracker(source);
    try {
        return json::parse(text, [&tracker](int, json::parse_event_t event, json& parsed) {
            return tracker.onEvent(event, parsed);
        });
    } catch (const json::parse_error& e) {
        // nlohmann's byte offset counts the character it failed on (one past the end at EOF).
        const std::size_t failed_at = static_cast<std::size_t>(e.byte);
        throw Error(source, "",
                    "invalid JSON at " + positionOf(text, failed_at == 0 ? 0 : failed_at - 1) + ": " +
                        parseProblem(e));
    } catch (const json::out_of_range&) {
        // The one case: a number too large for a double (1e999).
        throw Error(source, tracker.currentPath(), "number out of range (not finite)");
    }
}

}  // namespace speculum::scene_json
