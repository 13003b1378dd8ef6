#include "rotation/rotation_builder.hpp"

#include "spec/numeric_range.hpp"

#include <scriptmotion/base/number_format.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace scriptmotion {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

// A direction given by the user: finite and not zero, whatever its size.
bool has_direction(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && !(v == Vec3{});
}

std::string vector_text(const Vec3& v) {
    std::string out = "[";  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "[" + std::string
    out += number_text(v.x) + ", ";
    out += number_text(v.y) + ", ";
    out += number_text(v.z) + "]";
    return out;
}

// A quaternion given by the user, normalised: any but zero is a rotation, whatever its size.
// It is first scaled by a power of two (exactly) to its largest component, so that |q|^2
// neither overflows nor underflows; elsewhere the bits are those of q / |q|.
Quat unit_quaternion(const Quat& q, const std::string& key, const SourceMap& source) {
    const double largest = std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)});
    if (largest == 0) source.fail(key, "the zero quaternion is not a rotation");
    const int e = std::ilogb(largest);
    const Quat scaled{std::scalbn(q.w, -e), std::scalbn(q.x, -e), std::scalbn(q.y, -e), std::scalbn(q.z, -e)};
    return scaled * (1 / norm(scaled));
}

// A key orientation as a unit quaternion: q normalised, or axis + angle (scriptmotion-spec(5) ROTATION).
Quat key_orientation(const OrientationSpec& o, const std::string& key, const SourceMap& source) {
    if (o.q) return unit_quaternion(*o.q, key + ".q", source);
    const Vec3 axis = o.axis.value_or(Vec3{});
    if (!has_direction(axis)) source.fail(key + ".axis", "the axis " + vector_text(axis) + " has no direction");
    const double half = o.angle_deg.value_or(0) * kDegree / 2;
    const Vec3 v = direction(axis) * std::sin(half);
    return normalized({std::cos(half), v.x, v.y, v.z});
}

struct Key {
    double t = 0;
    Quat q;
    std::string path;  // "rotation.through[2]" or "keys[2]"
};

QuaternionSpline through(const std::vector<Key>& keys, const std::string& list_key, const Vec3& start_velocity,
                         const Vec3& end_velocity, const Timing& timing, const SourceMap& source,
                         std::vector<Diagnostic>& warnings) {
    if (keys.size() < 2) {
        source.fail(list_key, "expected at least 2 keys, found " + std::to_string(keys.size()));
    }
    for (std::size_t i = 1; i < keys.size(); ++i) {
        if (!(keys[i].t > keys[i - 1].t)) {
            source.fail(keys[i].path + ".t", "t = " + number_text(keys[i].t) + " must be greater than the previous key's t = " +
                                                 number_text(keys[i - 1].t) + " (key times must increase strictly)");
        }
    }
    if (!(keys.front().t <= timing.begin())) {
        source.fail(keys.front().path + ".t", "the first key is at t = " + number_text(keys.front().t) +
                                                  ", after the motion starts at t = " + number_text(timing.begin()) +
                                                  ": the keys must cover the motion's time range");
    }
    if (!(keys.back().t >= timing.end())) {
        source.fail(keys.back().path + ".t", "the last key is at t = " + number_text(keys.back().t) +
                                                 ", before the motion ends at t = " + number_text(timing.end()) +
                                                 ": the keys must cover the motion's time range");
    }
    for (std::size_t i = 1; i < keys.size(); ++i) {
        // The spline's basis derivatives go as 1/h^3 of the key spacing h (NUMERIC RANGE).
        const double h = keys[i].t - keys[i - 1].t;
        const std::string apart = "this key is " + magnitude_text(h) + " time units after the one before";
        if (!(h <= kLongestTime)) {
            source.fail(keys[i].path + ".t", apart + ", above the 1e60 that the rotation's computations hold in a "
                                                     "double (they take 1/h^3 of the spacing h); choose larger time units");
        }
        if (h < kShortestTime) {
            source.fail(keys[i].path + ".t", "this key is only " + magnitude_text(h) +
                                                 " time units after the one before, below the 1e-60 that the rotation's "
                                                 "computations hold in a double (they take 1/h^3 of the spacing h); "
                                                 "choose smaller time units");
        }
    }
    for (const auto& [velocity, name] : {std::pair{start_velocity, "start_angular_velocity"}, {end_velocity, "end_angular_velocity"}}) {
        for (const double w : {velocity.x, velocity.y, velocity.z}) {
            if (!(std::abs(w) <= kLargestAngularVelocity)) {
                source.fail("rotation." + std::string(name),
                            "the angular velocity " + vector_text(velocity) +
                                " is above the 1e70 rad per time unit that the rotation's computations hold in a "
                                "double (its square enters the angular acceleration, which must stay below 1e150); "
                                "choose smaller time units");
            }
        }
    }
    std::vector<double> times;
    std::vector<Quat> orientations;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        times.push_back(keys[i].t);
        orientations.push_back(keys[i].q);
        if (i == 0) continue;
        const double step = rotation_angle(keys[i - 1].q, keys[i].q);  // the short way round
        if (step > 170 * kDegree) {
            warnings.push_back(source.diagnose(
                Severity::warning, keys[i].path,
                "this key is " + number_text(step / kDegree) +
                    " degrees from the one before: above 170 degrees the short way round is ill-determined (it "
                    "flips under a tiny change of either key); add a key in between"));
        }
    }
    const RotationFit fit = fit_rotation_keys(times, orientations, start_velocity, end_velocity);
    if (!fit.converged) {
        char residual[kMaxNumberChars];  // two digits: the exact figure depends on the platform's libm
        const std::string limit =
            fit.work_limit ? " before its work limit of " + number_text(kMaxKeyIterations) + " key iterations" : "";
        const std::string closest = std::isfinite(fit.residual)
                                        ? "the solver came no closer than " +
                                              std::string(residual, write_number(residual, fit.residual, 2)) + " rad to them"
                                        : "the solver diverged";
        source.fail(list_key, "found no C2 rotation through these keys (" + closest + limit +
                                  "): space the keys more evenly in time, or add keys where "
                                  "consecutive keys are far apart");
    }
    return fit.spline;
}

// The forward and up of follow_path or look_at, checked.
void check_aim_axes(const RotationSpec& rotation, const std::string& key, const SourceMap& source) {
    if (!has_direction(rotation.forward)) source.fail(key + ".forward", "the forward axis " + vector_text(rotation.forward) + " has no direction");
    if (!has_direction(rotation.up)) source.fail(key + ".up", "the up direction " + vector_text(rotation.up) + " has no direction");
    const double sine = norm(cross(direction(rotation.forward), direction(rotation.up)));
    if (!(sine > std::sin(1e-6))) {
        source.fail(key + ".forward", "the forward axis " + vector_text(rotation.forward) + " is parallel to up " +
                                          vector_text(rotation.up) + ": the body's own up axis is then undefined");
    }
}

}  // namespace

// The body's up axis: body_up, else up (as follow_path); where forward is parallel to up (a
// camera looking down its -z with world z up), the camera's +y, or +z when forward is along y.
LookAtFrame look_at_frame(const RotationSpec& rotation, const SourceMap& source) {
    const std::string key = "rotation.look_at";
    if (!has_direction(rotation.forward)) source.fail(key + ".forward", "the forward axis " + vector_text(rotation.forward) + " has no direction");
    if (!has_direction(rotation.up)) source.fail(key + ".up", "the up direction " + vector_text(rotation.up) + " has no direction");
    const Vec3 f = direction(rotation.forward);
    const auto parallel = [&](const Vec3& axis) { return !(norm(cross(f, direction(axis))) > std::sin(1e-6)); };
    Vec3 body_up = rotation.up;
    if (rotation.body_up) {
        if (!has_direction(*rotation.body_up)) source.fail(key + ".body_up", "the body's up axis " + vector_text(*rotation.body_up) + " has no direction");
        if (parallel(*rotation.body_up)) {
            source.fail(key + ".body_up", "the body's up axis " + vector_text(*rotation.body_up) +
                                              " is parallel to forward " + vector_text(rotation.forward));
        }
        body_up = *rotation.body_up;
    } else if (parallel(body_up)) {
        body_up = parallel({0, 1, 0}) ? Vec3{0, 0, 1} : Vec3{0, 1, 0};
    }
    return LookAtFrame(rotation.forward, rotation.up, body_up);
}

Rotation build_rotation(const Spec& spec, const ArcLength& arc_length, const Timing& timing, bool closed_path,
                        std::vector<Diagnostic>& warnings) {
    const SourceMap& source = spec.source;
    const RotationSpec& rotation = spec.rotation;
    // Orientations on the keys of the `keys` form are rotation.through at the key times.
    if (!spec.keys.empty() && spec.keys.front().orientation && rotation.form == RotationSpec::Form::none) {
        std::vector<Key> keys;
        for (std::size_t i = 0; i < spec.keys.size(); ++i) {
            const std::string path = "keys[" + std::to_string(i) + "]";
            if (!spec.keys[i].orientation) source.fail(path, "missing key 'q' (or 'axis' + 'angle_deg'): keys[0] has one");
            keys.push_back({spec.keys[i].t, key_orientation(*spec.keys[i].orientation, path, source), path});
        }
        return Rotation(through(keys, "keys", {}, {}, timing, source, warnings));
    }
    switch (rotation.form) {
        case RotationSpec::Form::none:
            return Rotation();
        case RotationSpec::Form::fixed:
            return Rotation(FixedRotation{unit_quaternion(rotation.fixed, "rotation.fixed", source)});
        case RotationSpec::Form::through: {
            std::vector<Key> keys;
            for (std::size_t i = 0; i < rotation.keys.size(); ++i) {
                const std::string path = "rotation.through[" + std::to_string(i) + "]";
                keys.push_back({rotation.keys[i].t, key_orientation(rotation.keys[i].orientation, path, source), path});
            }
            return Rotation(through(keys, "rotation.through", rotation.start_angular_velocity,
                                    rotation.end_angular_velocity, timing, source, warnings));
        }
        case RotationSpec::Form::follow_path: {
            check_aim_axes(rotation, "rotation.follow_path", source);
            const FollowPathFrame frame(rotation.forward, rotation.up);
            check_follow_path(frame, arc_length, timing, closed_path, source, warnings);
            return Rotation(frame);
        }
        case RotationSpec::Form::look_at: {
            if (!rotation.look_at_body.empty()) {
                source.fail("rotation.look_at.body", "a body to look at needs a scene: this spec has no 'bodies' "
                                                     "(give a 'point', or write the bodies under 'bodies')");
            }
            // build_motion checks the aim over the time range, which needs the whole motion.
            return Rotation(LookAtPoint{look_at_frame(rotation, source), *rotation.look_at_point});
        }
    }
    return Rotation();
}

}  // namespace scriptmotion
