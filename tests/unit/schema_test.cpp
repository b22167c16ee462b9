// The render schema (speculum/schema.hpp) against its readers: docs/scene-format.md lists every
// render key with its type, default, range and names, and the loader accepts exactly what the
// schema allows.
#include "speculum/schema.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "speculum/error.hpp"
#include "speculum/scene_loader.hpp"

namespace speculum {
namespace {

const char* const kDocs = SPECULUM_ASSET_DIR "/../docs/scene-format.md";

struct DocRow {
    std::string type, default_value, meaning;
};

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(' ');
    return b == std::string::npos ? "" : s.substr(b, s.find_last_not_of(' ') - b + 1);
}

// The rows of the first table under `heading` ("## render"): "`key`" -> its other columns.
// A key cell may name several keys ("`near`, `far`"); each gets the row.
std::map<std::string, DocRow> docTable(const std::string& heading) {
    std::ifstream in(kDocs);
    EXPECT_TRUE(in) << "cannot read " << kDocs;
    std::map<std::string, DocRow> rows;
    bool in_section = false, in_table = false;
    for (std::string line; std::getline(in, line);) {
        if (line.starts_with("#")) {
            if (in_section) break;
            in_section = line == heading;
            continue;
        }
        if (!in_section) continue;
        if (!line.starts_with("|")) {
            if (in_table) break;
            continue;
        }
        in_table = true;
        std::vector<std::string> cells;
        std::stringstream cells_in(line.substr(1));
        for (std::string cell; std::getline(cells_in, cell, '|');) cells.push_back(trim(cell));
        if (cells.size() < 4 || !cells[0].starts_with("`")) continue;  // the header and the rule
        for (std::size_t open = cells[0].find('`'); open != std::string::npos;) {
            const std::size_t close = cells[0].find('`', open + 1);
            rows[cells[0].substr(open + 1, close - open - 1)] = {cells[1], cells[2], cells[3]};
            open = cells[0].find('`', close + 1);
        }
    }
    return rows;
}

std::string inQuotes(std::string_view name) { return "\"" + std::string(name) + "\""; }

std::string typeInDocs(schema::SwitchKind kind) {
    switch (kind) {
        case schema::SwitchKind::Bool: return "bool";
        case schema::SwitchKind::IntRange:
        case schema::SwitchKind::IntChoice: return "integer";
        case schema::SwitchKind::Enum: return "string";
        case schema::SwitchKind::FloatRange: return "number";
    }
    return "?";
}

// A switch's default as the docs write it: `true`, `4`, `"six_pass"`.
std::string defaultInDocs(const schema::RenderSwitch& s) {
    const RenderOptions defaults;
    return std::visit(
        [&](auto field) -> std::string {
            const auto value = defaults.*field;
            using T = std::remove_cv_t<decltype(value)>;
            if constexpr (std::is_same_v<T, bool>) return value ? "`true`" : "`false`";
            else if constexpr (std::is_same_v<T, int>) return "`" + std::to_string(value) + "`";
            else if constexpr (std::is_same_v<T, float>) {
                char buf[32];
                std::snprintf(buf, sizeof buf, "`%g`", double(value));
                return buf;
            } else {
                for (const auto& n : schema::enumSchema(T{}).names)
                    if (n.value == value) return "`" + inQuotes(n.name) + "`";
                return "?";
            }
        },
        s.field);
}

// The scene-file names of an Enum switch; empty for others.
std::vector<std::string> enumNames(const schema::RenderSwitch& s) {
    return std::visit(
        [](auto field) {
            std::vector<std::string> names;
            using T = std::remove_cvref_t<decltype(RenderOptions{}.*field)>;
            if constexpr (std::is_enum_v<T>)
                for (const auto& n : schema::enumSchema(T{}).names) names.emplace_back(n.name);
            return names;
        },
        s.field);
}

TEST(Schema, DocsListEveryRenderKeyWithItsTypeDefaultAndNames) {
    const std::map<std::string, DocRow> rows = docTable("## render");
    ASSERT_FALSE(rows.empty()) << "no table under \"## render\" in " << kDocs;
    for (const schema::RenderSwitch& s : schema::renderSwitches()) {
        const std::string key(s.key);
        const auto row = rows.find(key);
        ASSERT_NE(row, rows.end()) << "docs/scene-format.md's render table has no row for " << key;
        EXPECT_EQ(row->second.type, typeInDocs(s.kind)) << key;
        EXPECT_EQ(row->second.default_value, defaultInDocs(s)) << key;
        for (const std::string& name : enumNames(s))
            EXPECT_NE(row->second.meaning.find(inQuotes(name)), std::string::npos)
                << key << "'s row does not name " << inQuotes(name);
        if (s.kind == schema::SwitchKind::FloatRange) {
            char range[64];
            std::snprintf(range, sizeof range, s.min_exclusive ? "above %g, at most %g" : "%g to %g", double(s.fmin),
                          double(s.fmax));
            EXPECT_NE(row->second.meaning.find(range), std::string::npos) << key << "'s row does not give " << range;
        }
        if (s.kind == schema::SwitchKind::IntRange)
            EXPECT_NE(row->second.meaning.find(std::to_string(s.min) + " to " + std::to_string(s.max)),
                      std::string::npos)
                << key << "'s row does not give its range";
        for (const schema::IntValue& v : s.int_values)
            EXPECT_NE(row->second.meaning.find(std::to_string(v.value)), std::string::npos) << key;
    }
    // And no row for a key the loader would refuse.
    for (const auto& [key, row] : rows) EXPECT_NE(schema::findRenderSwitch(key), nullptr) << "stale docs row " << key;
}

TEST(Schema, DocsListEveryProbeUpdateName) {
    const std::map<std::string, DocRow> rows = docTable("### probe");
    ASSERT_TRUE(rows.contains("update"));
    for (const auto& n : schema::enumSchema(ProbeUpdate{}).names)
        EXPECT_NE(rows.at("update").meaning.find(inQuotes(n.name)), std::string::npos) << n.name;
    EXPECT_EQ(rows.at("update").default_value, "`" + inQuotes(schema::enumSchema(ProbeUpdate{}).names[0].name) + "`");
}

Scene withRender(const std::string& assignment) {
    return parseScene(R"({"objects": []})", "test.json", ".", {"render." + assignment});
}

bool accepted(const std::string& assignment) {
    try {
        withRender(assignment);
        return true;
    } catch (const Error&) {
        return false;
    }
}

TEST(Schema, LoaderAcceptsExactlyWhatTheSchemaAllows) {
    for (const schema::RenderSwitch& s : schema::renderSwitches()) {
        const std::string key(s.key);
        switch (s.kind) {
            case schema::SwitchKind::Bool:
                EXPECT_TRUE(withRender(key + "=true").render.*std::get<bool RenderOptions::*>(s.field)) << key;
                EXPECT_FALSE(withRender(key + "=false").render.*std::get<bool RenderOptions::*>(s.field)) << key;
                EXPECT_FALSE(accepted(key + "=1")) << key;
                break;
            case schema::SwitchKind::IntRange:
                for (int x = s.min; x <= s.max; ++x)
                    EXPECT_EQ(withRender(key + "=" + std::to_string(x)).render.*std::get<int RenderOptions::*>(s.field), x);
                EXPECT_FALSE(accepted(key + "=" + std::to_string(s.min - 1))) << key;
                EXPECT_FALSE(accepted(key + "=" + std::to_string(s.max + 1))) << key;
                break;
            case schema::SwitchKind::IntChoice:
                for (int x = 0; x <= 16; ++x) {
                    const bool listed = std::any_of(s.int_values.begin(), s.int_values.end(),
                                                    [x](const schema::IntValue& v) { return v.value == x; });
                    EXPECT_EQ(accepted(key + "=" + std::to_string(x)), listed) << key << "=" << x;
                }
                break;
            case schema::SwitchKind::FloatRange: {
                const auto field = std::get<float RenderOptions::*>(s.field);
                EXPECT_FLOAT_EQ(withRender(key + "=" + std::to_string(s.fmax)).render.*field, s.fmax) << key;
                EXPECT_FLOAT_EQ(withRender(key + "=" + std::to_string((s.fmin + s.fmax) / 2)).render.*field,
                                (s.fmin + s.fmax) / 2) << key;
                EXPECT_EQ(accepted(key + "=" + std::to_string(s.fmin)), !s.min_exclusive) << key;
                EXPECT_FALSE(accepted(key + "=" + std::to_string(s.fmin - 0.5f))) << key;
                EXPECT_FALSE(accepted(key + "=" + std::to_string(s.fmax + 0.5f))) << key;
                EXPECT_FALSE(accepted(key + "=true")) << key;
                break;
            }
            case schema::SwitchKind::Enum: {
                const std::vector<std::string> names = enumNames(s);
                ASSERT_FALSE(names.empty()) << key;
                for (const std::string& name : names) EXPECT_TRUE(accepted(key + "=" + name)) << key << "=" << name;
                EXPECT_FALSE(accepted(key + "=not_a_" + key)) << key;
                break;
            }
        }
    }
}

TEST(Schema, UnknownEnumNameMessageListsTheSchemaNames) {
    try {
        withRender("debug_view=frusta");
        FAIL() << "accepted an unknown debug view";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(R"(unknown debug view "frusta"; expected "none", "stencil_levels", "reflected_frusta", "reflection_texture", "blur_radius" or "reflection_source")"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace speculum
