#include "eval_command.hpp"

#include "exit_codes.hpp"
#include "output_file.hpp"
#include "spec_input.hpp"

#include <scriptmotion/motion.hpp>
#include <scriptmotion/sampling.hpp>
#include <scriptmotion/writers.hpp>

#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>

namespace scriptmotion::cli {
namespace {

std::string format_from_extension(const std::string& path) {
    const auto dot = path.find_last_of('.');
    if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return "csv";
    const std::string ext = path.substr(dot + 1);
    for (const char* f : {"csv", "tsv", "json", "jsonl", "gltf", "glb"})
        if (ext == f) return ext;
    return "csv";
}

std::unique_ptr<Writer> make_writer(const std::string& format, std::ostream& out, const WriterOptions& options) {
    if (format == "csv") return make_delimited_writer(out, options, ',');
    if (format == "tsv") return make_delimited_writer(out, options, '\t');
    if (format == "json" || format == "jsonl" || format == "gltf" || format == "glb") {
        throw UsageError("--format " + format + " is not supported yet");
    }
    throw UsageError("--format: unknown format '" + format + "' (expected csv, tsv, json, jsonl, gltf or glb)");
}

void check_in_range(double t, const Motion& motion, const std::string& what) {
    if (!(t >= motion.start_time() && t <= motion.end_time())) {
        throw UsageError(what + " = " + number_text(t) + " is outside the motion's time range [" +
                         number_text(motion.start_time()) + ", " + number_text(motion.end_time()) + "]");
    }
}

std::vector<double> parse_time_list(const std::string& list, const Motion& motion) {
    std::vector<double> times;
    std::size_t begin = 0;
    while (begin <= list.size()) {
        const std::size_t end = std::min(list.find(',', begin), list.size());
        const std::string item = list.substr(begin, end - begin);
        const auto t = parse_time(item);
        if (!t) throw UsageError("--at: '" + item + "' is not a number");
        check_in_range(*t, motion, "--at");
        times.push_back(*t);
        begin = end + 1;
    }
    return times;
}

SampleTimes sample_times(const EvalOptions& o, const Motion& motion) {
    const double t0 = o.from.value_or(motion.start_time());
    const double t1 = o.to.value_or(motion.end_time());
    if (o.from) check_in_range(t0, motion, "--from");
    if (o.to) check_in_range(t1, motion, "--to");
    if (t0 > t1) throw UsageError("--from " + number_text(t0) + " is after --to " + number_text(t1));
    if (!o.at.empty()) return SampleTimes::listed(parse_time_list(o.at, motion));
    if (o.samples) {
        if (*o.samples < 2) throw UsageError("--samples must be at least 2");
        if (static_cast<double>(*o.samples) > o.max_samples) {
            throw UsageError("--samples " + std::to_string(*o.samples) + " is above the limit of " +
                             number_text(o.max_samples) + " (raise it with --max-samples)");
        }
        return SampleTimes::evenly(t0, t1, *o.samples);
    }
    const double dt = o.dt ? *o.dt : 1 / *o.rate;
    const char* name = o.dt ? "--dt" : "--rate";
    if (!(dt > 0) || !std::isfinite(dt)) throw UsageError(std::string(name) + " must be a positive number");
    const double count = std::floor((t1 - t0) / dt) + 1;
    if (!(count <= o.max_samples)) {
        throw UsageError(std::string(name) + " asks for " + number_text(count) + " samples, above the limit of " +
                         number_text(o.max_samples) + " (raise it with --max-samples)");
    }
    return SampleTimes::every(t0, t1, dt);
}

// Co-process mode: answer each line as it arrives and flush, so a driver can wait for it.
void answer_times(std::istream& in, const std::string& name, const Motion& motion, Writer& writer) {
    Sampler sampler(motion);
    std::string line;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        const auto t = parse_time(line);
        if (!t) throw UsageError(name + ":" + std::to_string(number) + ": '" + line + "' is not a number");
        check_in_range(*t, motion, name + ":" + std::to_string(number) + ": t");
        writer.write(sampler.next(*t));
        writer.flush();
    }
}

}  // namespace

void setup_eval(CLI::App& app, EvalOptions& o) {
    app.add_option("SPEC", o.spec, "spec file (YAML), - for standard input")->required();
    auto* dt = app.add_option("--dt", o.dt, "sample every SECONDS");
    auto* rate = app.add_option("--rate", o.rate, "sample at HZ samples per second");
    auto* samples = app.add_option("--samples", o.samples, "N samples evenly over the range, both ends included");
    auto* at = app.add_option("--at", o.at, "just these times, comma-separated");
    auto* times = app.add_option("--times", o.times, "times listed in FILE, one per line (- for standard input)");
    for (auto* a : {dt, rate, samples, at, times})
        for (auto* b : {dt, rate, samples, at, times})
            if (a != b) a->excludes(b);
    app.add_option("--from", o.from, "start of the window to sample");
    app.add_option("--to", o.to, "end of the window to sample");
    app.add_option("--format", o.format, "csv, tsv, json, jsonl, gltf or glb (default from -o's extension, else csv)");
    app.add_option("--columns", o.columns, "comma-separated columns to write, in order");
    app.add_option("--precision", o.precision, "N significant digits instead of shortest round trip")
        ->check(CLI::Range(1, 17));
    app.add_flag("--body-frame", o.body_frame, "angular velocity and acceleration in the body frame");
    app.add_option("-o,--output", o.output, "write to FILE (atomically) instead of standard output");
    app.add_option("--max-samples", o.max_samples, "refuse to write more samples than this (default 1e8)");
}

int run_eval(const EvalOptions& o) {
    if (!o.dt && !o.rate && !o.samples && o.at.empty() && o.times.empty()) {
        throw UsageError("give one of --dt, --rate, --samples, --at, --times");
    }
    if (o.times == "-" && o.spec == "-") throw UsageError("SPEC and --times cannot both be standard input");
    const Motion motion = load_motion(o.spec);

    WriterOptions writer_options;
    if (!o.columns.empty()) {
        try {
            writer_options.columns = parse_columns(o.columns);
        } catch (const std::invalid_argument& e) {
            throw UsageError(std::string("--columns: ") + e.what());
        }
    }
    writer_options.precision = o.precision;
    writer_options.body_frame = o.body_frame;
    const std::string format = o.format.empty() ? format_from_extension(o.output) : o.format;

    if (!o.times.empty()) {
        std::ifstream file;
        if (o.times != "-") {
            file.open(o.times);
            if (!file) throw IoFailure(o.times + ": cannot read");
        }
        std::istream& in = o.times == "-" ? std::cin : file;
        OutputFile output(o.output);
        auto writer = make_writer(format, output.stream(), writer_options);
        answer_times(in, o.times == "-" ? "<stdin>" : o.times, motion, *writer);
        writer->finish();
        output.commit();
        return kExitOk;
    }
    const SampleTimes times = sample_times(o, motion);
    OutputFile output(o.output);
    auto writer = make_writer(format, output.stream(), writer_options);
    Sampler(motion).run(times, *writer);
    writer->finish();
    output.commit();
    return kExitOk;
}

}  // namespace scriptmotion::cli
