#include "output/usd/usd_keys.hpp"

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/number_format.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numbers>

namespace scriptmotion::usd {
namespace {

Vec3 converted(const LengthConversion& to_stage, const Vec3& v) { return {to_stage(v.x), to_stage(v.y), to_stage(v.z)}; }

// The schema's velocities are float3: a component beyond float32 is refused, not written as inf.
Vec3 single(const Vec3& v, const char* what, double t) {
    for (double c : {v.x, v.y, v.z}) {
        if (!(std::fabs(c) <= FLT_MAX)) {
            throw ArgumentError({std::string("USD stores ") + what + " as float32, which holds at most 3.4e38: at t = " +
                                 number_text(t) + " it exceeds that; choose larger length units"});
        }
    }
    return v;
}

}  // namespace

void append_key(UsdBody& body, double time_codes_per_second, const LengthConversion& to_stage, double t,
                const State& state) {
    Quat q = state.orientation;
    if (!body.orient.empty()) {
        const Quat& p = body.orient.back();
        if (p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z < 0) q = -q;
    } else if (q.w < 0) {
        q = -q;
    }
    // The k-th step of a rate lands within rounding of k: write k, as a reader steps frames.
    double code = t * time_codes_per_second;
    const double whole = std::nearbyint(code);
    if (std::fabs(code - whole) <= 1e-9 * std::max(1.0, std::fabs(whole))) code = whole;
    body.time_codes.push_back(code);
    body.translate.push_back(converted(to_stage, state.position));
    body.orient.push_back(q);
    body.velocity.push_back(single(converted(to_stage, state.velocity), "physics:velocity", t));
    body.angular_velocity.push_back(single(state.angular_velocity * (180 / std::numbers::pi), "physics:angularVelocity", t));
}

UsdStage stage_metadata(LengthUnit unit, bool z_up, double time_codes_per_second) {
    if (!(time_codes_per_second > 0) || !std::isfinite(time_codes_per_second)) {
        throw ArgumentError({"timeCodesPerSecond must be a positive number"});
    }
    UsdStage stage;
    stage.doc = "scriptmotion: kinematic rigid bodies, one Xform prim per body (scriptmotion(1) USD)";
    stage.meters_per_unit = LengthConversion(unit, LengthUnit::m)(1.0);
    stage.z_up = z_up;
    stage.time_codes_per_second = time_codes_per_second;
    return stage;
}

void set_time_range(UsdStage& stage) {
    double t0 = INFINITY, t1 = -INFINITY;
    for (const UsdBody& b : stage.bodies) {
        if (b.time_codes.size() < 2) throw ArgumentError({"a USD stage needs at least two sample times"});
        t0 = std::min(t0, b.time_codes.front());
        t1 = std::max(t1, b.time_codes.back());
    }
    stage.start_time_code = t0;
    stage.end_time_code = t1;
}

}  // namespace scriptmotion::usd
