#include "eval_scene_gltf.hpp"

#include "eval_support.hpp"
#include "exit_codes.hpp"
#include "spec_input.hpp"
#include "output_file.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/output/formats.hpp>
#include <scriptmotion/output/gltf_scene.hpp>

#include <algorithm>
#include <iostream>

namespace scriptmotion::cli {
namespace {

// --body and --frame: every body in the hierarchy, or one alone.
GltfSceneSelection selection(const EvalOptions& o, const Scene& scene) {
    GltfSceneSelection s;
    if (o.frame == "parent") s.frame = SceneFrame::parent;
    if (o.body.empty()) {
        if (s.frame == SceneFrame::parent) {
            throw UsageError("--frame parent with --format gltf or glb needs --body: the scene's asset already gives "
                             "each carried body in its parent's frame, as a child node");
        }
        return s;
    }
    s.body = body_argument(scene, o.body);
    return s;
}

// What --verbose prints, a line per body, and the warning for each body whose world error is
// over --tolerance (float32 resolution).
void report_scene_gltf(const EvalOptions& o, const Scene& scene, const GltfSceneKeys& keys) {
    for (const GltfSceneNode& node : keys.nodes) {
        const GltfReport& r = node.world;
        const std::string& name = scene.body(node.body).name;
        if (o.verbose) {
            std::string channels = node.channels == GltfChannels::world    ? "world motion"
                                   : node.channels == GltfChannels::parent ? "motion in its parent's frame"
                                                                           : "own motion";
            if (node.parent) channels += ", child of " + scene.body(keys.nodes[*node.parent].body).name;
            std::cerr << "scriptmotion: glTF: body " << name << " (" << channels << "): " << r.keys
                      << " keys" << (r.hold_key ? " and a hold key at t = 0" : "")
                      << "; largest world error found at 1/4, 1/2 and 3/4 of the key intervals: position "
                      << number_text(r.position_error);
            if (r.position_error > 0) std::cerr << " at t = " << number_text(r.position_error_time);
            std::cerr << ", rotation " << number_text(r.rotation_error) << " rad";
            if (r.rotation_error > 0) std::cerr << " at t = " << number_text(r.rotation_error_time);
            if (r.time_offset != 0) std::cerr << "; glTF times are t - (" << number_text(r.time_offset) << ")";
            std::cerr << '\n';
        }
        if (o.tolerance && (r.position_error > *o.tolerance || r.rotation_error > *o.tolerance)) {
            std::cerr << "scriptmotion: warning: body " << name << ": --tolerance " << number_text(*o.tolerance)
                      << " not reached (float32 resolution): the largest world error found is "
                      << number_text(r.position_error) << " in position, " << number_text(r.rotation_error)
                      << " rad in rotation\n";
        }
    }
}

}  // namespace

int eval_scene_gltf(const EvalOptions& o, const Scene& scene, TimeWindow window, const SampleTimes* times) {
    const std::string format = o.format.empty() ? std::string(output_format_of_path(o.output).name) : o.format;
    const GltfOptions options = gltf_options(o, format);
    const GltfSceneSelection chosen = selection(o, scene);
    // The keys are planned, with their values, before the file opens.
    const GltfSceneKeys keys =
        times ? gltf_scene_keys_at(scene, *times, options.interpolation, chosen)
              : gltf_scene_keys_within(scene, window.t0, window.t1, *o.tolerance, options.interpolation,
                                       static_cast<std::size_t>(std::clamp(o.max_samples, 2.0, double(kMaxGltfKeys))),
                                       chosen);
    DocumentInfo info;
    info.name = scene.name();
    info.t0 = window.t0;
    info.t1 = window.t1;
    OutputFile output(o.output, {{o.spec, "spec"}});
    write_gltf_scene(output.stream(), scene, keys, options, info);
    output.commit();
    report_scene_gltf(o, scene, keys);
    return kExitOk;
}

}  // namespace scriptmotion::cli
