#pragma once
// The raw spec: a plain mirror of the YAML document (scriptmotion-spec(5)), with
// no rule checked beyond types and shape. load_spec() fills it from YAML and records where
// each key path stands in the file; build_motion() (motion.hpp) checks every other rule.
// A Spec may also be filled in by code; key paths without a recorded location are then
// reported without line and column.

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/math.hpp>
#include <scriptmotion/base/units.hpp>
#include <scriptmotion/spec/source_map.hpp>

#include <array>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace scriptmotion {

/// How `through` forms place the curve parameter at the points: u_{i+1} = u_i + |dp|^alpha.
enum class Parameterization {
    uniform,      ///< alpha = 0
    chord,        ///< alpha = 1
    centripetal,  ///< alpha = 0.5 (default)
};

/// `path`: the space spline C(u).
struct PathSpec {
    enum class Form { bspline, through };
    Form form = Form::bspline;
    int degree = 3;                       ///< bspline: polynomial degree
    std::vector<Vec3> points;             ///< bspline: control points; through: points passed through
    std::vector<double> knots;            ///< bspline: empty means clamped with uniform interior knots
    bool closed = false;                  ///< periodic loop
    Parameterization parameterization = Parameterization::centripetal;  ///< through only
    bool operator==(const PathSpec&) const = default;  ///< equal in every field
};

/// `timing.fastest`: the limits whose fastest timing is solved for (scriptmotion-spec(5) TIMING).
/// An absent limit is not imposed; every given one must be positive and finite.
struct FastestSpec {
    double start = 0;                              ///< start time [T]
    std::optional<double> max_speed;               ///< |v| [L/T]
    std::optional<double> max_acceleration;        ///< |a|, tangential and centripetal [L/T^2]
    std::optional<double> max_jerk;                ///< |da/dt| [L/T^3]
    std::optional<std::array<double, 3>> axis_speed;         ///< |v_i| per world axis [L/T]
    std::optional<std::array<double, 3>> axis_acceleration;  ///< |a_i| per world axis [L/T^2]
    std::optional<double> max_angular_speed;         ///< |omega| [rad/T]
    std::optional<double> max_angular_acceleration;  ///< |alpha| [rad/T^2]
    double start_speed = 0;                        ///< ds/dt at the start [L/T]
    double end_speed = 0;                          ///< ds/dt at the end [L/T]
    bool operator==(const FastestSpec&) const = default;  ///< equal in every field
};

/// `timing`: the velocity spline V(v) -> (t, s).
struct TimingSpec {
    enum class Form { bspline, through, constant_speed, ease_in_out, fastest };
    Form form = Form::bspline;
    int degree = 3;                               ///< bspline: polynomial degree
    std::vector<std::array<double, 2>> points;    ///< bspline: (t, s) control points; through: (t, s) keys
    std::vector<double> knots;                    ///< bspline: empty means clamped uniform
    bool distance_fraction = false;               ///< `distance: fraction`: s in fractions of the path length
    std::optional<double> start_speed;            ///< through: ds/dt at the first key
    std::optional<double> end_speed;              ///< through: ds/dt at the last key
    double start = 0;                             ///< constant_speed / ease_in_out: start time [T]
    double duration = 0;                          ///< constant_speed / ease_in_out: duration [T]
    int repeat = 1;                               ///< number of back-to-back cycles
    FastestSpec fastest;                          ///< fastest: the limits
    bool operator==(const TimingSpec&) const = default;  ///< equal in every field
};

/// A key orientation, given either as a quaternion or as axis + angle.
struct OrientationSpec {
    std::optional<Quat> q;           ///< w, x, y, z (not necessarily normalised)
    std::optional<Vec3> axis;        ///< rotation axis (not necessarily normalised)
    std::optional<double> angle_deg; ///< rotation angle about axis [degrees]
    bool operator==(const OrientationSpec&) const = default;  ///< equal in every field
};

/// One entry of `rotation.through`.
struct RotationKeySpec {
    double t = 0;                 ///< key time [T]
    OrientationSpec orientation;
    bool operator==(const RotationKeySpec&) const = default;  ///< equal in every field
};

/// `rotation`: the orientation q(t).
struct RotationSpec {
    enum class Form { none, fixed, through, follow_path, look_at };
    Form form = Form::none;
    Quat fixed;                                  ///< fixed: w, x, y, z (not necessarily normalised)
    std::vector<RotationKeySpec> keys;           ///< through
    Vec3 start_angular_velocity;                 ///< through: world frame [rad/T]
    Vec3 end_angular_velocity;                   ///< through: world frame [rad/T]
    Vec3 forward{1, 0, 0};                       ///< follow_path: body axis along the tangent; look_at: aimed at the target
    Vec3 up{0, 0, 1};                            ///< follow_path, look_at: world up
    std::optional<Vec3> look_at_point;           ///< look_at: a fixed target in the world frame [L]
    std::string look_at_body;                    ///< look_at: the target body of a scene (when no point)
    std::optional<Vec3> body_up;                 ///< look_at: the body axis kept closest to up (default: see look_at_frame)
    bool operator==(const RotationSpec&) const = default;  ///< equal in every field
};

/// One entry of `keys`.
struct KeySpec {
    double t = 0;                              ///< key time [T]
    Vec3 p;                                    ///< key position [L]
    std::optional<OrientationSpec> orientation;
    bool operator==(const KeySpec&) const = default;  ///< equal in every field
};

/// A whole spec, version 1.
struct Spec {
    std::string name = "scripted_body";
    LengthUnit length_unit = LengthUnit::m;   ///< `units.length`: the unit of every length in the spec
    std::optional<PathSpec> path;              ///< path + timing form
    std::optional<TimingSpec> timing;
    std::vector<KeySpec> keys;                 ///< keys form (empty when path + timing is used)
    std::optional<Parameterization> keys_parameterization;  ///< keys form: `parameterization`
    std::optional<double> keys_start_speed;    ///< keys form: `start_speed` [L/T]
    std::optional<double> keys_end_speed;      ///< keys form: `end_speed` [L/T]
    RotationSpec rotation;
    SourceMap source;
};

/// One body of a scene: a single-body spec's motion (its name and unit are the scene's), and
/// the body that carries it. Its key paths are under "bodies.NAME" (motion.source.prefix).
struct BodySpec {
    std::string name;
    std::string parent;  ///< empty: the world; else its path, timing and rotation are in the parent's frame
    Spec motion;
};

/// A spec as a file holds it: one body (the single-body form, `bodies` absent) or a scene.
struct SceneSpec {
    std::string name = "scripted_body";
    LengthUnit length_unit = LengthUnit::m;
    bool scene = false;             ///< the file has `bodies`; else bodies holds the one body, named as the spec
    std::vector<BodySpec> bodies;   ///< in the file's order
    SourceMap source;               ///< the top level's key paths ("bodies.slider.parent", ...)
};

/// Parses a spec from YAML text. file_name is used in messages. Throws SpecError for every
/// syntax, type and shape problem (unknown or duplicate keys, wrong types, NaN, ...).
/// overrides (spec_override.hpp) are put into the document first, and checked as its own keys.
Spec parse_spec(const std::string& yaml_text, const std::string& file_name, const SpecOverrides& overrides = {});

/// Reads and parses a spec file (a file only: "-" is a file named "-"; the CLI reads standard
/// input through read_spec). Throws InputError if the file cannot be read, SpecError if it is
/// not a valid spec.
Spec load_spec(const std::string& path, const SpecOverrides& overrides = {});

/// Reads and parses a spec from a stream; name is used in messages (the CLI's "<stdin>").
/// Throws InputError if the stream cannot be read, SpecError if it is not a valid spec.
Spec read_spec(std::istream& in, const std::string& name, const SpecOverrides& overrides = {});

/// parse_spec, load_spec and read_spec for either form: a single-body spec gives
/// SceneSpec::scene false and its one body, named as the spec; parse_spec and its kin refuse a
/// scene with a SpecError that says to read it as one.
SceneSpec parse_scene(const std::string& yaml_text, const std::string& file_name, const SpecOverrides& overrides = {});
SceneSpec load_scene(const std::string& path, const SpecOverrides& overrides = {});
SceneSpec read_scene(std::istream& in, const std::string& name, const SpecOverrides& overrides = {});

}  // namespace scriptmotion
