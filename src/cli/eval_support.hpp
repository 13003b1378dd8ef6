#pragma once
// What eval does alike for one body and for a scene: the sample times, the --at list, the step
// of --velocity step, the --times input (co-process mode), and the checks of the writer's
// options. A time is taken into range by a TimeCheck, the motion's or the scene's.

#include "eval_command.hpp"
#include "output_file.hpp"

#include <scriptmotion/output/formats.hpp>
#include <scriptmotion/output/gltf.hpp>
#include <scriptmotion/output/writers.hpp>
#include <scriptmotion/sampling/sampling.hpp>

#include <cstddef>
#include <fstream>
#include <functional>
#include <istream>
#include <optional>
#include <string>

namespace scriptmotion::cli {

/// The time at which to evaluate t (time_in_range with the --outside mode); `name` names t in
/// the refusal ("at", "FILE:LINE:COL: t").
using TimeCheck = std::function<double(double t, const std::string& name)>;

/// --outside as the library's mode.
OutsideRange outside_range(const EvalOptions& options);

/// The times of --at, --samples, --dt or --rate over window. rows_per_time: how many rows
/// each time writes (1 for one body; a scene's bodies), which --max-samples counts.
SampleTimes sample_times(const EvalOptions& options, TimeWindow window, const TimeCheck& in_range,
                         std::size_t rows_per_time = 1);

/// The step H of --velocity step: --step, else --dt or 1/--rate; nullopt for --velocity exact.
/// The caller has checked that there is one.
std::optional<double> step_of(const EvalOptions& options);

/// The name of the step when it comes from the sampling option: "the step --dt" (for messages
/// that refuse it), or empty when --step gave it.
std::string implicit_step_name(const EvalOptions& options);

/// The glTF writer's options, checked: the text formats' options are refused with --format
/// gltf or glb (format_name).
GltfOptions gltf_options(const EvalOptions& options, const std::string& format_name);

/// The writer options of the text formats: columns, precision, body frame, lengths from unit.
WriterOptions text_writer_options(const EvalOptions& options, LengthUnit unit);

/// The format of --format, or of -o's extension; nullptr for an unknown --format.
const OutputFormat* chosen_format(const EvalOptions& options);
/// Its name as given (an unknown one too).
std::string chosen_format_name(const EvalOptions& options, const OutputFormat* format);

/// The checks of run_eval that come before the spec is read (exit status 2).
void check_sampling_options(const EvalOptions& options);
/// The checks after the window: glTF-only options with another format, --velocity step with glTF.
void check_format_options(const EvalOptions& options, bool gltf, const std::string& format_name);
/// The checks when the writer is made: an unknown format, --precision with a binary format,
/// a format that needs the row count without one (--times).
void check_writer_format(const EvalOptions& options, const OutputFormat* format, const std::string& format_name,
                         std::optional<std::size_t> rows);

/// The --times input, opened and checked before anything is written; "-" is standard input.
class TimesInput {
public:
    explicit TimesInput(const std::string& path);
    std::istream& stream() { return *in_; }
    /// "<stdin>" or the path, for messages.
    const std::string& name() const { return name_; }

private:
    std::ifstream file_;
    std::istream* in_;
    std::string name_;
};

/// Reads the times of `in` (one per line; blank lines skipped; CRLF and spaces allowed) and
/// calls answer(in_range(t)) for each in turn. A line that is not a number is a UsageError
/// FILE:LINE:COL. Throws IoFailure if reading fails.
void read_times(std::istream& in, const std::string& name, const TimeCheck& in_range,
                const std::function<void(double)>& answer);

/// Co-process mode: read_times, each answer written by `answer` to writer and flushed (when the
/// format streams), the header flushed before the first line is read.
void answer_times(TimesInput& input, const TimeCheck& in_range, const OutputFormat& format, Writer& writer,
                  OutputFile& out, const std::function<void(double)>& answer);

}  // namespace scriptmotion::cli
