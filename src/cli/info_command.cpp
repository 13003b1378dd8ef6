#include "info_command.hpp"

#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "spec_input.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/motion/build_motion.hpp>
#include <scriptmotion/sampling/summary.hpp>
#include <scriptmotion/sampling/summary_json.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <iostream>
#include <vector>

namespace scriptmotion::cli {
namespace {

std::string point(const Vec3& p) {
    return "[" + number_text(p.x) + ", " + number_text(p.y) + ", " + number_text(p.z) + "]";
}

}  // namespace

void setup_info(CLI::App& app, InfoOptions& o) {
    app.add_option("SPEC", o.spec, "spec file (YAML), - for standard input")->required();
    app.add_flag("--json", o.json, "machine-readable output");
    add_number_option(app, "--max-speed", o.max_speed, kNotNegative, "exit 1 if |v| exceeds this anywhere");
    add_number_option(app, "--max-accel", o.max_accel, kNotNegative, "exit 1 if |a| exceeds this anywhere");
    add_number_option(app, "--max-angular-speed", o.max_angular_speed, kNotNegative,
                      "exit 1 if |omega| exceeds this anywhere");
    add_number_option(app, "--max-angular-accel", o.max_angular_accel, kNotNegative,
                      "exit 1 if |alpha| exceeds this anywhere");
}

int run_info(const InfoOptions& o, std::ostream& out) {
    const Spec spec = load_spec_argument(o.spec);
    const Motion motion = build_motion(spec);
    const MotionSummary s = [&] {
        try {
            return summarize(motion);
        } catch (const SummaryTooLarge& e) {
            spec.source.fail(e.key_path(), e.what());
        }
    }();
    const struct {
        const char* name;
        const char* option;
        const Extreme& extreme;
        const std::optional<double>& limit;
    } limits[] = {{"speed", "--max-speed", s.max_speed, o.max_speed},
                  {"acceleration", "--max-accel", s.max_acceleration, o.max_accel},
                  {"angular speed", "--max-angular-speed", s.max_angular_speed, o.max_angular_speed},
                  {"angular acceleration", "--max-angular-accel", s.max_angular_acceleration, o.max_angular_accel}};
    if (o.json) {
        out << summary_json(motion.name(), s) << '\n';
    } else {
        auto line = [&](const char* what, const Extreme& e) {
            out << what << number_text(e.value) << " at t = " << number_text(e.time) << ", position " << point(e.position)
                << '\n';
        };
        out << "name: " << motion.name() << '\n'
            << "length unit: " << length_unit_name(s.length_unit) << "\n"
            << "time range: [" << number_text(s.start_time) << ", " << number_text(s.end_time) << "]\n"
            << "path length: " << number_text(s.path_length) << " (" << s.path_spans << " spans)\n"
            << "timing: " << s.timing_spans << " spans x " << s.repeat << (s.repeat == 1 ? " cycle\n" : " cycles\n");
        line("min speed: ", s.min_speed);
        line("max speed: ", s.max_speed);
        line("max acceleration: ", s.max_acceleration);
        line("max angular speed: ", s.max_angular_speed);
        line("max angular acceleration: ", s.max_angular_acceleration);
        line("max curvature: ", s.max_curvature);
    }
    out.flush();
    int status = kExitOk;
    for (const auto& l : limits) {
        if (l.limit && l.extreme.value > *l.limit) {
            std::cerr << "scriptmotion: limit exceeded: " << l.name << " " << number_text(l.extreme.value) << " > "
                      << l.option << " " << number_text(*l.limit) << " at t = " << number_text(l.extreme.time)
                      << ", position " << point(l.extreme.position) << '\n';
            status = 1;
        }
    }
    return status;
}

}  // namespace scriptmotion::cli
