#pragma once
// A picture of a motion as one self-contained SVG document, like the article's Figure 1.4.3:
// the path projected on a plane, balls at equal time steps, the velocity (bright) and
// acceleration (dark) arrows scaled to a fraction of their true length, axes in length units,
// a legend, and a second panel with |v|, |a| (and |omega| when the body turns) over time.
//
// Output is deterministic: every coordinate is written with 2 decimals in SVG user units.
// write_svg_plot() throws ArgumentError (base/error.hpp), naming the PlotOptions member at
// fault ("from", "to", "dt", "scale_velocity", "scale_acceleration"), for a window outside the
// motion's time range, a window whose start is after its end, a spacing that is not positive,
// a negative or non-finite arrow scale, or more than kMaxPlotBalls balls.
//
// A plot draws one body: a motion, or a scene's body in the world frame (PlotSubject). When
// its timing is `fastest`, or PlotOptions gives a max_speed or max_acceleration, two more panels
// below show its speed against its speed limits and |a| against its acceleration limits over
// time (scriptmotion(1) PLOT): a fastest timing's own motion, else the plotted states.

#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/sampling/sampling.hpp>

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace scriptmotion {

/// The plane the path is projected on.
enum class PlotView {
    automatic,  ///< the coordinate plane where the path's extent is largest (drops the axis of smallest range)
    xy, xz, yz,
    iso,        ///< isometric view of x, y, z (z up)
};

/// The most balls a plot draws.
inline constexpr std::size_t kMaxPlotBalls = 10000;

/// What to draw.
struct PlotOptions {
    std::optional<double> from;        ///< start of the window [T]; default the motion's start
    std::optional<double> to;          ///< end of the window [T]; default the motion's end
    std::optional<double> dt;          ///< time between balls [T]; default (to - from) / 24
    PlotView view = PlotView::automatic;
    double scale_velocity = 1.0 / 12;      ///< arrow length per unit of |v| [T] (the article's 1/12)
    double scale_acceleration = 1.0 / 12;  ///< arrow length per unit of |a| [T^2] (the article's 1/12)
    std::optional<double> max_speed;         ///< a speed limit to draw in the limit panels (any timing) [L/T]
    std::optional<double> max_acceleration;  ///< an acceleration limit to draw in the limit panels (any timing) [L/T^2]
};

class Scene;

/// What a plot draws: one body's states over a time range.
struct PlotSubject {
    std::string name;                         ///< in the title
    LengthUnit length_unit = LengthUnit::m;   ///< the axes' unit
    TimeWindow range;                         ///< where the window may lie
    std::string range_name = "the motion's";  ///< the range in messages ("the scene's")
    std::function<State(double)> at;          ///< the state at a time of range
    const Motion* limited = nullptr;          ///< timing.fastest: the motion whose limits the limit panels draw, or null
};

/// A motion as a plot subject; it refers to motion, which must outlive it.
PlotSubject plot_subject(const Motion& motion);
/// Body i of a scene in the world frame, named "SCENE, body NAME", over the scene's range (a
/// single-body spec's one body: plot_subject(its motion)); it refers to scene, which must
/// outlive it.
PlotSubject plot_subject(const Scene& scene, std::size_t i);

/// The times of the balls: from, from + dt, ... up to `to` (included when it falls on a step).
/// Throws ArgumentError as write_svg_plot() does.
std::vector<double> plot_ball_times(const Motion& motion, const PlotOptions& options);
std::vector<double> plot_ball_times(const PlotSubject& subject, const PlotOptions& options);

/// The projection actually used: options.view, or the plane chosen for PlotView::automatic.
PlotView resolved_plot_view(const Motion& motion, const PlotOptions& options);
PlotView resolved_plot_view(const PlotSubject& subject, const PlotOptions& options);

/// Writes the SVG document of the motion (or subject) to out.
void write_svg_plot(std::ostream& out, const Motion& motion, const PlotOptions& options);
void write_svg_plot(std::ostream& out, const PlotSubject& subject, const PlotOptions& options);

}  // namespace scriptmotion
