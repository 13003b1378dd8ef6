#pragma once
// Writers of sampled states (cli.md "Columns"). A writer takes a std::ostream& and formats
// into a large block buffer, so that output is streamed with no allocation per sample;
// numbers are shortest round trip (std::to_chars) unless a precision is asked for.

#include <scriptmotion/output/columns.hpp>
#include <scriptmotion/sampling/sampling.hpp>

#include <cstddef>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace scriptmotion {

/// How to write samples.
struct WriterOptions {
    std::vector<Column> columns = default_columns();
    int precision = 0;        ///< significant digits; 0: shortest round trip
    bool body_frame = false;  ///< angular velocity and acceleration in the body frame
};

/// A SampleSink that formats into an ostream. finish() must be called after the last sample.
class Writer : public SampleSink {
public:
    /// Writes whatever is still buffered and any trailer; call once, after the last sample.
    virtual void finish() = 0;
    /// Pushes buffered rows to the stream and flushes it (co-process mode).
    virtual void flush() = 0;
};

/// CSV (separator ',') or TSV ('\t'), one header line.
std::unique_ptr<Writer> make_delimited_writer(std::ostream& out, const WriterOptions& options, char separator);

/// What a JSON document says about its samples besides the samples themselves.
struct DocumentInfo {
    std::string name = "scripted_body";  ///< the spec's `name`
    double t0 = 0;                       ///< start of the sampled window [T]
    double t1 = 0;                       ///< end of the sampled window [T]
};

/// JSON Lines: one object per sample and line, {"t":..,"p":[x,y,z],"v":..,"a":..,"q":[w,x,y,z],
/// "w":..,"alpha":..}. Keys follow the order of options.columns; a group whose components are all
/// chosen is one array (components always in x, y, z / w, x, y, z order) placed where its first
/// component is listed; a component chosen without the rest of its group is a number under its
/// column name ("px"). "s", "u", "speed" are numbers. A value that is not finite is written null.
std::unique_ptr<Writer> make_json_lines_writer(std::ostream& out, const WriterOptions& options);

/// One JSON document {"scriptmotion":1,"name":..,"t0":..,"t1":..,"samples":[..]}, the samples
/// being the objects of make_json_lines_writer, one per line. Lines after the first sample's
/// begin with the comma that separates it from the one before, so that every sample's line is
/// complete as soon as it is flushed (co-process mode); finish() closes the document.
std::unique_ptr<Writer> make_json_writer(std::ostream& out, const WriterOptions& options, const DocumentInfo& info);

/// How a glTF animation sampler interpolates between keys.
enum class GltfInterpolation { cubic, linear };

/// How to write a glTF 2.0 asset (cli.md "glTF").
struct GltfOptions {
    bool binary = false;      ///< GLB container; else one .gltf with its buffer as a base64 data URI
    GltfInterpolation interpolation = GltfInterpolation::cubic;
    bool mesh = true;         ///< a box on the animated node
    double mesh_size = 0;     ///< the box's edges along body x, y, z are size, size/2, size/4 [L]; 0: 5% of the path's bounding-box diagonal
    bool path_line = false;   ///< the whole path as a LINE_STRIP mesh on a node of its own
    bool z_up = false;        ///< a parent node turning the spec's Z-up world into glTF's Y-up
};

/// What a glTF writer measured: the largest differences between the exact motion and the
/// viewer's curve, checked at 1/4, 1/2 and 3/4 of every key interval.
struct GltfReport {
    std::size_t keys = 0;
    double position_error = 0;       ///< max |r - viewer| [L]
    double position_error_time = 0;  ///< where [T]
    double rotation_error = 0;       ///< max angle between q and the viewer's rotation [rad]
    double rotation_error_time = 0;  ///< where [T]
    double time_offset = 0;          ///< subtracted from every time (the first one when it is negative, else 0) [T]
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

/// Throws std::invalid_argument, saying why, when a glTF file of `keys` keys is over kMaxGltfKeys.
void check_gltf_key_count(std::size_t keys);

/// glTF 2.0 (cli.md "glTF"): one scene, a node named after the spec carrying a box, one animation
/// with a translation and a rotation channel. Keys are at the written states' times rounded to
/// float32 (glTF stores float32 seconds), where the motion is evaluated again; CUBICSPLINE
/// tangents are the exact v and dq/dt per second (the viewer multiplies them by the key
/// interval). write() throws std::invalid_argument when a time is not after the one before in
/// float32 or past kMaxGltfKeys times, finish() when there are fewer than two keys.
std::unique_ptr<GltfWriter> make_gltf_writer(std::ostream& out, const Motion& motion, const GltfOptions& options,
                                             const DocumentInfo& info);

/// Key times in [t0, t1] for which the viewer's curve stays within `tolerance` of the motion
/// (length units for position, radians for rotation): the ends and every breakpoint of the
/// motion, rounded to float32, then each interval bisected until its errors at 1/4, 1/2 and 3/4
/// are within tolerance (or within float32 resolution, or the interval cannot be split in
/// float32). Throws std::invalid_argument if more than max_keys keys would be needed: at once
/// when the breakpoints of the cycles in the window are more (their count in one cycle times
/// the cycles).
std::vector<double> gltf_tolerance_times(const Motion& motion, double t0, double t1, double tolerance,
                                         GltfInterpolation interpolation, std::size_t max_keys);

}  // namespace scriptmotion
