// parseStrictJson (issue 12): linear time on long arrays of objects (nlohmann's callback parser
// was quadratic), duplicate keys and overflowing numbers named by key path, syntax errors by line
// and column without nlohmann's internals, nesting bounded.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "scene/strict_json.hpp"
#include "speculum/error.hpp"

namespace speculum {
namespace {

std::string arrayOfEmptyObjects(const std::string& key, std::size_t count) {
    std::string text = "{\"" + key + "\": [";
    for (std::size_t i = 0; i < count; ++i) text += i ? ",{}" : "{}";
    return text + "]}";
}

// The error's key and reason, or "no error".
std::string failure(const std::string& text) {
    try {
        parseStrictJson(text, "t.json");
    } catch (const Error& e) {
        return e.key() + " | " + e.reason();
    }
    return "no error";
}

double secondsToParse(const std::string& text) {
    const auto start = std::chrono::steady_clock::now();
    const nlohmann::json doc = parseStrictJson(text, "t.json");
    EXPECT_TRUE(doc.is_object());
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(StrictJson, HundredThousandEmptyObjectsParseInLinearTime) {
    const std::string text = arrayOfEmptyObjects("nodes", 100000);
    EXPECT_LT(secondsToParse(text), 2.0);
    EXPECT_EQ(parseStrictJson(text, "t.json")["nodes"].size(), 100000u);
    // Objects with keys in them too.
    std::string keyed = "{\"objects\": [";
    for (int i = 0; i < 100000; ++i) keyed += std::string(i ? "," : "") + "{\"a\": 1, \"b\": [2, {\"c\": null}]}";
    EXPECT_LT(secondsToParse(keyed + "]}"), 2.0);
}

TEST(StrictJson, DuplicateKeysAreNamedByPath) {
    EXPECT_EQ(failure(R"({"camera": {"fov_y": 1, "fov_y": 2}})"), "camera.fov_y | duplicate key");
    EXPECT_EQ(failure(R"({"objects": [{}, {"name": "a", "x": {}, "name": "b"}]})"), "objects[1].name | duplicate key");
    EXPECT_EQ(failure(R"({"a": 1, "a": 1})"), "a | duplicate key");
    // The same key in sibling objects is fine.
    EXPECT_EQ(failure(R"({"objects": [{"name": "a"}, {"name": "a"}]})"), "no error");
}

TEST(StrictJson, OverflowingNumbersAreNamedByPath) {
    EXPECT_EQ(failure(R"({"objects": [{}, {"scale": [1, 1e999]}]})"), "objects[1].scale[1] | number out of range (not finite)");
    EXPECT_EQ(failure("1e999"), " | number out of range (not finite)");
}

TEST(StrictJson, SyntaxErrorsGiveLineAndColumnInOurWords) {
    const std::string reason = failure("{\n  \"asset\": 1,,\n}");
    EXPECT_NE(reason.find("invalid JSON at line 2, column 14"), std::string::npos) << reason;
    EXPECT_EQ(reason.find("json.exception"), std::string::npos) << reason;
    const std::string eof = failure("{\"objects\": [");
    EXPECT_NE(eof.find("invalid JSON at line 1"), std::string::npos) << eof;
    EXPECT_NE(eof.find("end of input"), std::string::npos) << eof;
}

TEST(StrictJson, NestingIsBounded) {
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    const std::string reason = failure(deep);
    EXPECT_NE(reason.find("nested deeper than 256 levels at line 1, column 257"), std::string::npos) << reason;
    EXPECT_EQ(failure(std::string(256, '[') + std::string(256, ']')), "no error");
    // Brackets inside strings do not count.
    EXPECT_EQ(failure("[\"" + std::string(1000, '[') + "\"]"), "no error");
}

}  // namespace
}  // namespace speculum
