#include "eval_gltf.hpp"

#include "exit_codes.hpp"
#include "output_file.hpp"
#include "progress_line.hpp"

#include <scriptmotion/output/gltf_scene.hpp>

#include <algorithm>

namespace scriptmotion::cli {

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
