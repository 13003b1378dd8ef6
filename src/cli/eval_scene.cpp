#include "eval_scene.hpp"

#include "eval_scene_gltf.hpp"
#include "eval_support.hpp"
#include "exit_codes.hpp"
#include "output_file.hpp"
#include "spec_input.hpp"

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/output/formats.hpp>
#include <scriptmotion/output/writers.hpp>
#include <scriptmotion/sampling/scene_run.hpp>

#include <algorithm>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

namespace scriptmotion::cli {
namespace {

// The index of --body's body, if one is asked for.
std::optional<std::size_t> chosen_body(const EvalOptions& o, const Scene& scene) {
    if (o.body.empty()) return std::nullopt;
    return body_argument(scene, o.body);
}

// The sampling loop, its step (--velocity step) checked against the scene's time range.
SceneRun scene_run(const EvalOptions& o, const Scene& scene, std::optional<std::size_t> only) {
    const SceneFrame frame = o.frame == "parent" ? SceneFrame::parent : SceneFrame::world;
    try {
        return SceneRun(scene, frame, step_of(o), only);
    } catch (const ArgumentError& e) {
        if (o.step || o.velocity != "step") throw;
        throw UsageError(e.message([&](std::string_view) { return implicit_step_name(o); }));
    }
}

// --format gltf or glb: the times (all of a --times file read first: a glTF file is written
// whole), then the scene's glTF writer.
int scene_gltf(const EvalOptions& o, const Scene& scene, TimeWindow window, const TimeCheck& in_range) {
    if (o.tolerance) return eval_scene_gltf(o, scene, window, nullptr);
    if (!o.times.empty()) {
        TimesInput input(o.times);
        std::vector<double> listed;
        read_times(input.stream(), input.name(), in_range, [&](double t) { listed.push_back(t); });
        const SampleTimes times = SampleTimes::listed(std::move(listed));
        return eval_scene_gltf(o, scene, window, &times);
    }
    const SampleTimes times = sample_times(o, window, in_range);
    return eval_scene_gltf(o, scene, window, &times);
}

}  // namespace

int eval_scene(const EvalOptions& o, const Scene& scene) {
    const std::optional<std::size_t> only = chosen_body(o, scene);
    WriterOptions writer_options = text_writer_options(o, scene.length_unit());
    if (!only) writer_options.bodies = describe_bodies(scene);
    const OutputFormat* const output_format = chosen_format(o);
    const std::string format = chosen_format_name(o, output_format);
    const TimeWindow range = scene.time_range();
    const TimeCheck in_range = [&](double t, const std::string& name) {
        return time_in_range(range, "the scene's", t, outside_range(o), name);
    };
    const TimeWindow window = checked_window(range, "the scene's", o.from, o.to, outside_range(o));
    const bool gltf = output_format != nullptr && output_format->keyframes;  // an unknown format is not glTF
    check_format_options(o, gltf, format);
    if (gltf) return scene_gltf(o, scene, window, in_range);

    SceneRun run = scene_run(o, scene, only);
    DocumentInfo info;
    info.name = only ? scene.body(*only).name : scene.name();
    info.t0 = window.t0;
    info.t1 = window.t1;
    const auto open_writer = [&](std::ostream& out, std::optional<std::size_t> rows) {
        check_writer_format(o, output_format, format, rows);
        // The text formats read no motion; the context holds one for the glTF formats'.
        return output_format->make(out, {scene.body(0).motion, writer_options, GltfOptions{}, info, rows});
    };
    if (!o.times.empty()) {
        TimesInput input(o.times);
        OutputFile output(o.output, {{o.spec, "spec"}, {o.times, "--times file"}});
        auto writer = open_writer(output.stream(), std::nullopt);
        answer_times(input, in_range, *output_format, *writer, output, [&](double t) { run.next(t, *writer); });
        writer->finish();
        output.commit();
        return kExitOk;
    }
    const SampleTimes times = sample_times(o, window, in_range, run.bodies_per_time());
    OutputFile output(o.output, {{o.spec, "spec"}});
    auto writer = open_writer(output.stream(), times.size() * run.bodies_per_time());
    run.run(times, *writer);
    writer->finish();
    output.commit();
    return kExitOk;
}

}  // namespace scriptmotion::cli
