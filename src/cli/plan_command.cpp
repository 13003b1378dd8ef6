#include "plan_command.hpp"

#include "exit_codes.hpp"
#include "output_file.hpp"

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/spec/spec.hpp>
#include <scriptmotion/timing/fastest.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

namespace scriptmotion::cli {
namespace {

std::string read_text(const std::string& path) {
    if (path == "-") return std::string(std::istreambuf_iterator<char>(std::cin), {});
    std::ifstream in(path, std::ios::binary);
    if (!in) load_spec(path);  // throws the InputError that names why
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// One timing section of the file: the `timing:` key's line, the lines under it, and the key's
// indentation (0 for a single-body spec's, deeper for a body of a scene).
struct TimingSection {
    std::size_t begin = 0, end = 0, indent = 0;
};

std::size_t indentation(const std::string& line) { return std::min(line.find_first_not_of(' '), line.size()); }

// A line holding nothing but blanks or a comment.
bool blank_or_comment(const std::string& line) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    return first == std::string::npos || line[first] == '#';
}

// Whether `text` (a line less its indentation) is the key `timing:` with nothing after it but
// blanks or a comment.
bool bare_timing_key(std::string_view text) {
    if (text.substr(0, 7) != "timing:") return false;
    const std::size_t rest = text.find_first_not_of(" \t\r", 7);
    return rest == std::string_view::npos || text[rest] == '#';
}

// The section of the timing whose value starts at `value` (the spec's source location: a flow
// value on the key's line, a block value on a line below it). `key` names it in the refusal.
TimingSection timing_section(const std::vector<std::string>& lines, SourceLocation value, const std::string& name,
                             const std::string& key) {
    const auto refuse = [&]() -> TimingSection {
        throw UsageError("plan: " + name + ":" + std::to_string(value.line) + ": " + key +
                         ": the timing section must be a 'timing:' key at the start of its own line");
    };
    if (value.line < 1 || std::size_t(value.line) > lines.size()) return refuse();
    std::size_t at = std::size_t(value.line) - 1;
    const std::string& first = lines[at];
    const std::string before = first.substr(0, std::min(first.size(), std::size_t(std::max(value.column - 1, 0))));
    const std::size_t start = indentation(before);
    if (std::string_view(before).substr(start, 7) != "timing:" ||
        before.find_first_not_of(' ', start + 7) != std::string::npos) {
        // A block value: the key is the line above it, comments and blank lines aside.
        do {
            if (at == 0) return refuse();
            --at;
        } while (blank_or_comment(lines[at]));
        if (!bare_timing_key(std::string_view(lines[at]).substr(indentation(lines[at])))) return refuse();
    }
    TimingSection section{at, at + 1, indentation(lines[at])};
    while (section.end < lines.size() &&
           (blank_or_comment(lines[section.end]) || indentation(lines[section.end]) > section.indent)) {
        ++section.end;
    }
    // The blank lines and the comments at the next key's indentation just before it stay with it.
    while (section.end > section.begin + 1 && blank_or_comment(lines[section.end - 1]) &&
           (lines[section.end - 1].find_first_not_of(" \t\r") == std::string::npos ||
            indentation(lines[section.end - 1]) <= section.indent)) {
        --section.end;
    }
    return section;
}

// The solved timing as the YAML of a `timing:` section indented by `indent`, with comments
// saying what produced it (`key`: the fastest timing's key path).
std::string timing_yaml(const FastestPlan& plan, const std::string& key, std::size_t indent) {
    const std::string in(indent, ' ');
    std::string out = in + "timing:\n";
    out += in + "  # Planned by `scriptmotion plan` from " + key + ": " + plan.method + ".\n";
    out += in + "  # Duration " + number_text(plan.duration) + "; each limit's maximum (certified in continuous time):\n";
    for (const FastestMaximum& m : plan.maxima) {
        out += in + "  #   " + m.key + " " + number_text(m.value) + " of " + number_text(m.limit) + " at t = " +
               number_text(m.time) + "\n";
    }
    out += in + "  bspline:\n" + in + "    degree: " + std::to_string(plan.timing.degree) + "\n" + in + "    knots: [";
    for (std::size_t i = 0; i < plan.timing.knots.size(); ++i) out += (i ? ", " : "") + number_text(plan.timing.knots[i]);
    out += "]\n" + in + "    points:\n";
    for (const auto& p : plan.timing.points) {
        out += in + "      - [" + number_text(p[0]) + ", " + number_text(p[1]) + "]\n";
    }
    return out;
}

}  // namespace

void setup_plan(CLI::App& app, PlanOptions& o) {
    app.add_option("SPEC", o.spec,
                   "spec file (YAML) whose timing, or a scene body's, is timing.fastest, - for standard input")
        ->required();
    app.add_option("-o,--output", o.output, "write the planned spec to this file (default: standard output)");
}

int run_plan(const PlanOptions& o) {
    const std::string name = o.spec == "-" ? "<stdin>" : o.spec;
    const std::string text = read_text(o.spec);
    const SceneSpec scene = parse_scene(text, name);
    const std::vector<std::string> lines = lines_of(text);
    // Each fastest timing's section and its solved YAML, by the section's first line (bodies
    // sharing one motion through a YAML alias share its section).
    std::map<std::size_t, std::pair<TimingSection, std::string>> planned;
    for (const BodySpec& body : scene.bodies) {
        const Spec& spec = body.motion;
        const bool fastest = spec.timing && spec.timing->form == TimingSpec::Form::fastest;
        if (scene.scene && !fastest) continue;  // a body with another timing is written as it is
        const FastestPlan plan = plan_fastest(spec);  // (for a single-body spec: its refusal of another timing)
        const std::string key = spec.source.full_path("timing");
        const TimingSection section = timing_section(lines, spec.source.find("timing"), name, key);
        planned.try_emplace(section.begin, section, timing_yaml(plan, key + ".fastest", section.indent));
    }
    if (planned.empty()) {
        scene.source.fail("bodies", "no body's timing is timing.fastest: there is nothing to plan in another timing form");
    }
    OutputFile output(o.output, {{o.spec, "the spec"}});
    std::ostream& out = output.stream();
    for (std::size_t i = 0; i < lines.size();) {
        const auto section = planned.find(i);
        if (section == planned.end()) {
            out << lines[i++] << '\n';
            continue;
        }
        out << section->second.second;
        i = section->second.first.end;
    }
    output.commit();
    return kExitOk;
}

}  // namespace scriptmotion::cli
