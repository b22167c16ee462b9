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
    checkJsonNestingDepth(text, source, key, {kMaxNestingDepth, " (a scene needs a few)"});
}

std::string parseProblem(const json::parse_error& e) { return jsonParseProblem(e.what()); }

json parseDocument(const std::string& text, const std::string& source) {
    return parseStrictJson(text, source, {kMaxNestingDepth, " (a scene needs a few)"});
}

}  // namespace speculum::scene_json
