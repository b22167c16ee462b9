// Event script parsing.
#include "viewer/script.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "speculum/error.hpp"

namespace speculum::viewer {

namespace {

const ScriptCommandSpec* findCommand(std::string_view name) {
    for (const ScriptCommandSpec& spec : kScriptCommands)
        if (spec.name == name) return &spec;
    return nullptr;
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
        const ScriptCommandSpec* spec = findCommand(c.name);
        if (!spec) throw Error(source, where, "unknown command \"" + c.name + "\"");
        if (spec->max_args < 0) {
            if (!rest.empty()) c.args.push_back(rest);
        } else {
            std::istringstream words(rest);
            for (std::string w; words >> w;) c.args.push_back(w);
        }
        const int n = static_cast<int>(c.args.size());
        if (n < spec->min_args || (spec->max_args >= 0 && n > spec->max_args))
            throw Error(source, where, c.name + " takes " + std::to_string(spec->min_args) +
                                           (spec->max_args == spec->min_args ? "" : " or more") + " argument(s), got " +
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
