// Event script parsing.
#include "viewer/script.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "speculum/error.hpp"

namespace speculum::viewer {

namespace {

struct Arity {
    int min, max;  // max -1: the rest of the line as one argument
};

const std::map<std::string, Arity>& commands() {
    static const std::map<std::string, Arity> table = {
        {"frames", {1, 1}},       {"orbit", {2, 2}},        {"pan", {2, 2}},
        {"look", {2, 2}},         {"zoom", {1, 1}},         {"key", {1, 1}},
        {"hold", {2, 2}},         {"click", {2, 2}},        {"select", {1, 1}},
        {"set", {1, -1}},         {"drop", {1, 1}},         {"screenshot", {1, 1}},
        {"window-screenshot", {1, 1}}, {"camera-json", {1, 1}}, {"touch", {1, 1}},
        {"signal", {1, 1}},       {"wait-reload", {0, 1}},  {"expect-error", {0, -1}},
        {"expect-ok", {0, 0}},    {"echo", {0, -1}},        {"quit", {0, 0}},
        {"debug", {2, 2}},
    };
    return table;
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

std::vector<ScriptCommand> parseScript(const std::string& text, const std::string& source) {
    std::vector<ScriptCommand> out;
    std::istringstream lines(text);
    std::string line;
    int number = 0;
    while (std::getline(lines, line)) {
        ++number;
        line = trim(line);
        if (line.empty() || line[0] == '#') continue;
        const std::string where = "line " + std::to_string(number);
        ScriptCommand c;
        c.line = number;
        const auto space = line.find_first_of(" \t");
        c.name = line.substr(0, space);
        const std::string rest = space == std::string::npos ? "" : trim(line.substr(space));
        const auto it = commands().find(c.name);
        if (it == commands().end()) throw Error(source, where, "unknown command \"" + c.name + "\"");
        if (it->second.max < 0) {
            if (!rest.empty()) c.args.push_back(rest);
        } else {
            std::istringstream words(rest);
            for (std::string w; words >> w;) c.args.push_back(w);
        }
        const int n = static_cast<int>(c.args.size());
        if (n < it->second.min || (it->second.max >= 0 && n > it->second.max))
            throw Error(source, where, c.name + " takes " + std::to_string(it->second.min) +
                                           (it->second.max == it->second.min ? "" : " or more") + " argument(s), got " +
                                           std::to_string(n));
        out.push_back(std::move(c));
    }
    return out;
}

std::vector<ScriptCommand> loadScript(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(path, "", std::filesystem::is_directory(path, ec) ? "is a directory, not a script file"
                              : std::filesystem::exists(path, ec)      ? "is not a regular file"
                                                                       : "no such script file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "", "cannot read the script");
    std::ostringstream text;
    text << in.rdbuf();
    return parseScript(text.str(), path);
}

float scriptFloat(const ScriptCommand& c, std::size_t i, const std::string& source) {
    try {
        std::size_t used = 0;
        const float x = std::stof(c.args.at(i), &used);
        if (used == c.args[i].size()) return x;
    } catch (const std::exception&) {
    }
    throw Error(source, "line " + std::to_string(c.line),
                c.name + ": expected a number, got \"" + (i < c.args.size() ? c.args[i] : "") + "\"");
}

int scriptInt(const ScriptCommand& c, std::size_t i, const std::string& source) {
    const float x = scriptFloat(c, i, source);
    if (x != float(int(x)) || x < 0)
        throw Error(source, "line " + std::to_string(c.line), c.name + ": expected a whole number, got " + c.args[i]);
    return int(x);
}

}  // namespace speculum::viewer
