// scriptmotion: the command line over the library. Parses options, runs one command and
// maps failures to exit statuses (scriptmotion(1) EXIT STATUS): 2 for bad usage or a bad spec, 3 for I/O.
#include "diff_command.hpp"
#include "eval_command.hpp"
#include "exit_codes.hpp"
#include "plan_command.hpp"
#include "plot_command.hpp"
#include "info_command.hpp"
#include "library_errors.hpp"
#include "standard_output.hpp"
#include "validate_command.hpp"

#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/version.hpp>

#include <CLI/CLI.hpp>
#include <iostream>

using namespace scriptmotion;
using namespace scriptmotion::cli;

namespace {

int run_command(int argc, char** argv) {
    CLI::App app{"scriptmotion: the exact motion state Y(t) of a spline-driven scripted body"};
    app.set_version_flag("--version", std::string("scriptmotion ") + kVersion);
    app.require_subcommand(1);
    EvalOptions eval;
    setup_eval(*app.add_subcommand("eval", "sample the motion state Y(t) and write it"), eval);
    ValidateOptions validate;
    setup_validate(*app.add_subcommand("validate", "check a spec; print its errors and warnings"), validate);
    InfoOptions info;
    setup_info(*app.add_subcommand("info", "time range, path length, extremes of the motion; --max-* limits"), info);
    DiffOptions diff;
    setup_diff(*app.add_subcommand("diff", "compare two outputs of eval column by column"), diff);
    PlotCommandOptions plot;
    setup_plot(*app.add_subcommand("plot", "draw the motion as an SVG figure"), plot);
    PlanOptions plan;
    setup_plan(*app.add_subcommand("plan", "write a timing.fastest spec with its solved timing as a velocity spline"), plan);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ValidationError& e) {
        // Only option_checks validates values, and its messages quote them already.
        std::cerr << "scriptmotion: error: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const CLI::ParseError& e) {
        // CLI11 repeats the arguments as typed: escaped and cut short, as all user text is.
        std::cerr << "scriptmotion: error: " << escape_text(e.what(), 4 * kQuoteLimit, 0) << "\n";
        return kExitBadInput;
    }
    try {
        if (app.got_subcommand("eval")) return run_eval(eval);
        if (app.got_subcommand("validate")) return run_validate(validate);
        if (app.got_subcommand("diff")) return run_diff(diff);
        if (app.got_subcommand("info")) return run_info(info, std::cout);
        if (app.got_subcommand("plot")) return run_plot(plot);
        if (app.got_subcommand("plan")) return run_plan(plan);
    } catch (...) {
        return report_failure(std::cerr);
    }
    return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
    // Nothing here uses C stdio; std::cout writes through StandardOutput's buffer, which
    // checks every write (large ones go straight to the file descriptor).
    std::ios::sync_with_stdio(false);
    StandardOutput standard_output;
    return standard_output.finish(run_command(argc, argv));
}
