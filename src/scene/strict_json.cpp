#include "scene/strict_json.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "speculum/error.hpp"

namespace speculum {

using nlohmann::json;

std::string jsonPositionOf(std::string_view text, std::size_t offset) {
    const std::string_view before = text.substr(0, std::min(offset, text.size()));
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t newline = before.rfind('\n');
    const std::size_t line_start = newline == std::string_view::npos ? 0 : newline + 1;
    return "line " + std::to_string(line) + ", column " + std::to_string(before.size() - line_start + 1);
}

// Counts brackets outside strings; throws at the first one past the bound, before any parser
// builds or recurses into anything deep.
void checkJsonNestingDepth(std::string_view text, const std::string& source, const std::string& key,
                           const StrictJsonOptions& options) {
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
            if (++depth > options.max_depth)
                throw Error(source, key,
                            "nested deeper than " + std::to_string(options.max_depth) + " levels at " +
                                jsonPositionOf(text, i) + options.depth_hint);
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
}

// What nlohmann's message says went wrong, without its "[json.exception.parse_error.101] parse
// error at line 1, column 5: " prefix (the position is given in our own words).
std::string jsonParseProblem(const std::string& what) {
    const std::size_t tag_end = what.find("] ");
    const std::size_t colon = what.find(": ", tag_end == std::string::npos ? 0 : tag_end);
    return colon == std::string::npos ? what : what.substr(colon + 2);
}

namespace {


// Checks without building: each open container is a frame holding its own position only (not
// its path), so time and memory grow with the text and the depth; paths are built for messages.
class Checker : public nlohmann::json_sax<json> {
  public:
    Checker(std::string_view text, const std::string& source) : text_(text), source_(source) {}

    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t v, const string_t&) override {
        if (!std::isfinite(v)) outOfRange();
        return value();
    }
    bool string(string_t&) override { return value(); }
    bool binary(binary_t&) override { return value(); }
    bool start_object(std::size_t) override { return open(false); }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(true); }
    bool end_array() override { return close(); }
    bool key(string_t& key) override {
        Frame& frame = frames_.back();
        if (!frame.keys.insert(key).second) throw Error(source_, childPath(pathThrough(frames_.size() - 1), key), "duplicate key");
        frame.last_key = key;
        return true;
    }
    bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override {
        // 406: a number too large for a double (1e999), found by the lexer before any event.
        if (e.id == 406) outOfRange();
        // The position counts the character the parser failed on (one past the end at EOF).
        throw Error(source_, "",
                    "invalid JSON at " + jsonPositionOf(text_, position == 0 ? 0 : position - 1) + ": " +
                        jsonParseProblem(e.what()));
    }

  private:
    struct Frame {
        bool is_array;
        std::set<std::string> keys;
        std::string last_key;
        std::size_t next_index = 0;
    };

    static std::string childPath(const std::string& parent, const std::string& key) {
        return parent.empty() ? key : parent + "." + key;
    }

    // The path of the element being read in frames_[depth - 1] ("" for depth 0).
    std::string pathThrough(std::size_t depth) const {
        std::string path;
        for (std::size_t i = 0; i < depth; ++i)
            path = frames_[i].is_array ? path + "[" + std::to_string(frames_[i].next_index) + "]"
                                       : childPath(path, frames_[i].last_key);
        return path;
    }

    [[noreturn]] void outOfRange() const {
        throw Error(source_, pathThrough(frames_.size()), "number out of range (not finite)");
    }

    bool value() {
        if (!frames_.empty() && frames_.back().is_array) ++frames_.back().next_index;
        return true;
    }
    bool open(bool is_array) {
        frames_.push_back({is_array, {}, {}, 0});
        return true;
    }
    bool close() {
        frames_.pop_back();
        return value();
    }

    std::string_view text_;
    const std::string& source_;
    std::vector<Frame> frames_;
};

}  // namespace

json parseStrictJson(std::string_view text, const std::string& source, const StrictJsonOptions& options) {
    checkJsonNestingDepth(text, source, "", options);
    Checker checker(text, source);
    json::sax_parse(text.begin(), text.end(), &checker);
    try {
        return json::parse(text.begin(), text.end());
    } catch (const json::exception& e) {
        // The check above refuses everything the parser refuses; this is a backstop.
        throw Error(source, "", "invalid JSON: " + jsonParseProblem(e.what()));
    }
}

}  // namespace speculum
