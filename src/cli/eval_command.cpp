#include "eval_command.hpp"

#include "eval_gltf.hpp"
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
#include <scriptmotion/output/writers.hpp>
#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/scene/scene_run.hpp>
#include <scriptmotion/scene/body_lookup.hpp>
#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/spec/spec.hpp>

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
    // Checked before anything is planned or written: the frame, the step (a step taken from --dt
    // or --rate named so), the times.
    check_asset_frame(plan);
    check_step(plan, scene);
    EvalTimes times(plan, window, in_range, plan.rows_per_time(only ? 1 : scene.size()));
    if (plan.usd()) return eval_usd(plan, scene, plan.body ? only : std::nullopt, window, times);
    if (plan.keyframes()) return eval_gltf(plan, scene, only, window, times);

    SceneRun run(scene, plan.frame.value_or(SceneFrame::world), plan.step, only);
    const std::optional<SampleTimes> sampled = times.input() ? std::nullopt : std::optional(times.all());
    OutputFile output(plan.output, plan.inputs);
    // The text formats read no motion; the context holds one for the glTF formats'. The rows are
    // counted ahead for a format that needs them (which plan_eval refuses with --times).
    const DocumentInfo info{only ? scene.body(*only).name : scene.name(), window.t0, window.t1};
    const std::optional<std::size_t> rows =
        sampled ? std::optional(sampled->size() * run.bodies_per_time()) : std::nullopt;
    auto writer = plan.format->make(output.stream(), {scene.body(0).motion, writer_options, plan.gltf, info, rows});
    if (sampled) {
        // Rows streamed to a terminal are not mixed with a progress line there.
        const auto progress = progress_line(plan.progress, output_is_terminal(plan.output), "eval", "times");
        run.run(*sampled, *writer, progress.get());
    } else {
        answer_times(times, *plan.format, *writer, output, [&](double t) { run.next(t, *writer); });
    }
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
