#include "plot_command.hpp"

#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"
#include "spec_input.hpp"

#include <scriptmotion/output/svg_plot.hpp>


namespace scriptmotion::cli {

void setup_plot(CLI::App& app, PlotCommandOptions& o) {
    app.add_option("SPEC", o.spec, "spec file (YAML), - for standard input")->required();
    app.add_option("-o,--output", o.output, "write the SVG to FILE (atomically) instead of standard output");
    add_number_option(app, "--dt", o.dt, kPositiveSeconds, "a ball every SECONDS (default: the window's duration / 24)");
    add_number_option(app, "--from", o.from, kAnyTime, "start of the window to draw");
    add_number_option(app, "--to", o.to, kAnyTime, "end of the window to draw");
    app.add_option("--view", o.view, "projection: xy, xz, yz or iso (default: the plane where the path is largest)")
        ->check(one_of({"auto", "xy", "xz", "yz", "iso"}));
    add_number_option(app, "--scale-v", o.scale_v, kNotNegative, "velocity arrow length per unit of speed (default 1/12)");
    add_number_option(app, "--scale-a", o.scale_a, kNotNegative,
                      "acceleration arrow length per unit of acceleration (default 1/12)");
}

int run_plot(const PlotCommandOptions& o) {
    const Motion motion = load_motion(o.spec);
    PlotOptions options;
    options.from = o.from;
    options.to = o.to;
    options.dt = o.dt;
    options.view = o.view == "xy"   ? PlotView::xy
                   : o.view == "xz" ? PlotView::xz
                   : o.view == "yz" ? PlotView::yz
                   : o.view == "iso" ? PlotView::iso
                                    : PlotView::automatic;
    options.scale_velocity = o.scale_v;
    options.scale_acceleration = o.scale_a;
    plot_ball_times(motion, options);  // check the options before any file is made
    OutputFile output(o.output, {{o.spec, "spec"}});
    write_svg_plot(output.stream(), motion, options);
    output.commit();
    return kExitOk;
}

}  // namespace scriptmotion::cli
