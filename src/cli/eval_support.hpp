#pragma once
// What eval does around its sampling loop: the sample times of the plan's request, the --times
// input (co-process mode), the checks of frame and step. A time is taken into range by a
// TimeCheck (time_in_range over the scene's range, with --outside's mode).

#include "eval_plan.hpp"
#include "output_file.hpp"

#include <scriptmotion/output/formats.hpp>
#include <scriptmotion/output/writers.hpp>
#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/scene/scene.hpp>

#include <cstddef>
#include <fstream>
#include <functional>
#include <istream>
#include <memory>
#include <optional>
#include <string>

namespace scriptmotion::cli {

/// The time at which to evaluate t (time_in_range with the --outside mode); `name` names t in
/// the refusal ("at", "FILE:LINE:COL: t").
using TimeCheck = std::function<double(double t, const std::string& name)>;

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

/// The times of the plan's request over the window, resolved once, before anything is written:
/// the --times input opened (answered as it is read), or the times of --at, --samples, --dt or
/// --rate, counted against --max-samples; none for --tolerance (the key planners choose theirs).
class EvalTimes {
public:
    /// rows_per_time: the rows each time writes (EvalPlan::rows_per_time), which --max-samples counts.
    EvalTimes(const EvalPlan& plan, TimeWindow window, TimeCheck in_range, std::size_t rows_per_time);
    /// The --times input, or null.
    TimesInput* input() { return input_.get(); }
    /// Every time: the --times input read to its end (for a file written whole), else the times.
    SampleTimes all();
    const TimeCheck& in_range() const { return in_range_; }

private:
    TimeCheck in_range_;
    std::unique_ptr<TimesInput> input_;
    std::optional<SampleTimes> times_;
};

/// Co-process mode: read_times, each answer written by `answer` to writer and flushed (when the
/// format streams), the header flushed before the first line is read.
void answer_times(EvalTimes& times, const OutputFormat& format, Writer& writer, OutputFile& out,
                  const std::function<void(double)>& answer);

/// Refuses --frame parent without --body for a file written whole (glTF, USD), whose scene
/// already gives each carried body in its parent's frame.
void check_asset_frame(const EvalPlan& plan);

/// Refuses the plan's step H where the scene's range cannot take it (Motion::check_step), a step
/// taken from --dt or --rate named so.
void check_step(const EvalPlan& plan, const Scene& scene);

}  // namespace scriptmotion::cli
