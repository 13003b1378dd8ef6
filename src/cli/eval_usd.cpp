#include "eval_usd.hpp"

#include "exit_codes.hpp"
#include "output_file.hpp"
#include "progress_line.hpp"

#include <scriptmotion/output/usd.hpp>

#include <algorithm>
#include <iostream>

namespace scriptmotion::cli {
namespace {

// The stage's options from the plan (check_usd_format refused those that do not apply).
// (check_asset_frame and check_step have checked the frame and the step.)
UsdOptions usd_options(const EvalPlan& plan, std::optional<std::size_t> only) {
    UsdOptions u;
    u.frame = plan.frame.value_or(SceneFrame::world);
    u.body = only;
    u.step = plan.step;
    u.length_unit = plan.length_unit;
    u.z_up = plan.gltf.z_up;
    u.mesh = plan.gltf.mesh;
    u.mesh_size = plan.gltf.mesh_size;
    // The k-th step of --rate or --dt falls on time code t0 * rate + k.
    if (plan.request.kind == SampleRequest::Kind::every) u.time_codes_per_second = plan.request.per_second;
    return u;
}

}  // namespace

int eval_usd(const EvalPlan& plan, const Scene& scene, std::optional<std::size_t> only, TimeWindow window,
             EvalTimes& times) {
    const UsdOptions options = usd_options(plan, only);
    const SampleRequest& r = plan.request;
    auto progress = progress_line(plan.progress, false, "building the USD stage", "");
    // The stage is built, every key counted and evaluated, before the file opens.
    const UsdStage stage =
        r.kind == SampleRequest::Kind::tolerance
            ? usd_stage_within(scene, window.t0, window.t1, r.tolerance,
                               static_cast<std::size_t>(std::clamp(plan.max_samples, 2.0, double(kMaxUsdKeys))), options,
                               progress.get())
            : usd_stage_at(scene, times.all(), options, progress.get());
    progress.reset();
    OutputFile output(plan.output, plan.inputs);
    write_usda(output.stream(), stage);
    output.commit();
    if (plan.verbose) {
        for (const UsdBody& body : stage.bodies)
            std::cerr << "scriptmotion: USD: prim " << body.prim << ": " << body.time_codes.size() << " keys\n";
    }
    return kExitOk;
}

}  // namespace scriptmotion::cli
