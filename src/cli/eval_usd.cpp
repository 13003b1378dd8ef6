#include "eval_usd.hpp"

#include "eval_support.hpp"
#include "exit_codes.hpp"
#include "output_file.hpp"
#include "spec_input.hpp"

#include <scriptmotion/base/units.hpp>
#include <scriptmotion/output/usd.hpp>
#include <scriptmotion/sampling/scene_sampling.hpp>

#include <algorithm>
#include <iostream>

namespace scriptmotion::cli {
namespace {

// The options of USD output, the ones that do not apply refused.
UsdOptions usd_options(const EvalOptions& o, const Scene& scene) {
    if (!o.columns.empty() || o.precision != 0 || o.body_frame) {
        throw UsageError("--columns, --precision and --body-frame do not apply to --format usda");
    }
    if (o.interpolation != "cubic" || o.path_line) {
        throw UsageError("--interpolation and --path-line do not apply to --format usda (USD interpolates linearly)");
    }
    if (!o.times.empty()) throw UsageError("--format usda takes --dt, --rate, --samples, --at or --tolerance, not --times");
    if (o.tolerance && o.velocity == "step" && !o.step) {
        throw UsageError("--velocity step with --tolerance needs --step H (the keys have no common step)");
    }
    UsdOptions u;
    if (o.frame == "parent") u.frame = SceneFrame::parent;
    if (!o.body.empty()) u.body = body_argument(scene, o.body);
    else if (u.frame == SceneFrame::parent) {
        throw UsageError("--frame parent with --format usda needs --body: the stage already gives each carried body "
                         "in its parent's frame, as a child prim");
    }
    if (o.velocity == "step") {
        u.step = step_of(o);
        try {
            SceneSampler(scene, SceneFrame::world, u.step);  // the step checked against the scene's range
        } catch (const ArgumentError& e) {
            if (o.step) throw;
            throw UsageError(e.message([&](std::string_view) { return implicit_step_name(o); }));
        }
    }
    if (!o.length_unit.empty()) u.length_unit = *find_length_unit(o.length_unit);
    u.z_up = o.up == "z";
    u.mesh = !o.no_mesh;
    if (o.mesh_size) u.mesh_size = *o.mesh_size;
    // The k-th step of --rate or --dt falls on time code t0 * rate + k.
    if (o.rate) u.time_codes_per_second = *o.rate;
    if (o.dt) u.time_codes_per_second = 1 / *o.dt;
    return u;
}

}  // namespace

int eval_usd(const EvalOptions& o, const Scene& scene) {
    const UsdOptions options = usd_options(o, scene);
    const TimeWindow range = scene.time_range();
    const std::string_view what = scene.size() == 1 ? "the motion's" : "the scene's";
    const TimeCheck in_range = [&](double t, const std::string& name) {
        return time_in_range(range, what, t, outside_range(o), name);
    };
    const TimeWindow window = checked_window(range, what, o.from, o.to, outside_range(o));
    const std::size_t prims = options.body ? 1 : scene.size();
    // The stage is built, every key counted and evaluated, before the file opens.
    const UsdStage stage =
        o.tolerance ? usd_stage_within(scene, window.t0, window.t1, *o.tolerance,
                                       static_cast<std::size_t>(std::clamp(o.max_samples, 2.0, double(kMaxUsdKeys))),
                                       options)
                    : usd_stage_at(scene, sample_times(o, window, in_range, prims), options);
    OutputFile output(o.output, {{o.spec, "spec"}});
    write_usda(output.stream(), stage);
    output.commit();
    if (o.verbose) {
        for (const UsdBody& body : stage.bodies)
            std::cerr << "scriptmotion: USD: prim " << body.prim << ": " << body.time_codes.size() << " keys\n";
    }
    return kExitOk;
}

}  // namespace scriptmotion::cli
