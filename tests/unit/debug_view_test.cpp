// render.debug_view in scene files and --set overrides: the names it takes and what it refuses.
#include <gtest/gtest.h>

#include "speculum/error.hpp"
#include "speculum/scene_loader.hpp"

namespace speculum {
namespace {

Scene parse(const std::string& render, const std::vector<std::string>& overrides = {}) {
    return parseScene(R"({"objects": [], "render": )" + render + "}", "debug.json", ".", overrides);
}

TEST(DebugViewLoader, DefaultsToNone) {
    EXPECT_EQ(parse("{}").render.debug_view, DebugView::None);
    EXPECT_EQ(RenderOptions{}.debug_view, DebugView::None);
}

TEST(DebugViewLoader, ReadsEachName) {
    EXPECT_EQ(parse(R"({"debug_view": "none"})").render.debug_view, DebugView::None);
    EXPECT_EQ(parse(R"({"debug_view": "stencil_levels"})").render.debug_view, DebugView::StencilLevels);
}

TEST(DebugViewLoader, OverrideSetsIt) {
    EXPECT_EQ(parse("{}", {"render.debug_view=\"stencil_levels\""}).render.debug_view, DebugView::StencilLevels);
}

TEST(DebugViewLoader, RefusesUnknownNamesAndTypes) {
    for (const char* bad : {R"({"debug_view": "stencil"})", R"({"debug_view": 1})", R"({"debug_view": true})"}) {
        try {
            parse(bad);
            ADD_FAILURE() << "parsed without error: " << bad;
        } catch (const Error& e) {
            EXPECT_EQ(e.key(), "render.debug_view") << e.what();
            EXPECT_EQ(e.file(), "debug.json");
        }
    }
    try {
        parse(R"({"debug_view": "stencil_level"})");
        ADD_FAILURE() << "an unknown debug view parsed";
    } catch (const Error& e) {
        EXPECT_NE(e.reason().find("\"stencil_levels\""), std::string::npos) << e.what();
    }
}

TEST(DebugViewLoader, MisspelledKeyIsSuggested) {
    try {
        parse(R"({"debug_veiw": "none"})");
        ADD_FAILURE() << "a misspelled key parsed";
    } catch (const Error& e) {
        EXPECT_NE(e.reason().find("did you mean \"debug_view\""), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace speculum
