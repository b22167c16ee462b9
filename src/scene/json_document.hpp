// Scene JSON text to a document: a nesting pre-scan, a parse that refuses duplicate keys and
// names the key path of an overflowing number, and the key-path words every message uses.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace speculum::scene_json {

// Parses `text`; throws speculum::Error naming `source`, the key path (or the line and column)
// and the reason.
nlohmann::json parseDocument(const std::string& text, const std::string& source);

// Throws speculum::Error(source, key, ...) at the first bracket nested past the limit (256).
void checkNestingDepth(std::string_view text, const std::string& source, const std::string& key);

// What nlohmann's message says went wrong, without its "[json.exception...] at line 1..." prefix.
std::string parseProblem(const nlohmann::json::parse_error& e);

// "parent.key" ("key" at the top level) and "parent[index]".
std::string childKey(const std::string& parent, std::string_view key);
std::string indexKey(const std::string& parent, std::size_t index);
// "text", in double quotes.
std::string inQuotes(std::string_view text);
// "an integer", "a string", "an object", ... for "expected X, found Y" messages.
std::string typeName(const nlohmann::json& value);

}  // namespace speculum::scene_json
