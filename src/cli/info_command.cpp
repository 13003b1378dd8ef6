#include "info_command.hpp"

#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "progress_line.hpp"
#include "spec_input.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/motion/build_motion.hpp>
#include <scriptmotion/summary/summary.hpp>
#include <scriptmotion/summary/summary_json.hpp>
#include <scriptmotion/summary/timing_report.hpp>
#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <iostream>
#include <vector>

namespace scriptmotion::cli {
namespace {

std::string point(const Vec3& p) {
    return "[" + number_text(p.x) + ", " + number_text(p.y) + ", " + number_text(p.z) + "]";
}

// Four significant digits, for a fraction.
std::string fraction_text(double value) {
    char buffer[kMaxNumberChars];
    return std::string(buffer, write_number(buffer, value, 4));
}

// What binds a fastest timing: a line per limit (scriptmotion(1) INFO).
void write_timing_report(std::ostream& out, const TimingReport& r) {
    out << "fastest timing: duration " << number_text(r.duration) << ", limits active within "
        << number_text(kActiveTolerance) << " relative\n";
    for (const LimitReport& l : r.limits) {
        out << "limit " << l.key << (l.axis >= 0 ? "[" + std::to_string(l.axis) + "]" : "") << " "
            << number_text(l.limit) << ": max " << number_text(l.value) << " at t = " << number_text(l.time)
            << ", s = " << number_text(l.distance) << ", u = " << number_text(l.path_parameter) << ", position "
            << point(l.position) << ", active " << fraction_text(l.active_fraction) << " of the time\n";
    }
}

// The report's lines from the path length on (those of one motion and of each scene body).
void write_figures(std::ostream& out, const MotionSummary& s) {
    auto line = [&](const char* what, const Extreme& e) {
        out << what << number_text(e.value) << " at t = " << number_text(e.time) << ", position " << point(e.position)
            << '\n';
    };
    out << "path length: " << number_text(s.path_length) << " (" << s.path_spans << " spans)\n"
        << "timing: " << s.timing_spans << " spans x " << s.repeat << (s.repeat == 1 ? " cycle\n" : " cycles\n");
    line("min speed: ", s.min_speed);
    line("max speed: ", s.max_speed);
    line("max acceleration: ", s.max_acceleration);
    line("max angular speed: ", s.max_angular_speed);
    line("max angular acceleration: ", s.max_angular_acceleration);
    line("max curvature: ", s.max_curvature);
    if (s.timing) write_timing_report(out, *s.timing);
}

// Says on standard error where a --max-* limit is exceeded; 1 if one is, else 0. who leads
// each message ("" for a motion, "body NAME: " for a scene's body).
int check_limits(const InfoOptions& o, const MotionSummary& s, const std::string& who) {
    const struct {
        const char* name;
        const char* option;
        const Extreme& extreme;
        const std::optional<double>& limit;
    } limits[] = {{"speed", "--max-speed", s.max_speed, o.max_speed},
                  {"acceleration", "--max-accel", s.max_acceleration, o.max_accel},
                  {"angular speed", "--max-angular-speed", s.max_angular_speed, o.max_angular_speed},
                  {"angular acceleration", "--max-angular-accel", s.max_angular_acceleration, o.max_angular_accel}};
    int status = kExitOk;
    for (const auto& l : limits) {
        if (l.limit && l.extreme.value > *l.limit) {
            std::cerr << "scriptmotion: limit exceeded: " << who << l.name << " " << number_text(l.extreme.value) << " > "
                      << l.option << " " << number_text(*l.limit) << " at t = " << number_text(l.extreme.time)
                      << ", position " << point(l.extreme.position) << '\n';
            status = 1;
        }
    }
    return status;
}

// A scene: a header, then each body's block (its world motion's figures); a single-body spec,
// a scene of one body, as one motion's report.
int run_scene_info(const InfoOptions& o, const SceneSpec& spec, std::ostream& out) {
    const Scene scene = build_scene(spec);
    scene.prepare();
    std::vector<MotionSummary> summaries;
    auto progress = progress_line(o.progress, false, "info", scene.has_bodies() ? "bodies" : "");
    try {
        summaries = summarize_bodies(scene, progress.get());
    } catch (const SummaryTooLarge& e) {
        for (const BodySpec& body : spec.bodies) {
            if (body.name == e.body()) body.motion.source.fail(e.key_path(), e.what());
        }
        throw;
    }
    progress.reset();  // the line cleared before the report
    if (o.json) {
        out << summary_json(scene, summaries) << '\n';
    } else if (!scene.has_bodies()) {
        out << "name: " << scene.name() << '\n'
            << "length unit: " << length_unit_name(summaries.front().length_unit) << "\n"
            << "time range: [" << number_text(summaries.front().start_time) << ", "
            << number_text(summaries.front().end_time) << "]\n";
        write_figures(out, summaries.front());
    } else {
        std::string names;
        for (const SceneBody& body : scene.bodies()) names += (names.empty() ? "" : ", ") + body.name;
        out << "name: " << scene.name() << '\n'
            << "bodies: " << scene.size() << " (" << names << ")\n"
            << "length unit: " << length_unit_name(scene.length_unit()) << "\n"
            << "time range: [" << number_text(scene.start_time()) << ", " << number_text(scene.end_time()) << "]\n";
        for (std::size_t i = 0; i < scene.size(); ++i) {
            const SceneBody& body = scene.body(i);
            out << "\nbody: " << body.name << '\n'
                << "parent: " << (body.parent ? scene.body(*body.parent).name : "none") << '\n' << "looks at: ";
            if (!body.aim) {
                out << "nothing\n";
            } else if (body.aim->body) {
                out << "body " << scene.body(*body.aim->body).name << '\n';
            } else {
                out << "point " << point(body.aim->point) << '\n';
            }
            write_figures(out, summaries[i]);
        }
    }
    out.flush();
    int status = kExitOk;
    for (std::size_t i = 0; i < scene.size(); ++i) {
        const std::string who = scene.has_bodies() ? "body " + scene.body(i).name + ": " : "";
        if (check_limits(o, summaries[i], who) != kExitOk) status = 1;
    }
    return status;
}

}  // namespace

void setup_info(CLI::App& app, InfoOptions& o) {
    app.add_option("SPEC", o.spec, "spec file (YAML), - for standard input")->required();
    add_override_option(app, o.overrides);
    app.add_flag("--json", o.json, "machine-readable output");
    add_progress_options(app, o.progress);
    add_number_option(app, "--max-speed", o.max_speed, kNotNegative, "exit 1 if |v| exceeds this anywhere");
    add_number_option(app, "--max-accel", o.max_accel, kNotNegative, "exit 1 if |a| exceeds this anywhere");
    add_number_option(app, "--max-angular-speed", o.max_angular_speed, kNotNegative,
                      "exit 1 if |omega| exceeds this anywhere");
    add_number_option(app, "--max-angular-accel", o.max_angular_accel, kNotNegative,
                      "exit 1 if |alpha| exceeds this anywhere");
}

int run_info(const InfoOptions& o, std::ostream& out) {
    return run_scene_info(o, load_scene_argument(o.spec, o.overrides), out);
}

}  // namespace scriptmotion::cli
