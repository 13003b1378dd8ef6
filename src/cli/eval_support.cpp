#include "eval_support.hpp"

#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "spec_input.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/base/units.hpp>
#include <scriptmotion/scene/scene_sampling.hpp>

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

// The times of --at, --samples, --dt or --rate over window.
SampleTimes sample_times(const EvalPlan& plan, TimeWindow window, const TimeCheck& in_range,
                         std::size_t rows_per_time) {
    const SampleRequest& r = plan.request;
    const double t0 = window.t0, t1 = window.t1;
    const double per_time = static_cast<double>(rows_per_time);
    if (r.kind == SampleRequest::Kind::at) {
        std::vector<double> times;
        times.reserve(r.at.size());
        for (double t : r.at) times.push_back(in_range(t, "at"));
        return SampleTimes::listed(std::move(times));
    }
    if (r.kind == SampleRequest::Kind::samples) {  // 2 <= N <= 1e15 (option_checks.hpp)
        if (static_cast<double>(r.samples) * per_time > plan.max_samples) {
            throw UsageError("--samples " + std::to_string(r.samples) + rows_counted(double(r.samples), rows_per_time) +
                             " is above the limit of " + number_text(plan.max_samples) + " (raise it with --max-samples)");
        }
        return SampleTimes::evenly(t0, t1, r.samples);
    }
    const double count = SampleTimes::count_every(t0, t1, r.dt);  // infinite for a dt too tiny to count
    if (!(count * per_time <= plan.max_samples)) {
        throw UsageError(r.every_option + " asks for " +
                         (std::isfinite(count) ? number_text(count) + " samples" + rows_counted(count, rows_per_time)
                                               : "more than " + number_text(kMaxCount) + " samples") +
                         ", above the limit of " + number_text(plan.max_samples) + " (raise it with --max-samples)");
    }
    return SampleTimes::every(t0, t1, r.dt);
}

}  // namespace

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

EvalTimes::EvalTimes(const EvalPlan& plan, TimeWindow window, TimeCheck in_range, std::size_t rows_per_time)
    : in_range_(std::move(in_range)) {
    const SampleRequest::Kind kind = plan.request.kind;
    if (kind == SampleRequest::Kind::times) {
        input_ = std::make_unique<TimesInput>(plan.request.times);
    } else if (kind != SampleRequest::Kind::tolerance) {
        times_ = sample_times(plan, window, in_range_, rows_per_time);
    }
}

SampleTimes EvalTimes::all() {
    if (!input_) return *times_;
    std::vector<double> listed;
    read_times(input_->stream(), input_->name(), in_range_, [&](double t) { listed.push_back(t); });
    return SampleTimes::listed(std::move(listed));
}

void answer_times(EvalTimes& times, const OutputFormat& format, Writer& writer, OutputFile& out,
                  const std::function<void(double)>& answer) {
    writer.flush();
    read_times(times.input()->stream(), times.input()->name(), times.in_range(), [&](double t) {
        answer(t);
        if (format.streams) writer.flush();
        out.check();
    });
}

void check_asset_frame(const EvalPlan& plan) {
    if (!plan.keyframes() || plan.frame != SceneFrame::parent || plan.body) return;
    if (plan.usd()) {
        throw UsageError("--frame parent with --format usda needs --body: the stage already gives each carried body "
                         "in its parent's frame, as a child prim");
    }
    throw UsageError("--frame parent with --format gltf or glb needs --body: the scene's asset already gives "
                     "each carried body in its parent's frame, as a child node");
}

void check_step(const EvalPlan& plan, const Scene& scene) {
    if (!plan.step) return;
    try {
        SceneSampler(scene, SceneFrame::world, plan.step);  // checks the step against the scene's range
    } catch (const ArgumentError& e) {
        if (plan.implicit_step_name.empty()) throw;
        throw UsageError(e.message([&](std::string_view) { return plan.implicit_step_name; }));
    }
}

}  // namespace scriptmotion::cli
