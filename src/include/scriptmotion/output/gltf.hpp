#pragma once
// glTF 2.0 and GLB output (scriptmotion(1) "glTF options"): one animated node carrying a box,
// its keys at given times or chosen for a tolerance.

#include <scriptmotion/output/writers.hpp>

#include <array>
#include <cstddef>
#include <iosfwd>
#include <memory>
#include <vector>

namespace scriptmotion {

/// How a glTF animation sampler interpolates between keys.
enum class GltfInterpolation { cubic, linear };

/// How to write a glTF 2.0 asset (scriptmotion(1) "glTF options").
struct GltfOptions {
    bool binary = false;      ///< GLB container; else one .gltf with its buffer as a base64 data URI
    GltfInterpolation interpolation = GltfInterpolation::cubic;
    bool mesh = true;         ///< a box on the animated node
    double mesh_size = 0;     ///< the box's edges along body x, y, z are size, size/2, size/4 [L]; 0: 5% of the path's bounding-box diagonal
    bool path_line = false;   ///< the whole path as a LINE_STRIP mesh on a node of its own
    bool z_up = false;        ///< a parent node turning the spec's Z-up world into glTF's Y-up
};

/// What the key planner measured: the largest differences between the exact motion and the
/// viewer's curve, checked at 1/4, 1/2 and 3/4 of every key interval.
struct GltfReport {
    std::size_t keys = 0;            ///< the keys at motion states (GltfKeys::keys), the hold key not counted
    bool hold_key = false;           ///< the file starts with a hold key at t = 0: the first key is after 0 (its pose, zero tangents)
    double position_error = 0;       ///< max |r - viewer| [L]
    double position_error_time = 0;  ///< where [T]
    double rotation_error = 0;       ///< max angle between q and the viewer's rotation [rad]
    double rotation_error_time = 0;  ///< where [T]
    double time_offset = 0;          ///< subtracted from every time (the first one when it is negative, else 0) [T]
};

/// One key as the file stores it: a float32 time, the value and its time derivative (the
/// CUBICSPLINE tangent), in float32.
struct GltfKey {
    double time = 0;                          ///< the float32 time, widened: motion time less GltfReport::time_offset [T]
    std::array<float, 3> translation{};       ///< r(t) [L]
    std::array<float, 3> translation_rate{};  ///< v(t) [L/T]
    std::array<float, 4> rotation{};          ///< q(t), x y z w as in glTF, its sign chosen to follow the motion
    std::array<float, 4> rotation_rate{};     ///< dq/dt = (omega, 0) q / 2, x y z w [1/T]
};

/// The keys of one animation, in time order, and what was measured between them.
struct GltfKeys {
    std::vector<GltfKey> keys;
    GltfReport report;
};

/// A writer of one glTF asset; it keeps the keys until finish().
class GltfWriter : public Writer {
public:
    /// What finish() measured.
    virtual const GltfReport& report() const = 0;
};

/// The most keys a glTF file may have: the writer keeps every key in memory, about 520 bytes
/// a key for .gltf and 290 for .glb, so 2^21 keys stay near 1 GB and a few seconds.
inline constexpr std::size_t kMaxGltfKeys = 2097152;

/// Throws ArgumentError, saying why, when a glTF file of `keys` keys is over kMaxGltfKeys.
void check_gltf_key_count(std::size_t keys);

/// glTF 2.0: one scene, a node named after the spec carrying a box, one animation
/// with a translation and a rotation channel. Keys are at the written states' times rounded to
/// float32 (glTF stores float32 seconds), where the motion is evaluated again; CUBICSPLINE
/// tangents are the exact v and dq/dt per second (the viewer multiplies them by the key
/// interval). When the first key is after t = 0 (a motion or window starting later), the
/// animation starts with a hold key at 0: the first pose with zero tangents, so that every viewer
/// holds the node still until the first key (GltfReport::hold_key; write_gltf does the same).
/// write() throws ArgumentError when a time is not after the one before in
/// float32 or past kMaxGltfKeys times, finish() when there are fewer than two keys.
std::unique_ptr<GltfWriter> make_gltf_writer(std::ostream& out, const Motion& motion, const GltfOptions& options,
                                             const DocumentInfo& info);

/// The keys in [t0, t1] for which the viewer's curve stays within `tolerance` of the motion
/// (length units for position, radians for rotation): the ends and every breakpoint of the
/// motion, rounded to float32, then each interval bisected until its errors at 1/4, 1/2 and 3/4
/// are within tolerance (or within float32 resolution, or the interval cannot be split in
/// float32). The keys come with their values, ready for write_gltf. Throws ArgumentError
/// if more than max_keys keys would be needed: at once when the breakpoints of the cycles in the
/// window are more (their count in one cycle times the cycles).
GltfKeys gltf_keys_within(const Motion& motion, double t0, double t1, double tolerance,
                          GltfInterpolation interpolation, std::size_t max_keys);

/// Writes the glTF asset of `keys` (make_gltf_writer's, for keys chosen elsewhere), assembled
/// before its first byte is written. Throws ArgumentError when there are fewer than two
/// keys, a value exceeds float32, or a GLB file would exceed 4 GiB.
void write_gltf(std::ostream& out, const Motion& motion, const GltfKeys& keys, const GltfOptions& options,
                const DocumentInfo& info);

}  // namespace scriptmotion
