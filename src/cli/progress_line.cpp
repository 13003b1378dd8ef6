#include "progress_line.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace scriptmotion::cli {
namespace {

constexpr std::chrono::milliseconds kFirstAfter{1000}, kEvery{100};

void write_all(const std::string& text) {
    const char* p = text.data();
    std::size_t left = text.size();
    while (left > 0) {
        const ssize_t n = ::write(STDERR_FILENO, p, left);
        if (n <= 0) return;  // progress is never worth failing the work for
        p += n;
        left -= static_cast<std::size_t>(n);
    }
}

// 3 significant digits: progress is for reading, not data (never the number format's rules).
std::string short_number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, x >= 1e6 ? "%.3g" : "%.0f", x);
    return text;
}

std::string duration(double seconds) {
    const auto s = static_cast<long long>(std::ceil(seconds));
    if (s < 60) return std::to_string(s) + " s";
    if (s < 3600) return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
    return std::to_string(s / 3600) + " h " + std::to_string(s % 3600 / 60) + " min";
}

}  // namespace

void add_progress_options(CLI::App& app, std::optional<bool>& choice) {
    auto* on = app.add_flag_callback("--progress", [&choice] { choice = true; },
                                     "show progress on standard error even when it is not a terminal");
    auto* off = app.add_flag_callback("--no-progress", [&choice] { choice = false; }, "never show progress");
    on->excludes(off);
    off->excludes(on);
}

ProgressLine::ProgressLine(std::string what, std::string unit, bool forced)
    : what_(std::move(what)), unit_(std::move(unit)), forced_(forced), terminal_(::isatty(STDERR_FILENO) == 1),
      start_(Clock::now()), last_(start_) {}

ProgressLine::~ProgressLine() { clear(); }

void ProgressLine::advance(double done, double total) {
    const Clock::time_point now = Clock::now();
    if (drawn_ == 0 && !forced_ && now - start_ < kFirstAfter) return;
    if (drawn_ > 0 && now - last_ < kEvery) return;
    draw(done, total, now);
}

void ProgressLine::draw(double done, double total, Clock::time_point now) {
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double fraction = total > 0 ? std::clamp(done / total, 0.0, 1.0) : 0;
    std::string line = "scriptmotion: " + what_ + ": ";
    if (!unit_.empty()) line += short_number(std::floor(done)) + "/" + short_number(total) + " " + unit_ + " (";
    line += std::to_string(static_cast<int>(fraction * 100)) + "%";
    if (!unit_.empty()) line += ")";
    if (elapsed > 0 && fraction > 0) {
        if (!unit_.empty()) line += ", " + short_number(done / elapsed) + " " + unit_ + "/s";
        line += ", " + duration(elapsed * (1 - fraction) / fraction) + " left";
    }
    const std::size_t length = line.size();
    if (length < drawn_) line.append(drawn_ - length, ' ');  // over the longer line before
    write_all("\r" + line);
    drawn_ = length;
}

void ProgressLine::clear() {
    if (drawn_ == 0) return;
    write_all(terminal_ ? "\r" + std::string(drawn_, ' ') + "\r" : std::string("\n"));
    drawn_ = 0;
}

std::unique_ptr<ProgressLine> progress_line(std::optional<bool> choice, bool data_to_terminal, std::string what,
                                            std::string unit) {
    const bool show = choice ? *choice : ::isatty(STDERR_FILENO) == 1 && !data_to_terminal;
    if (!show) return nullptr;
    return std::make_unique<ProgressLine>(std::move(what), std::move(unit), choice.has_value());
}

bool output_is_terminal(const std::string& output) {
    return (output.empty() || output == "-") && ::isatty(STDOUT_FILENO) == 1;
}

}  // namespace scriptmotion::cli
