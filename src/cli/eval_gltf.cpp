#include "eval_gltf.hpp"

#include "exit_codes.hpp"
#include "output_file.hpp"
#include "progress_line.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/output/gltf_scene.hpp>

#include <algorithm>
#include <iostream>

namespace scriptmotion::cli {
namespace {

// What --verbose prints about a glTF file, a line per node (one body's: no body named), and the
// warning for each node whose error is over --tolerance (float32 resolution).
void report_gltf(const EvalPlan& plan, const Scene& scene, const GltfSceneKeys& keys) {
    const std::optional<double> tolerance =
        plan.request.kind == SampleRequest::Kind::tolerance ? std::optional(plan.request.tolerance) : std::nullopt;
    for (const GltfSceneNode& node : keys.nodes) {
        const GltfReport& r = node.world;
        const std::string& name = scene.body(node.body).name;
        // A scene's nodes are named, their error is the world curve's; one body's is its motion's.
        std::string verbose_label, warning_label;
        const char* error = "error";
        if (scene.has_bodies()) {
            std::string channels = node.channels == GltfChannels::world    ? "world motion"
                                   : node.channels == GltfChannels::parent ? "motion in its parent's frame"
                                                                           : "own motion";
            if (node.parent) channels += ", child of " + scene.body(keys.nodes[*node.parent].body).name;
            verbose_label = "body " + name + " (" + channels + "): ";
            warning_label = "body " + name + ": ";
            error = "world error";
        }
        if (plan.verbose) {
            std::cerr << "scriptmotion: glTF: " << verbose_label << r.keys << " keys"
                      << (r.hold_key ? " and a hold key at t = 0" : "") << "; largest " << error
                      << " found at 1/4, 1/2 and 3/4 of the key intervals: position " << number_text(r.position_error);
            if (r.position_error > 0) std::cerr << " at t = " << number_text(r.position_error_time);
            std::cerr << ", rotation " << number_text(r.rotation_error) << " rad";
            if (r.rotation_error > 0) std::cerr << " at t = " << number_text(r.rotation_error_time);
            if (r.time_offset != 0) std::cerr << "; glTF times are t - (" << number_text(r.time_offset) << ")";
            std::cerr << '\n';
        }
        if (tolerance && (r.position_error > *tolerance || r.rotation_error > *tolerance)) {
            std::cerr << "scriptmotion: warning: " << warning_label << "--tolerance " << number_text(*tolerance)
                      << " not reached (float32 resolution): the largest " << error << " found is "
                      << number_text(r.position_error) << " in position, " << number_text(r.rotation_error)
                      << " rad in rotation\n";
        }
    }
}

}  // namespace

int eval_gltf(const EvalPlan& plan, const Scene& scene, std::optional<std::size_t> only, TimeWindow window,
              EvalTimes& times) {
    GltfSceneSelection chosen;
    if (scene.has_bodies()) chosen.body = only;
    chosen.frame = plan.frame.value_or(SceneFrame::world);
    const SampleRequest& r = plan.request;
    GltfSceneKeys keys;
    auto progress = progress_line(plan.progress, false, "planning glTF keys", "");
    if (r.kind == SampleRequest::Kind::tolerance) {
        const auto max_keys = static_cast<std::size_t>(std::clamp(plan.max_samples, 2.0, double(kMaxGltfKeys)));
        keys = gltf_scene_keys_within(scene, window.t0, window.t1, r.tolerance, plan.gltf.interpolation, max_keys, chosen,
                                      progress.get());
    } else {
        // (all of a --times file read first: a glTF file is written whole)
        keys = gltf_scene_keys_at(scene, times.all(), plan.gltf.interpolation, chosen, progress.get());
    }
    progress.reset();  // the line cleared before the file is written and --verbose reports
    OutputFile output(plan.output, plan.inputs);
    write_gltf_scene(output.stream(), scene, keys, plan.gltf, {scene.name(), window.t0, window.t1});
    output.commit();
    report_gltf(plan, scene, keys);
    return kExitOk;
}

}  // namespace scriptmotion::cli
