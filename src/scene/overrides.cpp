// `--set key.path=value`, applied to the document before validation.
#include "scene/overrides.hpp"

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <string_view>
#include <vector>

#include "scene/json_document.hpp"
#include "speculum/error.hpp"

namespace speculum::scene_json {
namespace {

using nlohmann::json;

constexpr const char* kOverrideSource = "--set";

bool isAllDigits(std::string_view text) {
    return !text.empty() && std::all_of(text.begin(), text.end(),
                                        [](unsigned char c) { return c >= '0' && c <= '9'; });
}

// "tru", "True", "NULL": a JSON literal mistyped, not a word meant as a string.
bool looksLikeLiteral(std::string_view text) {
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (std::string_view literal : {"true", "false", "null"})
        if (lower == literal || (lower.size() >= 3 && literal.substr(0, lower.size()) == lower)) return true;
    return false;
}

// Text that starts like JSON ([, {, ", a digit, a sign or a point) or names a JSON literal
// must be JSON: `camera.position=[0,1` is a typo to report, not the string "[0,1". Other text
// is a string, so that plain words need no quotes on a command line: `render.clip_mode=oblique`.
json parseOverrideValue(const std::string& text, const std::string& path) {
    const std::size_t first = text.find_first_not_of(" \t");
    const char c = first == std::string::npos ? '\0' : text[first];
    const bool json_like = c == '[' || c == '{' || c == '"' || c == '-' || c == '+' || c == '.' ||
                           (c >= '0' && c <= '9') || looksLikeLiteral(text);
    if (!json_like) return text;
    checkNestingDepth(text, kOverrideSource, path);
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        throw Error(kOverrideSource, path,
                    inQuotes(text) + " is not valid JSON: " + parseProblem(e) +
                        (looksLikeLiteral(text) ? " (JSON's literals are true, false and null, in lower case)" : ""));
    } catch (const json::out_of_range&) {
        throw Error(kOverrideSource, path, "number out of range (not finite) in " + inQuotes(text));
    }
}

}  // namespace

void applyOverride(json& root, const std::string& assignment) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos)
        throw Error(kOverrideSource, assignment, "expected key.path=value (no '=' found)");
    const std::string path = assignment.substr(0, equals);
    const std::string value_text = assignment.substr(equals + 1);
    if (path.empty()) throw Error(kOverrideSource, "", "empty key path in " + inQuotes(assignment));

    std::vector<std::string> segments;
    for (std::size_t start = 0;;) {
        const std::size_t dot = path.find('.', start);
        segments.push_back(
            path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
        if (segments.back().empty())
            throw Error(kOverrideSource, path, "empty segment in the key path");
        if (dot == std::string::npos) break;
        start = dot + 1;
    }

    const json value = parseOverrideValue(value_text, path);

    json* node = &root;
    std::string walked;  // the segments so far, for messages
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const std::string& segment = segments[i];
        const bool last = i + 1 == segments.size();
        const std::string where = walked.empty() ? std::string("the document") : walked;
        json* next = nullptr;
        if (node->is_object()) {
            // Missing keys are created: `camera.fov_y=40` works on a file without a camera.
            if (!node->contains(segment)) (*node)[segment] = last ? json() : json::object();
            next = &(*node)[segment];
        } else if (node->is_array()) {
            if (isAllDigits(segment)) {
                const std::size_t index = segment.size() > 9 ? node->size() : std::stoul(segment);
                if (index >= node->size())
                    throw Error(kOverrideSource, path,
                                "index " + segment + " is out of range (" + where + " has " +
                                    std::to_string(node->size()) +
                                    (node->size() == 1 ? " element)" : " elements)"));
                next = &(*node)[index];
            } else {
                for (json& element : *node) {
                    const auto name = element.is_object() ? element.find("name") : element.end();
                    if (element.is_object() && name != element.end() && *name == segment) {
                        next = &element;
                        break;
                    }
                }
                if (!next)
                    throw Error(kOverrideSource, path,
                                "no element named " + inQuotes(segment) + " in " + where);
            }
        } else {
            throw Error(kOverrideSource, path,
                        where + " is " + typeName(*node) +
                            ", not an object or an array, so it has no " + inQuotes(segment));
        }
        if (last) {
            *next = value;
            return;
        }
        walked = childKey(walked, segment);
        node = next;
    }
}

}  // namespace speculum::scene_json
