#pragma once
// OpenUSD output (scriptmotion(1) "USD"): a stage of kinematic rigid bodies as plain data,
// built from a scene (a single-body spec is a scene of one body) and written as .usda text.
//
// Layout: a root Xform prim (UsdStage::root, the stage's defaultPrim) holding one Xform prim
// per body, a carried body a child of its parent's prim, as the glTF scene writer nests its
// nodes (output/gltf_scene.hpp): a child prim's xformOps are its own motion in its parent's
// frame, a look_at body is a child of the root prim with its world motion. Every body prim has
// xformOpOrder [translate, orient] with time samples, PhysicsRigidBodyAPI with
// physics:kinematicEnabled = true, and physics:velocity and physics:angularVelocity samples in
// the space of its xform (the parent prim's frame: the time derivative of its own xformOps).

#include <scriptmotion/base/math.hpp>
#include <scriptmotion/base/progress.hpp>
#include <scriptmotion/base/units.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/output/writers.hpp>
#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/scene/scene_sampling.hpp>
#include <scriptmotion/scene/scene.hpp>

#include <cstddef>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace scriptmotion {

/// One body prim: its name, its parent prim and its time samples (one per key, in time order).
struct UsdBody {
    std::string prim;                   ///< the prim's name (usd_prim_names)
    std::optional<std::size_t> parent;  ///< index into UsdStage::bodies, before this one; none: a child of the root prim
    std::string cube;                   ///< the name of its Cube child (with UsdStage::cube_size > 0)
    std::vector<double> time_codes;     ///< increasing: seconds times UsdStage::time_codes_per_second
    std::vector<Vec3> translate;        ///< xformOp:translate (double3) [stage units]
    /// xformOp:orient (quatd). Our (w, x, y, z) is USD's quatd order (real, i, j, k): the same
    /// four numbers in the same order (unlike glTF's x, y, z, w).
    std::vector<Quat> orient;
    std::vector<Vec3> velocity;          ///< physics:velocity (vector3f) [stage units / s]
    std::vector<Vec3> angular_velocity;  ///< physics:angularVelocity (vector3f) [deg / s]
};

/// A stage as plain data: its metadata and its body prims, a parent before its children.
struct UsdStage {
    std::string root = "World";         ///< the root Xform prim and defaultPrim
    std::string doc;                    ///< the layer's doc string
    double meters_per_unit = 1;         ///< metersPerUnit
    bool z_up = false;                  ///< upAxis "Z", else "Y"
    double time_codes_per_second = 60;  ///< timeCodesPerSecond and framesPerSecond
    double start_time_code = 0, end_time_code = 0;
    double cube_size = 0;               ///< > 0: a Cube child per body, scaled to edges size, size/2, size/4 [stage units]
    std::vector<UsdBody> bodies;
};

/// Writes `stage` as .usda text, deterministic, numbers in shortest round-trip form (velocities
/// as float32, the type the schema gives them), attributes in the order Sdf writes them.
void write_usda(std::ostream& out, const UsdStage& stage);

/// A prim name from a body name: every character other than an ASCII letter, digit or `_` (a
/// UTF-8 sequence counts as one) becomes `_`, and a name starting with a digit (or empty) gets a
/// leading `_`.
std::string usd_prim_name(std::string_view name);

/// The prim names of bodies `names` (usd_prim_name), unique in the stage: a name already taken
/// by an earlier body (or by `reserved`) gets the first free suffix _2, _3, ...
std::vector<std::string> usd_prim_names(std::span<const std::string> names, std::span<const std::string> reserved = {});

/// The most time samples a stage may hold, counted over every body: the stage is kept in memory
/// (about 120 bytes a key) before its first byte is written.
inline constexpr std::size_t kMaxUsdKeys = 2097152;

/// Throws ArgumentError, saying why, when a stage of `keys` keys in all is over kMaxUsdKeys.
void check_usd_key_count(std::size_t keys);

/// A writer of one body's states (as written: world states at their times, exact or step
/// velocities) as a stage of one body prim named after info.name, Y up, 60 time codes a
/// second, no Cube: the output format registry's usda entry. It keeps the keys until finish(),
/// which throws ArgumentError for fewer than two; write() past kMaxUsdKeys.
std::unique_ptr<Writer> make_usda_writer(std::ostream& out, const Motion& motion, const DocumentInfo& info);

/// How to build a stage from a scene.
struct UsdOptions {
    std::optional<std::size_t> body;        ///< one body alone, a child of the root prim; none: every body
    SceneFrame frame = SceneFrame::world;   ///< with `body`: its world state, or its state in its parent's frame
    std::optional<double> step;             ///< velocities are step velocities over [t, t + step] (Motion::step_state)
    std::optional<LengthUnit> length_unit;  ///< the stage's unit; none: the scene's
    bool z_up = false;
    bool mesh = true;
    double mesh_size = 0;                   ///< the Cube's longest edge [scene units]; 0: 5% of the bodies' world bounding-box diagonal
    double time_codes_per_second = 60;      ///< timeCodesPerSecond (eval: --rate, 1/--dt, else 60)
};

/// The stage with a key at each of `times` (increasing, within the scene's range) for every
/// prim. Throws ArgumentError for fewer than two times or past kMaxUsdKeys keys in all.
/// `progress`, when given, is told the times done.
UsdStage usd_stage_at(const Scene& scene, const SampleTimes& times, const UsdOptions& options,
                      Progress* progress = nullptr);

/// The stage whose keys in [t0, t1] are the fewest for which USD's interpolation (linear
/// translate, slerp orient) composed through the prim hierarchy stays within `tolerance` of
/// every body's exact world state (length units, radians), checked at 1/4, 1/2 and 3/4 of every
/// key interval: the key times of gltf_scene_keys_within with linear interpolation, each prim's
/// own, the values at those times evaluated again in double, then intervals bisected where
/// USD's own reading of orient (output/usd/usd_orient.hpp) strays from that slerp
/// (scriptmotion(1) USD). Throws ArgumentError past max_keys (at most kMaxUsdKeys) keys in all.
/// `progress`, when given, is told the planning (gltf_scene_keys_within's) and the prims done,
/// as two equal parts.
UsdStage usd_stage_within(const Scene& scene, double t0, double t1, double tolerance, std::size_t max_keys,
                          const UsdOptions& options, Progress* progress = nullptr);

}  // namespace scriptmotion
