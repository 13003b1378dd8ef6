#include "plan_command.hpp"

#include "exit_codes.hpp"
#include "output_file.hpp"

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/spec/spec.hpp>
#include <scriptmotion/timing/fastest.hpp>

#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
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

// The solved timing as the YAML of a top-level `timing:` section, with comments saying what
// produced it.
std::string timing_yaml(const FastestPlan& plan) {
    std::string out = "timing:\n";
    out += "  # Planned by `scriptmotion plan` from timing.fastest: " + plan.method + ".\n";
    out += "  # Duration " + number_text(plan.duration) + "; each limit's maximum (certified in continuous time):\n";
    for (const FastestMaximum& m : plan.maxima) {
        out += "  #   " + m.key + " " + number_text(m.value) + " of " + number_text(m.limit) + " at t = " +
               number_text(m.time) + "\n";
    }
    out += "  bspline:\n    degree: " + std::to_string(plan.timing.degree) + "\n    knots: [";
    for (std::size_t i = 0; i < plan.timing.knots.size(); ++i) out += (i ? ", " : "") + number_text(plan.timing.knots[i]);
    out += "]\n    points:\n";
    for (const auto& p : plan.timing.points) out += "      - [" + number_text(p[0]) + ", " + number_text(p[1]) + "]\n";
    return out;
}

}  // namespace

void setup_plan(CLI::App& app, PlanOptions& o) {
    app.add_option("SPEC", o.spec, "spec file (YAML) whose timing is timing.fastest, - for standard input")->required();
    app.add_option("-o,--output", o.output, "write the planned spec to this file (default: standard output)");
}

int run_plan(const PlanOptions& o) {
    const std::string name = o.spec == "-" ? "<stdin>" : o.spec;
    const std::string text = read_text(o.spec);
    const Spec spec = parse_spec(text, name);
    const FastestPlan plan = plan_fastest(spec);
    // The `timing:` section is the top-level key's lines up to the next top-level key; the
    // comments and blank lines just before that key stay with it.
    const std::vector<std::string> lines = lines_of(text);
    const auto top_level = [](const std::string& line) {
        return !line.empty() && line[0] != ' ' && line[0] != '\t' && line[0] != '#';
    };
    std::size_t begin = 0;
    while (begin < lines.size() && lines[begin].rfind("timing:", 0) != 0) ++begin;
    if (begin == lines.size()) {
        throw UsageError("plan: " + name + ": the timing section must be a top-level 'timing:' key at the start of a line");
    }
    std::size_t end = begin + 1;
    while (end < lines.size() && !top_level(lines[end])) ++end;
    while (end > begin + 1 && (lines[end - 1].empty() || lines[end - 1][0] == '#')) --end;
    OutputFile output(o.output, {{o.spec, "the spec"}});
    std::ostream& out = output.stream();
    for (std::size_t i = 0; i < begin; ++i) out << lines[i] << '\n';
    out << timing_yaml(plan);
    for (std::size_t i = end; i < lines.size(); ++i) out << lines[i] << '\n';
    output.commit();
    return kExitOk;
}

}  // namespace scriptmotion::cli
