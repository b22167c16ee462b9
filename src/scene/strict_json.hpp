// Strict JSON text to a document, in time linear in the text: refuses duplicate keys (naming
// their key path), numbers too large for a double (naming their key path), nesting past a bound
// (naming the line and column), and reports syntax errors by line and column in our own words.
//
// nlohmann's callback parser (json::parse with a parser_callback_t) rescans the enclosing
// container each time a value ends, which is quadratic in the length of an array of objects; this
// checks the text with a SAX handler (one pass, a key set per open object) and then builds the
// document with the plain parser.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace speculum {

struct StrictJsonOptions {
    std::size_t max_depth = 256;  // arrays and objects open at once
    std::string depth_hint;       // appended to the nesting message, e.g. " (a scene needs a few)"
};

// Throws speculum::Error(source, key, reason): key is the key path ("objects[3].name") for a
// duplicate key or an out-of-range number, "" for a syntax error ("invalid JSON at line 3,
// column 7: ...") or nesting too deep ("nested deeper than 256 levels at line 2, column 269").
nlohmann::json parseStrictJson(std::string_view text, const std::string& source,
                               const StrictJsonOptions& options = {});

// The nesting check alone (parseStrictJson's first step), for text parsed elsewhere: throws
// speculum::Error(source, key, "nested deeper than ... at line L, column C" + depth_hint).
void checkJsonNestingDepth(std::string_view text, const std::string& source, const std::string& key,
                           const StrictJsonOptions& options = {});

// What went wrong, from an nlohmann parse_error's what(), without its "[json.exception...] parse
// error at line 1, column 5: " prefix (positions are given in our own words).
std::string jsonParseProblem(const std::string& what);

// "line 3, column 7" (both from 1; the column counts bytes) of the byte at `offset`.
std::string jsonPositionOf(std::string_view text, std::size_t offset);

}  // namespace speculum
