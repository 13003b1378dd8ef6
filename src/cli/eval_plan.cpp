#include "eval_plan.hpp"

#include "exit_codes.hpp"
#include "spec_input.hpp"

#include <scriptmotion/base/text_quote.hpp>

#include <algorithm>

namespace scriptmotion::cli {
namespace {

std::vector<double> parse_time_list(const std::string& list) {
    std::vector<double> times;
    std::size_t begin = 0;
    while (begin <= list.size()) {
        const std::size_t end = std::min(list.find(',', begin), list.size());
        const std::string item = list.substr(begin, end - begin);
        const auto t = parse_time(item);
        if (!t) {
            throw UsageError("--at item " + std::to_string(times.size() + 1) + ": " + quote_text(item) + " is not a number");
        }
        times.push_back(*t);
        begin = end + 1;
    }
    return times;
}

SampleRequest sample_request(const EvalOptions& o) {
    if (!o.dt && !o.rate && !o.samples && o.at.empty() && o.times.empty() && !o.tolerance) {
        throw UsageError("give one of --dt, --rate, --samples, --at, --times");
    }
    if (o.times == "-" && o.spec == "-") throw UsageError("SPEC and --times cannot both be standard input");
    SampleRequest r;  // CLI11 lets only one of them through (setup_eval)
    if (!o.at.empty()) {
        r.kind = SampleRequest::Kind::at;
        r.at = parse_time_list(o.at);
    } else if (o.samples) {
        r.kind = SampleRequest::Kind::samples;
        r.samples = *o.samples;
    } else if (o.dt || o.rate) {
        r.kind = SampleRequest::Kind::every;
        r.dt = o.dt ? *o.dt : 1 / *o.rate;  // positive and finite (option_checks.hpp)
        r.per_second = o.rate ? *o.rate : 1 / *o.dt;
        r.every_option = o.dt ? "--dt" : "--rate";
    } else if (!o.times.empty()) {
        r.kind = SampleRequest::Kind::times;
        r.times = o.times;
    } else {
        r.kind = SampleRequest::Kind::tolerance;
        r.tolerance = *o.tolerance;
    }
    return r;
}

// --velocity step's H: --step, else the sampling step (velocity_step).
void plan_step(const EvalOptions& o, EvalPlan& plan) {
    const Velocities velocities = o.velocity == "step" ? Velocities::step : Velocities::exact;
    const bool every = plan.request.kind == SampleRequest::Kind::every;
    if (velocities == Velocities::step && !o.step && !every) {
        if (o.tolerance) return;  // glTF refuses step velocities (check_format)
        throw UsageError("--velocity step needs --step H with --samples, --at and --times "
                         "(there is no sampling step to take H from)");
    }
    plan.step = velocity_step(velocities, o.step, every ? std::optional(plan.request.dt) : std::nullopt);
    if (plan.step && !o.step) plan.implicit_step_name = o.dt ? "the step --dt" : "the step 1/--rate";
}

// --format usda: the glTF options but --interpolation and --path-line (USD interpolates
// linearly), --length-unit (the stage's metersPerUnit), step velocities.
void check_usd_format(const EvalOptions& o) {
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
}

// The format's own checks: options of the other kind of format, a binary format's precision, a
// format that needs the row count before the first row (not --times).
void check_format(const EvalOptions& o, const EvalPlan& plan, const std::string& name) {
    if (plan.format != nullptr && plan.usd()) return check_usd_format(o);
    const bool gltf = plan.format != nullptr && plan.format->keyframes;  // an unknown format is not glTF
    if (!gltf && (o.tolerance || o.mesh_size || o.no_mesh || o.path_line || o.interpolation != "cubic" || o.up != "y")) {
        throw UsageError("--tolerance, --interpolation, --mesh-size, --no-mesh, --path-line and --up apply to "
                         "--format gltf and glb only");
    }
    if (gltf && o.velocity == "step") {
        throw UsageError("--velocity step does not apply to --format " + name +
                         " (its tangents are the exact derivatives)");
    }
    if (gltf) {
        if (!o.columns.empty() || o.precision != 0 || o.body_frame) {
            throw UsageError("--columns, --precision and --body-frame do not apply to --format " + name);
        }
        if (!o.length_unit.empty()) {
            throw UsageError("--length-unit does not apply to --format " + name + " (glTF is always in metres)");
        }
        return;
    }
    if (plan.format == nullptr) {
        throw UsageError("--format: unknown format " + quote_text(o.format) + " (expected " +
                         output_format_names(", ", " or ") + ")");
    }
    if (plan.format->binary && o.precision != 0) {
        throw UsageError("--precision does not apply to --format " + name + " (it stores the doubles themselves)");
    }
    if (plan.format->needs_rows && plan.request.kind == SampleRequest::Kind::times) {
        throw UsageError("--format " + name + " needs the number of rows before the first, so not --times: "
                         "give --dt, --rate, --samples or --at, or write csv, tsv or jsonl");
    }
}

}  // namespace

EvalPlan plan_eval(const EvalOptions& o) {
    EvalPlan plan;
    plan.spec = o.spec;
    plan.output = o.output;
    plan.inputs = {{o.spec, "spec"}};
    if (!o.times.empty()) plan.inputs.push_back({o.times, "--times file"});
    plan.overrides = o.overrides;
    plan.request = sample_request(o);
    plan_step(o, plan);
    plan.from = o.from;
    plan.to = o.to;
    plan.outside = o.outside == "clamp" ? OutsideRange::clamp : OutsideRange::error;
    if (!o.frame.empty()) plan.frame = o.frame == "parent" ? SceneFrame::parent : SceneFrame::world;
    if (!o.body.empty()) plan.body = o.body;
    plan.max_samples = o.max_samples;
    plan.verbose = o.verbose;
    plan.progress = o.progress;

    if (!o.columns.empty()) plan.text.columns = parse_columns(o.columns);
    plan.text.precision = o.precision;
    plan.text.body_frame = o.body_frame;
    if (!o.length_unit.empty()) plan.length_unit = *find_length_unit(o.length_unit);

    plan.format = o.format.empty() ? &output_format_of_path(o.output) : find_output_format(o.format);
    const std::string name = o.format.empty() ? std::string(plan.format->name) : o.format;
    check_format(o, plan, name);
    plan.gltf.binary = plan.format == find_output_format("glb");
    plan.gltf.interpolation = o.interpolation == "linear" ? GltfInterpolation::linear : GltfInterpolation::cubic;
    plan.gltf.mesh = !o.no_mesh;
    if (o.mesh_size) plan.gltf.mesh_size = *o.mesh_size;
    plan.gltf.path_line = o.path_line;
    plan.gltf.z_up = o.up == "z";
    return plan;
}

}  // namespace scriptmotion::cli
