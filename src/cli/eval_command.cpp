#include "eval_command.hpp"

#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"
#include "spec_input.hpp"

#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/base/units.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/output/formats.hpp>
#include <scriptmotion/output/gltf.hpp>
#include <scriptmotion/output/writers.hpp>
#include <scriptmotion/sampling/sampling.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sys/stat.h>
#include <unistd.h>

namespace scriptmotion::cli {
namespace {

// The unknown-format error, raised where the writer is made (after the checks before it).
[[noreturn]] void unknown_format(const std::string& name) {
    throw UsageError("--format: unknown format " + quote_text(name) + " (expected " + output_format_names(", ", " or ") +
                     ")");
}

OutsideRange outside_range(const EvalOptions& o) { return o.outside == "clamp" ? OutsideRange::clamp : OutsideRange::error; }

std::vector<double> parse_time_list(const std::string& list, const Motion& motion, OutsideRange outside) {
    std::vector<double> times;
    std::size_t begin = 0;
    while (begin <= list.size()) {
        const std::size_t end = std::min(list.find(',', begin), list.size());
        const std::string item = list.substr(begin, end - begin);
        const auto t = parse_time(item);
        if (!t) {
            throw UsageError("--at item " + std::to_string(times.size() + 1) + ": " + quote_text(item) + " is not a number");
        }
        times.push_back(time_in_range(motion, *t, outside, "at"));
        begin = end + 1;
    }
    return times;
}

// The window [t0, t1] of cli.md: --from/--to, by default the motion's whole time range.
DocumentInfo window(const EvalOptions& o, const Motion& motion) {
    DocumentInfo info;
    info.name = motion.name();
    const TimeWindow w = checked_window(motion, o.from, o.to, outside_range(o));
    info.t0 = w.t0;
    info.t1 = w.t1;
    return info;
}

SampleTimes sample_times(const EvalOptions& o, const Motion& motion, const DocumentInfo& info) {
    const double t0 = info.t0, t1 = info.t1;
    if (!o.at.empty()) return SampleTimes::listed(parse_time_list(o.at, motion, outside_range(o)));
    if (o.samples) {  // 2 <= N <= 1e15 (option_checks.hpp)
        if (static_cast<double>(*o.samples) > o.max_samples) {
            throw UsageError("--samples " + std::to_string(*o.samples) + " is above the limit of " +
                             number_text(o.max_samples) + " (raise it with --max-samples)");
        }
        return SampleTimes::evenly(t0, t1, *o.samples);
    }
    const double dt = o.dt ? *o.dt : 1 / *o.rate;  // positive and finite (option_checks.hpp)
    const char* name = o.dt ? "--dt" : "--rate";
    const double count = SampleTimes::count_every(t0, t1, dt);  // infinite for a dt too tiny to count
    if (!(count <= o.max_samples)) {
        throw UsageError(std::string(name) + " asks for " +
                         (std::isfinite(count) ? number_text(count) : "more than " + number_text(kMaxCount)) +
                         " samples, above the limit of " + number_text(o.max_samples) +
                         " (raise it with --max-samples)");
    }
    return SampleTimes::every(t0, t1, dt);
}

// The step of --velocity step: --step, else the sampling step (the caller has checked that
// there is one), checked against the motion's time range; nullopt for --velocity exact.
std::optional<double> velocity_step(const EvalOptions& o, const Motion& motion) {
    if (o.velocity != "step") return std::nullopt;
    const double h = o.step ? *o.step : o.dt ? *o.dt : 1 / *o.rate;
    try {
        motion.check_step(h);
    } catch (const ArgumentError& e) {
        if (o.step) throw;
        const std::string name = o.dt ? "--dt" : "1/--rate";
        throw UsageError(e.message([&](std::string_view) { return "the step " + name; }));
    }
    return h;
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

// What --verbose prints about a glTF file, and the warning when --tolerance was not reached
// (float32 resolution, or intervals too short to split in float32).
void report_gltf(const EvalOptions& o, const GltfReport& r) {
    if (o.verbose) {
        std::cerr << "scriptmotion: glTF: " << r.keys << " keys" << (r.hold_key ? " and a hold key at t = 0" : "")
                  << "; largest error found at 1/4, 1/2 and 3/4 of the "
                  << "key intervals: position " << number_text(r.position_error);
        if (r.position_error > 0) std::cerr << " at t = " << number_text(r.position_error_time);
        std::cerr << ", rotation " << number_text(r.rotation_error) << " rad";
        if (r.rotation_error > 0) std::cerr << " at t = " << number_text(r.rotation_error_time);
        if (r.time_offset != 0) std::cerr << "; glTF times are t - (" << number_text(r.time_offset) << ")";
        std::cerr << '\n';
    }
    if (o.tolerance && (r.position_error > *o.tolerance || r.rotation_error > *o.tolerance)) {
        std::cerr << "scriptmotion: warning: --tolerance " << number_text(*o.tolerance)
                  << " not reached (float32 resolution): the largest error found is " << number_text(r.position_error)
                  << " in position, " << number_text(r.rotation_error) << " rad in rotation\n";
    }
}

// The --times input, checked before anything is written: a folder opens, but cannot be read.
void check_times_input(const std::string& path, const std::string& name) {
    struct stat info {};
    const int status = path == "-" ? ::fstat(STDIN_FILENO, &info) : ::stat(path.c_str(), &info);
    if (status == 0 && S_ISDIR(info.st_mode)) throw IoFailure(name + ": cannot read: is a directory");
}

// Co-process mode: answer each line as it arrives and flush, so a driver can wait for it.
// The header (CSV/TSV) or document opening (JSON) is flushed before the first line is read.
void answer_times(std::istream& in, const std::string& name, const Motion& motion, const OutputFormat& format,
                  Writer& writer, OutputFile& out, OutsideRange outside, std::optional<double> step) {
    Sampler sampler(motion, step);
    std::string line;
    writer.flush();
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
        writer.write(sampler.next(time_in_range(motion, *t, outside, where + ": t")));
        if (format.streams) writer.flush();
        out.check();
    }
    if (in.bad()) throw IoFailure(name + ": cannot read");
}

}  // namespace

void setup_eval(CLI::App& app, EvalOptions& o) {
    app.add_option("SPEC", o.spec, "spec file (YAML), - for standard input")->required();
    auto* dt = add_number_option(app, "--dt", o.dt, kPositiveSeconds, "sample every SECONDS");
    auto* rate = add_number_option(app, "--rate", o.rate, kRate, "sample at HZ samples per second");
    auto* samples = add_number_option(app, "--samples", o.samples, kSampleCount,
                                      "N samples evenly over the range, both ends included");
    auto* at = app.add_option("--at", o.at, "just these times, comma-separated");
    auto* times = app.add_option("--times", o.times, "times listed in FILE, one per line (- for standard input)");
    auto* tolerance = add_number_option(app, "--tolerance", o.tolerance, kPositiveLength,
                                        "glTF: choose the keys so that the viewer's curve stays within TOL of the "
                                        "motion (length units; radians for rotation)");
    for (auto* a : {dt, rate, samples, at, times, tolerance})
        for (auto* b : {dt, rate, samples, at, times, tolerance})
            if (a != b) a->excludes(b);
    add_number_option(app, "--from", o.from, kAnyTime, "start of the window to sample");
    add_number_option(app, "--to", o.to, kAnyTime, "end of the window to sample");
    app.add_option("--format", o.format,
                   output_format_names(", ", " or ") + " (default from -o's extension, else " +
                       std::string(default_output_format().name) + ")");
    app.add_option("--columns", o.columns, "comma-separated columns to write, in order");
    add_number_option(app, "--precision", o.precision, kPrecision, "N significant digits instead of shortest round trip");
    app.add_flag("--body-frame", o.body_frame, "angular velocity and acceleration in the body frame");
    app.add_option("--velocity", o.velocity,
                   "exact (v(t) and omega(t), default) or step (the mean velocity and the constant angular "
                   "velocity over each step [t, t + H])")
        ->check(one_of({"exact", "step"}));
    add_number_option(app, "--step", o.step, kPositiveSeconds,
                      "the step H of --velocity step (default --dt or 1/--rate; needed with --samples, --at, --times)");
    app.add_option("--outside", o.outside,
                   "a time outside the motion's time range: error (default) or clamp (the nearest end)")
        ->check(one_of({"error", "clamp"}));
    std::vector<std::string> units;
    for (LengthUnit unit : kLengthUnits) units.emplace_back(length_unit_name(unit));
    app.add_option("--length-unit", o.length_unit,
                   "write lengths, velocities and accelerations in UNIT: " + length_unit_names(", ", " or ") +
                       " (default: the spec's units.length)")
        ->check(one_of(units));
    app.add_option("-o,--output", o.output, "write to FILE (atomically) instead of standard output");
    add_number_option(app, "--max-samples", o.max_samples, kSampleLimit, "refuse to write more samples than this (default 1e8)");
    app.add_option("--interpolation", o.interpolation, "glTF: cubic (CUBICSPLINE with exact tangents, default) or linear")
        ->check(one_of({"cubic", "linear"}));
    add_number_option(app, "--mesh-size", o.mesh_size, kPositiveLength,
                      "glTF: the body box's longest edge (default 5% of the path's size)");
    app.add_flag("--no-mesh", o.no_mesh, "glTF: no box on the animated node");
    app.add_flag("--path-line", o.path_line, "glTF: add the path as a line");
    app.add_option("--up", o.up, "glTF: the spec's up axis: y (default) or z (adds a parent node turning Z-up into Y-up)")
        ->check(one_of({"y", "z"}));
    app.add_flag("--verbose", o.verbose, "glTF: print the key count and the largest error found");
}

int run_eval(const EvalOptions& o) {
    if (!o.dt && !o.rate && !o.samples && o.at.empty() && o.times.empty() && !o.tolerance) {
        throw UsageError("give one of --dt, --rate, --samples, --at, --times");
    }
    if (o.times == "-" && o.spec == "-") throw UsageError("SPEC and --times cannot both be standard input");
    if (o.step && o.velocity != "step") throw UsageError("--step applies to --velocity step only");
    if (o.velocity == "step" && !o.step && !o.dt && !o.rate && !o.tolerance) {  // glTF refuses it below
        throw UsageError("--velocity step needs --step H with --samples, --at and --times "
                         "(there is no sampling step to take H from)");
    }
    const Motion motion = load_motion(o.spec);

    WriterOptions writer_options;
    if (!o.columns.empty()) writer_options.columns = parse_columns(o.columns);
    writer_options.precision = o.precision;
    writer_options.body_frame = o.body_frame;
    if (!o.length_unit.empty()) writer_options.lengths = LengthConversion(motion.length_unit(), *find_length_unit(o.length_unit));
    const OutputFormat* const output_format =
        o.format.empty() ? &output_format_of_path(o.output) : find_output_format(o.format);
    const std::string format = o.format.empty() ? std::string(output_format->name) : o.format;
    const DocumentInfo info = window(o, motion);
    const bool gltf = output_format != nullptr && output_format->keyframes;  // an unknown format is not glTF
    if (!gltf && (o.tolerance || o.mesh_size || o.no_mesh || o.path_line || o.interpolation != "cubic" || o.up != "y")) {
        throw UsageError("--tolerance, --interpolation, --mesh-size, --no-mesh, --path-line and --up apply to "
                         "--format gltf and glb only");
    }
    if (gltf && o.velocity == "step") {
        throw UsageError("--velocity step does not apply to --format " + format +
                         " (its tangents are the exact derivatives)");
    }
    const std::optional<double> step = velocity_step(o, motion);
    GltfWriter* gltf_writer = nullptr;
    const auto open_writer = [&](std::ostream& out, std::optional<std::size_t> rows) -> std::unique_ptr<Writer> {
        if (output_format == nullptr) unknown_format(o.format);
        const GltfOptions keyframe_options = gltf ? gltf_options(o, format) : GltfOptions{};
        if (!gltf && output_format->binary && o.precision != 0) {
            throw UsageError("--precision does not apply to --format " + format + " (it stores the doubles themselves)");
        }
        if (output_format->needs_rows && !rows) {
            throw UsageError("--format " + format + " needs the number of rows before the first, so not --times: "
                             "give --dt, --rate, --samples or --at, or write csv, tsv or jsonl");
        }
        auto writer = output_format->make(out, {motion, writer_options, keyframe_options, info, rows});
        gltf_writer = dynamic_cast<GltfWriter*>(writer.get());
        return writer;
    };
    if (!o.times.empty()) {
        std::ifstream file;
        if (o.times != "-") {
            file.open(o.times);
            if (!file) throw IoFailure(o.times + ": cannot open: " + std::strerror(errno));
        }
        const std::string name = o.times == "-" ? "<stdin>" : o.times;
        check_times_input(o.times, name);
        std::istream& in = o.times == "-" ? std::cin : file;
        OutputFile output(o.output, {{o.spec, "spec"}, {o.times, "--times file"}});
        auto writer = open_writer(output.stream(), std::nullopt);
        answer_times(in, name, motion, *output_format, *writer, output, outside_range(o), step);
        writer->finish();
        output.commit();
        if (gltf_writer) report_gltf(o, gltf_writer->report());
        return kExitOk;
    }
    if (o.tolerance) {  // the keys are planned, with their values, before the file opens
        const GltfOptions options = gltf_options(o, format);
        const GltfKeys keys = gltf_keys_within(motion, info.t0, info.t1, *o.tolerance, options.interpolation,
                                               static_cast<std::size_t>(std::clamp(o.max_samples, 2.0, double(kMaxGltfKeys))));
        OutputFile output(o.output, {{o.spec, "spec"}});
        write_gltf(output.stream(), motion, keys, options, info);
        output.commit();
        report_gltf(o, keys.report);
        return kExitOk;
    }
    const SampleTimes times = sample_times(o, motion, info);
    if (gltf) check_gltf_key_count(times.size());
    OutputFile output(o.output, {{o.spec, "spec"}});
    auto writer = open_writer(output.stream(), times.size());
    Sampler(motion, step).run(times, *writer);
    writer->finish();
    output.commit();
    if (gltf_writer) report_gltf(o, gltf_writer->report());
    return kExitOk;
}

}  // namespace scriptmotion::cli
