// Scene JSON text to a document (through the linear strict parser, scene/strict_json.hpp), and
// the key-path words every message uses.
#include "scene/json_document.hpp"

#include <algorithm>

#include "scene/strict_json.hpp"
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

}  // namespace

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
                                             jsonPositionOf(text, i) + " (a scene needs a few)");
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
    return parseStrictJson(text, source, {kMaxNestingDepth, " (a scene needs a few)"});
}

}  // namespace speculum::scene_json
