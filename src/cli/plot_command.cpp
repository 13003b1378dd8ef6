#include "plot_command.hpp"

#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"
#include "spec_input.hpp"

#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/motion/build_motion.hpp>
#include <scriptmotion/output/svg_plot.hpp>
#include <scriptmotion/scene/body_lookup.hpp>
#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <optional>

namespace scriptmotion::cli {
namespace {

// The scene's body that --body names, or a UsageError listing the bodies.
std::size_t chosen_body(const Scene& scene, const PlotCommandOptions& o) {
    const std::string list = " (the bodies are: " + body_names(scene) + ")";
    if (!o.body) {
        throw UsageError(quote_text(o.spec) + " is a scene of " + std::to_string(scene.size()) +
                         " bodies: choose the one to draw with --body NAME" + list);
    }
    return body_index(scene, *o.body);
}

}  // namespace

void setup_plot(CLI::App& app, PlotCommandOptions& o) {
    app.add_option("SPEC", o.spec, "spec file (YAML), - for standard input")->required();
    add_override_option(app, o.overrides);
    app.add_option("-o,--output", o.output, "write the SVG to FILE (atomically) instead of standard output");
    app.add_option("--body", o.body, "the body of a scene to draw (its world motion); required for a scene")->check(non_empty_name());
    add_number_option(app, "--dt", o.dt, kPositiveSeconds, "a ball every SECONDS (default: the window's duration / 24)");
    add_number_option(app, "--from", o.from, kAnyTime, "start of the window to draw");
    add_number_option(app, "--to", o.to, kAnyTime, "end of the window to draw");
    app.add_option("--view", o.view, "projection: xy, xz, yz or iso (default: the plane where the path is largest)")
        ->check(one_of({"auto", "xy", "xz", "yz", "iso"}));
    add_number_option(app, "--scale-v", o.scale_v, kNotNegative, "velocity arrow length per unit of speed (default 1/12)");
    add_number_option(app, "--scale-a", o.scale_a, kNotNegative,
                      "acceleration arrow length per unit of acceleration (default 1/12)");
    add_number_option(app, "--max-speed", o.max_speed, kPositiveLength,
                      "draw |v| against this speed limit in a limit panel (a fastest timing's panels always)");
    add_number_option(app, "--max-accel", o.max_accel, kPositiveLength,
                      "draw |a| against this acceleration limit in a limit panel");
}

int run_plot(const PlotCommandOptions& o) {
    const SceneSpec spec = load_scene_argument(o.spec, o.overrides);
    if (!spec.scene && o.body) {
        throw UsageError("--body " + quote_text(*o.body) + ": " + quote_text(o.spec) +
                         " is a single-body spec, not a scene: leave --body out");
    }
    const Scene scene = build_scene(spec);
    const PlotSubject subject = plot_subject(scene, spec.scene ? chosen_body(scene, o) : 0);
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
    options.max_speed = o.max_speed;
    options.max_acceleration = o.max_accel;
    plot_ball_times(subject, options);  // check the options before any file is made
    OutputFile output(o.output, {{o.spec, "spec"}});
    write_svg_plot(output.stream(), subject, options);
    output.commit();
    return kExitOk;
}

}  // namespace scriptmotion::cli
