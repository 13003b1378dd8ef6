#pragma once
// Writers of sampled states (scriptmotion(1) COLUMNS). A writer takes a std::ostream& and formats
// into a large block buffer, so that output is streamed with no allocation per sample;
// numbers are shortest round trip (std::to_chars) unless a precision is asked for.

#include <scriptmotion/base/units.hpp>
#include <scriptmotion/output/columns.hpp>
#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/scene/scene_run.hpp>

#include <cstddef>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace scriptmotion {

class Scene;

/// A body of a scene as its output names and describes it (the JSON document's "bodies").
struct BodyInfo {
    std::string name;
    std::string parent;                 ///< the carrying body's name; empty: none
    std::string look_at_body;           ///< rotation.look_at's target body; empty: none
    std::optional<Vec3> look_at_point;  ///< rotation.look_at's point, world frame [L], in the spec's unit
};

/// The bodies of `scene`, in its order.
std::vector<BodyInfo> describe_bodies(const Scene& scene);

/// How to write samples.
struct WriterOptions {
    std::vector<Column> columns = default_columns();
    int precision = 0;        ///< significant digits; 0: shortest round trip
    bool body_frame = false;  ///< angular velocity and acceleration in the body frame
    /// Lengths (p, v, a, s, speed; not angles, q, omega, alpha, u or t) from the motion's unit
    /// to the unit asked for; the identity by default, which leaves the values untouched.
    LengthConversion lengths;
    /// Empty: one body's output. Else a scene's: every row starts with a `body` column holding
    /// bodies[i].name for write(state, i), and the JSON document lists the bodies. Names are
    /// those of the spec (1 to 64 of [A-Za-z0-9_.-]), so they need no quoting in CSV.
    std::vector<BodyInfo> bodies;
};

/// A SampleSink that formats into an ostream. finish() must be called after the last sample.
/// A writer for a scene's output (WriterOptions::bodies) writes the state's body with it
/// (std::invalid_argument for an index past the bodies); one body's ignores `body`.
class Writer : public SampleSink {
public:
    /// Writes whatever is still buffered and any trailer; call once, after the last sample.
    virtual void finish() = 0;
    /// Pushes buffered rows to the stream and flushes it (co-process mode).
    virtual void flush() = 0;
};

/// CSV (separator ',') or TSV ('\t'), one header line.
std::unique_ptr<Writer> make_delimited_writer(std::ostream& out, const WriterOptions& options, char separator);

/// NumPy .npy (version 1.0): a structured array of `rows` rows, one little-endian float64 field
/// per column, named as the columns; values as computed (no precision; -0 stays -0). A scene's
/// output starts with a field `body`, '<Un' (n the longest name's length). finish()
/// throws std::logic_error unless exactly `rows` states were written.
std::unique_ptr<Writer> make_npy_writer(std::ostream& out, const WriterOptions& options, std::size_t rows);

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
/// A scene's output starts every object with "body":"NAME".
std::unique_ptr<Writer> make_json_lines_writer(std::ostream& out, const WriterOptions& options);

/// One JSON document {"scriptmotion":1,"name":..,"t0":..,"t1":..,"samples":[..]}, a scene's with
/// "bodies":[{"name":..,"parent":NAME|null,"look_at":NAME|[x,y,z]|null},..] before "samples"
/// (the point in the output's length unit); the samples
/// being the objects of make_json_lines_writer, one per line. Lines after the first sample's
/// begin with the comma that separates it from the one before, so that every sample's line is
/// complete as soon as it is flushed (co-process mode); finish() closes the document.
std::unique_ptr<Writer> make_json_writer(std::ostream& out, const WriterOptions& options, const DocumentInfo& info);

}  // namespace scriptmotion
