#include "eval_command.hpp"

#include "eval_plan.hpp"
#include "eval_support.hpp"
#include "eval_usd.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"
#include "progress_line.hpp"
#include "spec_input.hpp"

#include <scriptmotion/base/units.hpp>
#include <scriptmotion/output/formats.hpp>
#include <scriptmotion/output/gltf_scene.hpp>
#include <scriptmotion/output/writers.hpp>
#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/scene/scene_run.hpp>
#include <scriptmotion/scene/body_lookup.hpp>
#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <algorithm>
#include <optional>
#include <vector>

namespace scriptmotion::cli {
namespace {

// The one body written as one body's output (a single-body spec's, or --body's), or none:
// every body of a scene, with its body column.
std::optional<std::size_t> chosen_body(const EvalPlan& plan, const Scene& scene) {
    if (!scene.has_bodies()) return 0;
    if (!plan.body) return std::nullopt;
    return body_index(scene, *plan.body);
}

// The sampling loop; a step taken from --dt or --rate is named so when it is refused.
SceneRun scene_run(const EvalPlan& plan, const Scene& scene, std::optional<std::size_t> only) {
    check_step(plan, scene);
    return SceneRun(scene, plan.frame.value_or(SceneFrame::world), plan.step, only);
}

// The files eval reads, which -o may not replace.
std::vector<OutputFile::Input> inputs(const EvalPlan& plan) {
    std::vector<OutputFile::Input> in{{plan.spec, "spec"}};
    if (plan.request.kind == SampleRequest::Kind::times) in.push_back({plan.request.times, "--times file"});
    return in;
}

// --format gltf or glb: the keys planned, with their values, before the file opens (all of a
// --times file read first: a glTF file is written whole).
int eval_gltf(const EvalPlan& plan, const Scene& scene, std::optional<std::size_t> only, TimeWindow window,
              const TimeCheck& in_range) {
    GltfSceneSelection chosen;
    if (scene.has_bodies()) chosen.body = only;
    chosen.frame = plan.frame.value_or(SceneFrame::world);
    if (chosen.frame == SceneFrame::parent && !chosen.body) {
        throw UsageError("--frame parent with --format gltf or glb needs --body: the scene's asset already gives "
                         "each carried body in its parent's frame, as a child node");
    }
    const SampleRequest& r = plan.request;
    GltfSceneKeys keys;
    auto progress = progress_line(plan.progress, false, "planning glTF keys", "");
    if (r.kind == SampleRequest::Kind::tolerance) {
        const auto max_keys = static_cast<std::size_t>(std::clamp(plan.max_samples, 2.0, double(kMaxGltfKeys)));
        keys = gltf_scene_keys_within(scene, window.t0, window.t1, r.tolerance, plan.gltf.interpolation, max_keys, chosen,
                                      progress.get());
    } else if (r.kind == SampleRequest::Kind::times) {
        TimesInput input(r.times);
        std::vector<double> listed;
        read_times(input.stream(), input.name(), in_range, [&](double t) { listed.push_back(t); });
        keys = gltf_scene_keys_at(scene, SampleTimes::listed(std::move(listed)), plan.gltf.interpolation, chosen,
                                  progress.get());
    } else {
        keys = gltf_scene_keys_at(scene, sample_times(plan, window, in_range), plan.gltf.interpolation, chosen,
                                  progress.get());
    }
    progress.reset();  // the line cleared before the file is written and --verbose reports
    OutputFile output(plan.output, inputs(plan));
    write_gltf_scene(output.stream(), scene, keys, plan.gltf, {scene.name(), window.t0, window.t1});
    output.commit();
    report_gltf(plan, scene, keys);
    return kExitOk;
}

// eval of a scene, a single-body spec being a scene of one body written as one body's output.
int eval_scene(const EvalPlan& plan, const Scene& scene) {
    const std::optional<std::size_t> only = chosen_body(plan, scene);
    WriterOptions writer_options = plan.text;
    if (plan.length_unit) writer_options.lengths = LengthConversion(scene.length_unit(), *plan.length_unit);
    if (!only) writer_options.bodies = describe_bodies(scene);
    const TimeWindow range = scene.time_range();
    const TimeCheck in_range = [&](double t, const std::string& name) {
        return time_in_range(range, scene.time_range_name(), t, plan.outside, name);
    };
    const TimeWindow window = checked_window(range, scene.time_range_name(), plan.from, plan.to, plan.outside);
    if (plan.usd()) return eval_usd(plan, scene, plan.body ? only : std::nullopt, window, in_range);
    if (plan.keyframes()) return eval_gltf(plan, scene, only, window, in_range);

    SceneRun run = scene_run(plan, scene, only);
    const DocumentInfo info{only ? scene.body(*only).name : scene.name(), window.t0, window.t1};
    const auto open_writer = [&](std::ostream& out, std::optional<std::size_t> rows) {
        // The text formats read no motion; the context holds one for the glTF formats'.
        return plan.format->make(out, {scene.body(0).motion, writer_options, plan.gltf, info, rows});
    };
    if (plan.request.kind == SampleRequest::Kind::times) {
        TimesInput input(plan.request.times);
        OutputFile output(plan.output, inputs(plan));
        auto writer = open_writer(output.stream(), std::nullopt);
        answer_times(input, in_range, *plan.format, *writer, output, [&](double t) { run.next(t, *writer); });
        writer->finish();
        output.commit();
        return kExitOk;
    }
    const SampleTimes times = sample_times(plan, window, in_range, run.bodies_per_time());
    OutputFile output(plan.output, inputs(plan));
    auto writer = open_writer(output.stream(), times.size() * run.bodies_per_time());
    // Rows streamed to a terminal are not mixed with a progress line there.
    const auto progress = progress_line(plan.progress, output_is_terminal(plan.output), "eval", "times");
    run.run(times, *writer, progress.get());
    writer->finish();
    output.commit();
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
                                        "glTF and USD: choose the keys so that the viewer's interpolated curve stays "
                                        "within TOL of the motion (length units; radians for rotation)");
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
                      "glTF and USD: the body box's longest edge (default 5% of the path's size)");
    app.add_flag("--no-mesh", o.no_mesh, "glTF and USD: no box on the animated node (no Cube prim)");
    app.add_flag("--path-line", o.path_line, "glTF: add the path as a line");
    app.add_option("--up", o.up, "glTF and USD: the spec's up axis: y (default) or z (glTF: a parent node turning Z-up into Y-up; "
                   "USD: upAxis Z)")
        ->check(one_of({"y", "z"}));
    add_progress_options(app, o.progress);
    app.add_flag("--verbose", o.verbose, "glTF and USD: print the key count (glTF: and the largest error found)");
}

int run_eval(const EvalOptions& o) {
    const EvalPlan plan = plan_eval(o);
    const SceneSpec spec = load_scene_argument(plan.spec, plan.overrides);
    if (!spec.scene && plan.body) throw UsageError("--body applies to a scene (a spec with 'bodies')");
    if (!spec.scene && plan.frame) throw UsageError("--frame applies to a scene (a spec with 'bodies')");
    return eval_scene(plan, build_scene(spec));
}

}  // namespace scriptmotion::cli
