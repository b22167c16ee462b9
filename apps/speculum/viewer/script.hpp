// Event scripts: a text file of viewer commands, one a line, that drive the viewer through the
// same input handler and settings path as the mouse, the keyboard and the panel. No GL.
//
//   # comment
//   frames N                   render N frames
//   orbit DX DY | pan DX DY    a left | right drag of DX, DY pixels from the view's centre
//   look DX DY                 a left drag (mouse look in fly mode)
//   zoom NOTCHES               wheel notches (positive: towards the target)
//   key NAME                   press and release a key (r, f, tab, h, p, escape, ...)
//   hold NAME FRAMES           hold a key down for FRAMES frames (w, a, s, d, q, e in fly mode)
//   click X Y                  left click at a window pixel (selects the object under it)
//   select NAME                select an object as the panel's list does
//   set KEY VALUE              change a setting as the panel does (KEY=VALUE also accepted)
//   drop PATH                  a file dropped on the window
//   screenshot PATH            the 3D view without the UI, as a PNG
//   window-screenshot PATH     the whole window with the UI, as a PNG
//   camera-json PATH           the panel's camera snippet, written to a file
//   debug VIEW on|off          a debug view (probe_maps, clip_plane, stencil_levels,
//                              reflected_frusta, reflection_texture, blur_radius) as the panel's
//                              Debug section turns it on
//   time SECONDS               pose the scene at SECONDS and pause (scripted runs: the only clock)
//   touch PATH                 give PATH a new modification time (as an editor saving it)
//   signal PATH                write an empty file (tells a test the script reached this line)
//   wait-reload [SECONDS]      render until the scene has been reloaded (or failed to), 30 s default
//   expect-error [TEXT]        fail unless the last reload failed (with TEXT in its message)
//   expect-ok                  fail unless the scene loaded
//   echo TEXT                  print TEXT to stdout
//   quit                       stop here (the end of the script quits too)
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace speculum::viewer {

struct ScriptCommand {
    std::string name;               // "orbit", "set", ...
    std::vector<std::string> args;  // split on white space; the rest of the line for set, echo
    int line = 0;                   // 1-based, for messages
};

// Every command and how many arguments it takes; the viewer's handler table is checked against
// this one at compile time (viewer.cpp), so that a command cannot parse without running.
struct ScriptCommandSpec {
    std::string_view name;
    int min_args, max_args;  // max_args -1: the rest of the line as one argument
};
inline constexpr ScriptCommandSpec kScriptCommands[] = {
    {"frames", 1, 1},       {"orbit", 2, 2},         {"pan", 2, 2},          {"look", 2, 2},
    {"zoom", 1, 1},         {"key", 1, 1},           {"hold", 2, 2},         {"click", 2, 2},
    {"select", 1, 1},       {"set", 1, -1},          {"drop", 1, 1},         {"screenshot", 1, 1},
    {"window-screenshot", 1, 1}, {"camera-json", 1, 1}, {"touch", 1, 1},     {"signal", 1, 1},
    {"wait-reload", 0, 1},  {"expect-error", 0, -1}, {"expect-ok", 0, 0},    {"echo", 0, -1},
    {"quit", 0, 0},         {"debug", 2, 2},         {"time", 1, 1},
};

// Parses the text of a script, checking each command's name and argument count. Throws
// speculum::Error(source, "line N", reason) for the first bad line.
std::vector<ScriptCommand> parseScript(const std::string& text, const std::string& source);
std::vector<ScriptCommand> loadScript(const std::string& path);

// Numbers from a command's arguments; throw speculum::Error naming the line.
float scriptFloat(const ScriptCommand& command, std::size_t index, const std::string& source);
int scriptInt(const ScriptCommand& command, std::size_t index, const std::string& source);

}  // namespace speculum::viewer
