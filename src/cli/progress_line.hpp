#pragma once
// The progress of long work as a line on standard error, updated in place (scriptmotion(1)
// PROGRESS): eval to a file, the glTF and USD planners, info. Short work prints nothing.

#include <scriptmotion/base/progress.hpp>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

namespace scriptmotion::cli {

/// Adds --progress and --no-progress to app; `choice` becomes true or false when one is given.
void add_progress_options(CLI::App& app, std::optional<bool>& choice);

/// A line on standard error: "scriptmotion: WHAT: DONE/TOTAL UNIT (P%), RATE UNIT/s, N s left",
/// drawn again (after a carriage return) at most 10 times a second, first when the work has
/// run for a second (at once when forced), and cleared when the work ends (on a terminal; ended
/// with a newline elsewhere).
class ProgressLine final : public Progress {
public:
    /// unit: what done counts ("rows"); empty: the percentage alone.
    ProgressLine(std::string what, std::string unit, bool forced);
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;
    ~ProgressLine() override;
    void advance(double done, double total) override;
    /// Clears the line (or ends it), if it was drawn; drawn again by the next advance().
    void clear();

private:
    using Clock = std::chrono::steady_clock;
    void draw(double done, double total, Clock::time_point now);

    std::string what_, unit_;
    bool forced_, terminal_;
    Clock::time_point start_, last_;
    std::size_t drawn_ = 0;  // the length of the line on screen; 0: none
};

/// The progress line of a command, or null: with --progress always, with --no-progress never,
/// else when standard error is a terminal and the command's data does not go to a terminal
/// while it runs (`data_to_terminal`: eval writing rows to a terminal's standard output).
std::unique_ptr<ProgressLine> progress_line(std::optional<bool> choice, bool data_to_terminal, std::string what,
                                            std::string unit);

/// Whether eval's or plot's output (-o FILE, empty or - for standard output) is a terminal.
bool output_is_terminal(const std::string& output);

}  // namespace scriptmotion::cli
