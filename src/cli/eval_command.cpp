#include "eval_command.hpp"

#include "eval_scene.hpp"
#include "eval_support.hpp"
#include "eval_usd.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"
#include "spec_input.hpp"

#include <scriptmotion/base/units.hpp>
#include <scriptmotion/motion/build_motion.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/output/formats.hpp>
#include <scriptmotion/output/gltf.hpp>
#include <scriptmotion/output/writers.hpp>
#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <algorithm>
#include <iostream>

namespace scriptmotion::cli {
namespace {

// The step of --velocity step (step_of), checked against the motion's time range.
std::optional<double> velocity_step(const EvalOptions& o, const Motion& motion) {
    const std::optional<double> h = step_of(o);
    if (!h) return std::nullopt;
    try {
        motion.check_step(*h);
    } catch (const ArgumentError& e) {
        if (o.step) throw;
        throw UsageError(e.message([&](std::string_view) { return implicit_step_name(o); }));
    }
    return h;
}

// What --verbose prints about a glTF file, and the warning when --tolerance was not reached
// (float32 resolution, or intervals too short to split in float32).
void report_gltf(const EvalOptions& o, const GltfReport& r) {
    if (o.verbose) {
        std::cerr << "scriptmotion: glTF: " << r.keys << " keys" << (r.hold_key ? " and a hold key at t = 0" : "")
                  << "; largest error found at 1/4, 1/2 and 3/4 of the "
                  << "key intervals: position " << number_text(r.position_error);
        if (r.position_error > 0) std::cerr << " at t = " << number_text(r.position_error_time);
        std::cerr << ", rotation " << number_text(r.rotation_error) << " rad";
        if (r.rotation_error > 0) std::cerr << " at t = " << number_text(r.rotation_error_time);
        if (r.time_offset != 0) std::cerr << "; glTF times are t - (" << number_text(r.time_offset) << ")";
        std::cerr << '\n';
    }
    if (o.tolerance && (r.position_error > *o.tolerance || r.rotation_error > *o.tolerance)) {
        std::cerr << "scriptmotion: warning: --tolerance " << number_text(*o.tolerance)
                  << " not reached (float32 resolution): the largest error found is " << number_text(r.position_error)
                  << " in position, " << number_text(r.rotation_error) << " rad in rotation\n";
    }
}

// eval of a single-body spec, as before scenes: its bytes stay as they were.
int eval_motion(const EvalOptions& o, const Motion& motion) {
    const WriterOptions writer_options = text_writer_options(o, motion.length_unit());
    const OutputFormat* const output_format = chosen_format(o);
    const std::string format = chosen_format_name(o, output_format);
    const TimeCheck in_range = [&](double t, const std::string& name) {
        return time_in_range(motion, t, outside_range(o), name);
    };
    DocumentInfo info;
    info.name = motion.name();
    const TimeWindow window = checked_window(motion, o.from, o.to, outside_range(o));
    info.t0 = window.t0;
    info.t1 = window.t1;
    const bool gltf = output_format != nullptr && output_format->keyframes;  // an unknown format is not glTF
    check_format_options(o, gltf, format);
    const std::optional<double> step = velocity_step(o, motion);
    GltfWriter* gltf_writer = nullptr;
    const auto open_writer = [&](std::ostream& out, std::optional<std::size_t> rows) -> std::unique_ptr<Writer> {
        check_writer_format(o, output_format, format, rows);
        const GltfOptions keyframe_options = gltf ? gltf_options(o, format) : GltfOptions{};
        auto writer = output_format->make(out, {motion, writer_options, keyframe_options, info, rows});
        gltf_writer = dynamic_cast<GltfWriter*>(writer.get());
        return writer;
    };
    if (!o.times.empty()) {
        TimesInput input(o.times);
        OutputFile output(o.output, {{o.spec, "spec"}, {o.times, "--times file"}});
        auto writer = open_writer(output.stream(), std::nullopt);
        Sampler sampler(motion, step);
        answer_times(input, in_range, *output_format, *writer, output,
                     [&](double t) { writer->write(sampler.next(t)); });
        writer->finish();
        output.commit();
        if (gltf_writer) report_gltf(o, gltf_writer->report());
        return kExitOk;
    }
    if (o.tolerance) {  // the keys are planned, with their values, before the file opens
        const GltfOptions options = gltf_options(o, format);
        const GltfKeys keys = gltf_keys_within(motion, info.t0, info.t1, *o.tolerance, options.interpolation,
                                               static_cast<std::size_t>(std::clamp(o.max_samples, 2.0, double(kMaxGltfKeys))));
        OutputFile output(o.output, {{o.spec, "spec"}});
        write_gltf(output.stream(), motion, keys, options, info);
        output.commit();
        report_gltf(o, keys.report);
        return kExitOk;
    }
    const SampleTimes times = sample_times(o, window, in_range);
    if (gltf) check_gltf_key_count(times.size());
    OutputFile output(o.output, {{o.spec, "spec"}});
    auto writer = open_writer(output.stream(), times.size());
    Sampler(motion, step).run(times, *writer);
    writer->finish();
    output.commit();
    if (gltf_writer) report_gltf(o, gltf_writer->report());
    return kExitOk;
}

}  // namespace

void setup_eval(CLI::App& app, EvalOptions& o) {
    app.add_option("SPEC", o.spec, "spec file (YAML), - for standard input")->required();
    add_override_option(app, o.overrides);
    auto* dt = add_number_option(app, "--dt", o.dt, kPositiveSeconds, "sample every SECONDS");
    auto* rate = add_number_option(app, "--rate", o.rate, kRate, "sample at HZ samples per second");
    auto* samples = add_number_option(app, "--samples", o.samples, kSampleCount,
                                      "N samples evenly over the range, both ends included");
    auto* at = app.add_option("--at", o.at, "just these times, comma-separated");
    auto* times = app.add_option("--times", o.times, "times listed in FILE, one per line (- for standard input)");
    auto* tolerance = add_number_option(app, "--tolerance", o.tolerance, kPositiveLength,
                                        "glTF: choose the keys so that the viewer's curve stays within TOL of the "
                                        "motion (length units; radians for rotation)");
    for (auto* a : {dt, rate, samples, at, times, tolerance})
        for (auto* b : {dt, rate, samples, at, times, tolerance})
            if (a != b) a->excludes(b);
    add_number_option(app, "--from", o.from, kAnyTime, "start of the window to sample");
    add_number_option(app, "--to", o.to, kAnyTime, "end of the window to sample");
    app.add_option("--format", o.format,
                   output_format_names(", ", " or ") + " (default from -o's extension, else " +
                       std::string(default_output_format().name) + ")");
    app.add_option("--columns", o.columns, "comma-separated columns to write, in order");
    add_number_option(app, "--precision", o.precision, kPrecision, "N significant digits instead of shortest round trip");
    app.add_flag("--body-frame", o.body_frame, "angular velocity and acceleration in the body frame");
    app.add_option("--body", o.body, "a scene: only this body's state, as one body's output (no body column)")->check(non_empty_name());
    app.add_option("--frame", o.frame,
                   "a scene: world (default: every body's world state) or parent (each body's state in its "
                   "parent's frame)")
        ->check(one_of({"world", "parent"}));
    app.add_option("--velocity", o.velocity,
                   "exact (v(t) and omega(t), default) or step (the mean velocity and the constant angular "
                   "velocity over each step [t, t + H])")
        ->check(one_of({"exact", "step"}));
    add_number_option(app, "--step", o.step, kPositiveSeconds,
                      "the step H of --velocity step (default --dt or 1/--rate; needed with --samples, --at, --times)");
    app.add_option("--outside", o.outside,
                   "a time outside the motion's time range: error (default) or clamp (the nearest end)")
        ->check(one_of({"error", "clamp"}));
    std::vector<std::string> units;
    for (LengthUnit unit : kLengthUnits) units.emplace_back(length_unit_name(unit));
    app.add_option("--length-unit", o.length_unit,
                   "write lengths, velocities and accelerations in UNIT: " + length_unit_names(", ", " or ") +
                       " (default: the spec's units.length)")
        ->check(one_of(units));
    app.add_option("-o,--output", o.output, "write to FILE (atomically) instead of standard output");
    add_number_option(app, "--max-samples", o.max_samples, kSampleLimit, "refuse to write more samples than this (default 1e8)");
    app.add_option("--interpolation", o.interpolation, "glTF: cubic (CUBICSPLINE with exact tangents, default) or linear")
        ->check(one_of({"cubic", "linear"}));
    add_number_option(app, "--mesh-size", o.mesh_size, kPositiveLength,
                      "glTF: the body box's longest edge (default 5% of the path's size)");
    app.add_flag("--no-mesh", o.no_mesh, "glTF: no box on the animated node");
    app.add_flag("--path-line", o.path_line, "glTF: add the path as a line");
    app.add_option("--up", o.up, "glTF: the spec's up axis: y (default) or z (adds a parent node turning Z-up into Y-up)")
        ->check(one_of({"y", "z"}));
    app.add_flag("--verbose", o.verbose, "glTF: print the key count and the largest error found");
}

int run_eval(const EvalOptions& o) {
    check_sampling_options(o);
    const SceneSpec spec = load_scene_argument(o.spec, o.overrides);
    const OutputFormat* format = chosen_format(o);
    if (format && format->name == "usda") return eval_usd(o, build_scene(spec));  // one body: a scene of one
    if (spec.scene) return eval_scene(o, build_scene(spec));
    if (!o.body.empty()) throw UsageError("--body applies to a scene (a spec with 'bodies')");
    if (!o.frame.empty()) throw UsageError("--frame applies to a scene (a spec with 'bodies')");
    return eval_motion(o, build_motion(spec.bodies.front().motion));
}

}  // namespace scriptmotion::cli
