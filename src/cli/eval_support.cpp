#include "eval_support.hpp"

#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "spec_input.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/base/units.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <iostream>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace scriptmotion::cli {
namespace {

std::vector<double> parse_time_list(const std::string& list, const TimeCheck& in_range) {
    std::vector<double> times;
    std::size_t begin = 0;
    while (begin <= list.size()) {
        const std::size_t end = std::min(list.find(',', begin), list.size());
        const std::string item = list.substr(begin, end - begin);
        const auto t = parse_time(item);
        if (!t) {
            throw UsageError("--at item " + std::to_string(times.size() + 1) + ": " + quote_text(item) + " is not a number");
        }
        times.push_back(in_range(*t, "at"));
        begin = end + 1;
    }
    return times;
}

// For a scene's bodies, what the limit counts: " x 4 bodies = 40 rows" (nothing for one body).
std::string rows_counted(double count, std::size_t rows_per_time) {
    if (rows_per_time == 1) return "";
    return " x " + std::to_string(rows_per_time) + " bodies = " + number_text(count * double(rows_per_time)) + " rows";
}

// The --times input, checked before anything is written: a folder opens, but cannot be read.
void check_times_input(const std::string& path, const std::string& name) {
    struct stat info {};
    const int status = path == "-" ? ::fstat(STDIN_FILENO, &info) : ::stat(path.c_str(), &info);
    if (status == 0 && S_ISDIR(info.st_mode)) throw IoFailure(name + ": cannot read: is a directory");
}

}  // namespace

OutsideRange outside_range(const EvalOptions& o) { return o.outside == "clamp" ? OutsideRange::clamp : OutsideRange::error; }

SampleTimes sample_times(const EvalOptions& o, TimeWindow window, const TimeCheck& in_range, std::size_t rows_per_time) {
    const double t0 = window.t0, t1 = window.t1;
    const double per_time = static_cast<double>(rows_per_time);
    if (!o.at.empty()) return SampleTimes::listed(parse_time_list(o.at, in_range));
    if (o.samples) {  // 2 <= N <= 1e15 (option_checks.hpp)
        if (static_cast<double>(*o.samples) * per_time > o.max_samples) {
            throw UsageError("--samples " + std::to_string(*o.samples) + rows_counted(double(*o.samples), rows_per_time) +
                             " is above the limit of " + number_text(o.max_samples) + " (raise it with --max-samples)");
        }
        return SampleTimes::evenly(t0, t1, *o.samples);
    }
    const double dt = o.dt ? *o.dt : 1 / *o.rate;  // positive and finite (option_checks.hpp)
    const char* name = o.dt ? "--dt" : "--rate";
    const double count = SampleTimes::count_every(t0, t1, dt);  // infinite for a dt too tiny to count
    if (!(count * per_time <= o.max_samples)) {
        throw UsageError(std::string(name) + " asks for " +
                         (std::isfinite(count) ? number_text(count) + " samples" + rows_counted(count, rows_per_time)
                                               : "more than " + number_text(kMaxCount) + " samples") +
                         ", above the limit of " + number_text(o.max_samples) + " (raise it with --max-samples)");
    }
    return SampleTimes::every(t0, t1, dt);
}

std::optional<double> step_of(const EvalOptions& o) {
    if (o.velocity != "step") return std::nullopt;
    return o.step ? *o.step : o.dt ? *o.dt : 1 / *o.rate;
}

std::string implicit_step_name(const EvalOptions& o) {
    if (o.step) return "";
    return o.dt ? "the step --dt" : "the step 1/--rate";
}

// The glTF writer's options, checked; text-only options are refused.
GltfOptions gltf_options(const EvalOptions& o, const std::string& format) {
    if (!o.columns.empty() || o.precision != 0 || o.body_frame) {
        throw UsageError("--columns, --precision and --body-frame do not apply to --format " + format);
    }
    if (!o.length_unit.empty()) throw UsageError("--length-unit does not apply to --format " + format + " (glTF is always in metres)");
    GltfOptions g;
    g.binary = format == "glb";
    g.interpolation = o.interpolation == "linear" ? GltfInterpolation::linear : GltfInterpolation::cubic;
    g.mesh = !o.no_mesh;
    if (o.mesh_size) g.mesh_size = *o.mesh_size;
    g.path_line = o.path_line;
    g.z_up = o.up == "z";
    return g;
}

WriterOptions text_writer_options(const EvalOptions& o, LengthUnit unit) {
    WriterOptions w;
    if (!o.columns.empty()) w.columns = parse_columns(o.columns);
    w.precision = o.precision;
    w.body_frame = o.body_frame;
    if (!o.length_unit.empty()) w.lengths = LengthConversion(unit, *find_length_unit(o.length_unit));
    return w;
}

const OutputFormat* chosen_format(const EvalOptions& o) {
    return o.format.empty() ? &output_format_of_path(o.output) : find_output_format(o.format);
}

std::string chosen_format_name(const EvalOptions& o, const OutputFormat* format) {
    return o.format.empty() ? std::string(format->name) : o.format;
}

void check_sampling_options(const EvalOptions& o) {
    if (!o.dt && !o.rate && !o.samples && o.at.empty() && o.times.empty() && !o.tolerance) {
        throw UsageError("give one of --dt, --rate, --samples, --at, --times");
    }
    if (o.times == "-" && o.spec == "-") throw UsageError("SPEC and --times cannot both be standard input");
    if (o.step && o.velocity != "step") throw UsageError("--step applies to --velocity step only");
    if (o.velocity == "step" && !o.step && !o.dt && !o.rate && !o.tolerance) {  // glTF refuses it below
        throw UsageError("--velocity step needs --step H with --samples, --at and --times "
                         "(there is no sampling step to take H from)");
    }
}

void check_format_options(const EvalOptions& o, bool gltf, const std::string& format) {
    if (!gltf && (o.tolerance || o.mesh_size || o.no_mesh || o.path_line || o.interpolation != "cubic" || o.up != "y")) {
        throw UsageError("--tolerance, --interpolation, --mesh-size, --no-mesh, --path-line and --up apply to "
                         "--format gltf and glb only");
    }
    if (gltf && o.velocity == "step") {
        throw UsageError("--velocity step does not apply to --format " + format +
                         " (its tangents are the exact derivatives)");
    }
}

void check_writer_format(const EvalOptions& o, const OutputFormat* format, const std::string& name,
                         std::optional<std::size_t> rows) {
    if (format == nullptr) {
        throw UsageError("--format: unknown format " + quote_text(o.format) + " (expected " +
                         output_format_names(", ", " or ") + ")");
    }
    if (!format->keyframes && format->binary && o.precision != 0) {
        throw UsageError("--precision does not apply to --format " + name + " (it stores the doubles themselves)");
    }
    if (format->needs_rows && !rows) {
        throw UsageError("--format " + name + " needs the number of rows before the first, so not --times: "
                         "give --dt, --rate, --samples or --at, or write csv, tsv or jsonl");
    }
}

TimesInput::TimesInput(const std::string& path) : in_(&std::cin), name_(path == "-" ? "<stdin>" : path) {
    if (path != "-") {
        file_.open(path);
        if (!file_) throw IoFailure(path + ": cannot open: " + std::strerror(errno));
        in_ = &file_;
    }
    check_times_input(path, name_);
}

void read_times(std::istream& in, const std::string& name, const TimeCheck& in_range,
                const std::function<void(double)>& answer) {
    std::string line;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos) continue;
        // FILE:LINE:COL of the time, its first character (columns count bytes, as for specs).
        const std::string where = name + ":" + std::to_string(number) + ":" + std::to_string(first + 1);
        const auto t = parse_time(line);
        if (!t) {
            const std::size_t last = line.find_last_not_of(" \t");
            throw UsageError(where + ": " + quote_text(std::string_view(line).substr(first, last + 1 - first)) +
                             " is not a number");
        }
        answer(in_range(*t, where + ": t"));
    }
    if (in.bad()) throw IoFailure(name + ": cannot read");
}

void answer_times(TimesInput& input, const TimeCheck& in_range, const OutputFormat& format, Writer& writer,
                  OutputFile& out, const std::function<void(double)>& answer) {
    writer.flush();
    read_times(input.stream(), input.name(), in_range, [&](double t) {
        answer(t);
        if (format.streams) writer.flush();
        out.check();
    });
}

}  // namespace scriptmotion::cli
