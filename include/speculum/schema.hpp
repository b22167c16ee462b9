// The one description of the scene file's `render` switches and of every enum's names: the
// loader validates with it, the viewer's panel builds its widgets from it, and a test checks
// that docs/scene-format.md lists all of it.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "speculum/options.hpp"
#include "speculum/scene.hpp"

namespace speculum::schema {

// The mirror keys only the texture method honours, and why each is refused on a stencil mirror
// (the loader and the viewer's settings say the same).
inline constexpr std::string_view kTextureMirrorKeys[] = {"resolution_scale", "roughness", "blur", "distortion",
                                                           "guard_band"};
inline constexpr std::string_view kNeedsTextureMethod =
    "needs \"method\": \"texture\" (a stencil mirror draws its reflection in place, sharp and unbent, at the "
    "screen's resolution)";

// One value of an enum: the name a scene file uses and a label for the panel.
template <class Enum>
struct EnumName {
    Enum value;
    std::string_view name;
    std::string_view label;
};

// An enum's names and what the enum is called in messages ("unknown clip mode ...").
template <class Enum>
struct EnumSchema {
    std::string_view what;
    std::span<const EnumName<Enum>> names;
};

const EnumSchema<ClipMode>& enumSchema(ClipMode);
const EnumSchema<ProbeMode>& enumSchema(ProbeMode);
const EnumSchema<DebugView>& enumSchema(DebugView);
const EnumSchema<ProbeUpdate>& enumSchema(ProbeUpdate);
const EnumSchema<MirrorMethod>& enumSchema(MirrorMethod);
const EnumSchema<MirrorBlur>& enumSchema(MirrorBlur);
const EnumSchema<AlphaMode>& enumSchema(AlphaMode);

// An integer that takes only listed values (msaa: 1, 2, 4, 8), each with a panel label.
struct IntValue {
    int value;
    std::string_view label;
};

enum class SwitchKind {
    Bool,       // true or false
    IntRange,   // an integer from min to max
    IntChoice,  // one of int_values
    Enum,       // one of the enum's names
    FloatRange, // a number from fmin to fmax (above fmin where min_exclusive)
};

// A pointer to the RenderOptions field a switch sets.
using RenderField = std::variant<bool RenderOptions::*, int RenderOptions::*, ClipMode RenderOptions::*,
                                 ProbeMode RenderOptions::*, DebugView RenderOptions::*, float RenderOptions::*>;

struct RenderSwitch {
    std::string_view key;          // in the scene file's `render` section
    std::string_view label;        // for the panel
    std::string_view description;  // one line, as in options.hpp
    SwitchKind kind;
    RenderField field;
    int min = 0, max = 0;                  // IntRange
    std::span<const IntValue> int_values = {};  // IntChoice
    std::string_view unit = {};                 // IntChoice: "samples per pixel"
    float fmin = 0.0f, fmax = 0.0f;             // FloatRange
    bool min_exclusive = false;                 // FloatRange: fmin itself refused (a thickness of 0)
};

// Every field of RenderOptions, in the order of the docs' table.
std::span<const RenderSwitch> renderSwitches();
// An IntChoice's values in words: "1, 2, 4 or 8 samples per pixel".
std::string allowedValues(const RenderSwitch& s);
// The switch named `key` ("msaa", without "render."); null when there is none.
const RenderSwitch* findRenderSwitch(std::string_view key);

}  // namespace speculum::schema
