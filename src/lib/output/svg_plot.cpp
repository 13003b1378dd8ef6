#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/base/units.hpp>
#include <scriptmotion/output/svg_plot.hpp>
#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/scene/scene.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <functional>
#include <optional>
#include <memory>
#include <stdexcept>
#include <ostream>
#include <string>
#include <vector>

namespace scriptmotion {
namespace {

// The page: a trajectory panel above a time panel, in SVG user units (pixels).
constexpr double kWidth = 800, kHeight = 900;
constexpr double kLeft = 80, kRight = 770;                     // plot area of both panels
constexpr double kTrajectoryTop = 60, kTrajectoryBottom = 560;
constexpr double kTimeTop = 640, kTimeBottom = 850;
// The limit panels of a fastest timing, below the time panel, on a taller page.
constexpr double kLimitsHeight = 1410;
constexpr double kSpeedLimitTop = 930, kSpeedLimitBottom = 1120;
constexpr double kAccelerationLimitTop = 1180, kAccelerationLimitBottom = 1360;
constexpr int kDenseIntervals = 600;  // polyline samples of the path and of the curves
constexpr double kBallRadius = 4;

const char* const kPathColour = "#222222";
const char* const kBallColour = "#d0d0d0";
const char* const kVelocityColour = "#ff8c00";      // bright
const char* const kAccelerationColour = "#1a237e";  // dark
const char* const kAngularColour = "#8e24aa";
const char* const kLimitColour = "#c62828";
const char* const kAxisColours[3] = {"#d62728", "#2ca02c", "#1f77b4"};

// Fixed-point text; -0.00 is written 0.00 so that output does not depend on rounding noise.
std::string fixed(double value, int decimals = 2) {
    const double scale = std::pow(10.0, decimals);
    double rounded = std::round(value * scale) / scale;
    if (rounded == 0 || !std::isfinite(rounded)) rounded = 0;
    // Room for any double: up to 309 digits before the point.
    std::string text(static_cast<std::size_t>(320 + std::max(decimals, 0)), '\0');
    const auto result = std::to_chars(text.data(), text.data() + text.size(), rounded, std::chars_format::fixed, decimals);
    text.resize(static_cast<std::size_t>(result.ptr - text.data()));
    return text;
}

std::string xml_escape(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

// Four significant digits, for labels.
std::string short_number(double value) {
    char buffer[kMaxNumberChars];
    return std::string(buffer, write_number(buffer, value, 4));
}

// "1/12" for the reciprocal of a whole number, else the shortest number.
std::string scale_text(double scale) {
    if (scale > 0) {
        const double n = std::round(1 / scale);
        if (n >= 1 && n < 1e6 && std::fabs(1 / n - scale) <= 1e-12 * scale) return "1/" + fixed(n, 0);
    }
    return number_text(scale);
}

// A tick spacing of 1, 2 or 5 times a power of ten giving about `target` ticks over range.
double tick_step(double range, int target) {
    const double raw = range / target;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (const double m : {1.0, 2.0, 5.0, 10.0})
        if (m * power >= raw) return m * power;
    return 10 * power;
}

int tick_decimals(double step) { return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9))); }

// A tick's label: fixed-point with the step's decimals, or, where that would take more than 17
// digits on either side of the point, the value with just the digits that tell it from the
// next tick (1e-101 steps, 1e140 values).
std::string tick_label(double value, double step) {
    const int decimals = tick_decimals(step);
    if (decimals <= 17 && std::abs(value) < 1e17) return fixed(value, decimals);
    if (value == 0) return "0";
    const double digits = std::floor(std::log10(std::abs(value))) - std::floor(std::log10(step) + 1e-9) + 1;
    char buffer[kMaxNumberChars];
    return std::string(buffer, write_number(buffer, value, static_cast<int>(std::clamp(digits, 1.0, 17.0))));
}

// At most this many ticks on an axis: k + 1 == k once k passes 2^53 (a far offset against a
// small range), which would never end the loop.
constexpr int kMaxTicks = 100;

struct Point2 {
    double u = 0, v = 0;
};

// The projection of a world point on the view's plane (u right, v up).
Point2 project(const Vec3& p, PlotView view) {
    switch (view) {
        case PlotView::xz: return {p.x, p.z};
        case PlotView::yz: return {p.y, p.z};
        case PlotView::iso: {
            const double c = std::sqrt(3.0) / 2;
            return {(p.x - p.y) * c, p.z + (p.x + p.y) / 2};
        }
        default: return {p.x, p.y};
    }
}

struct Window {
    double t0 = 0, t1 = 0;
};

Window window_of(const PlotSubject& subject, const PlotOptions& o) {
    const TimeWindow w = checked_window(subject.range, subject.range_name, o.from, o.to);
    return {w.t0, w.t1};
}

std::vector<double> dense_times(const Window& w) {
    std::vector<double> times;
    for (int i = 0; i <= kDenseIntervals; ++i) times.push_back(w.t0 + (w.t1 - w.t0) * i / kDenseIntervals);
    return times;
}

// Maps data coordinates on a rectangle of the page.
struct Frame {
    double u0 = 0, u1 = 1, v0 = 0, v1 = 1;             // visible data range
    double left = 0, right = 1, top = 0, bottom = 1;  // page rectangle
    double x(double u) const { return left + (u - u0) / (u1 - u0) * (right - left); }
    double y(double v) const { return bottom - (v - v0) / (v1 - v0) * (bottom - top); }
};

void axis_ticks(std::ostream& out, const Frame& f, const std::string& u_label, const std::string& v_label, bool grid) {
    const double su = tick_step(f.u1 - f.u0, 8), sv = tick_step(f.v1 - f.v0, 6);
    out << "<g class=\"axes\" stroke=\"#000000\" stroke-width=\"1\" fill=\"none\">\n";
    out << "<rect x=\"" << fixed(f.left) << "\" y=\"" << fixed(f.top) << "\" width=\"" << fixed(f.right - f.left)
        << "\" height=\"" << fixed(f.bottom - f.top) << "\"/>\n";
    out << "</g>\n<g class=\"ticks\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#000000\">\n";
    int ticks = 0;
    for (double k = std::ceil(f.u0 / su - 1e-9); k * su <= f.u1 + 1e-9 * su && ticks < kMaxTicks; ++k, ++ticks) {
        const double x = f.x(k * su);
        if (grid) out << "<line x1=\"" << fixed(x) << "\" y1=\"" << fixed(f.top) << "\" x2=\"" << fixed(x) << "\" y2=\"" << fixed(f.bottom) << "\" stroke=\"#e8e8e8\"/>\n";
        out << "<line x1=\"" << fixed(x) << "\" y1=\"" << fixed(f.bottom) << "\" x2=\"" << fixed(x) << "\" y2=\"" << fixed(f.bottom + 5) << "\" stroke=\"#000000\"/>\n";
        out << "<text x=\"" << fixed(x) << "\" y=\"" << fixed(f.bottom + 18) << "\" text-anchor=\"middle\">" << tick_label(k * su, su) << "</text>\n";
    }
    ticks = 0;
    for (double k = std::ceil(f.v0 / sv - 1e-9); k * sv <= f.v1 + 1e-9 * sv && ticks < kMaxTicks; ++k, ++ticks) {
        const double y = f.y(k * sv);
        if (grid) out << "<line x1=\"" << fixed(f.left) << "\" y1=\"" << fixed(y) << "\" x2=\"" << fixed(f.right) << "\" y2=\"" << fixed(y) << "\" stroke=\"#e8e8e8\"/>\n";
        out << "<line x1=\"" << fixed(f.left - 5) << "\" y1=\"" << fixed(y) << "\" x2=\"" << fixed(f.left) << "\" y2=\"" << fixed(y) << "\" stroke=\"#000000\"/>\n";
        out << "<text x=\"" << fixed(f.left - 8) << "\" y=\"" << fixed(y + 4) << "\" text-anchor=\"end\">" << tick_label(k * sv, sv) << "</text>\n";
    }
    out << "<text x=\"" << fixed((f.left + f.right) / 2) << "\" y=\"" << fixed(f.bottom + 34) << "\" text-anchor=\"middle\" font-size=\"13\">" << u_label << "</text>\n";
    out << "<text x=\"" << fixed(f.left - 52) << "\" y=\"" << fixed((f.top + f.bottom) / 2) << "\" text-anchor=\"middle\" font-size=\"13\" transform=\"rotate(-90 " << fixed(f.left - 52) << ' ' << fixed((f.top + f.bottom) / 2) << ")\">" << v_label << "</text>\n";
    out << "</g>\n";
}

void polyline(std::ostream& out, const std::vector<Point2>& page, const char* cls, const char* colour, double width,
              const char* extra = "") {
    out << "<polyline class=\"" << cls << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << fixed(width) << '"' << extra << " points=\"";
    for (std::size_t i = 0; i < page.size(); ++i) out << (i ? " " : "") << fixed(page[i].u) << ',' << fixed(page[i].v);
    out << "\"/>\n";
}

void arrow(std::ostream& out, const char* cls, const char* colour, const char* marker, double x0, double y0, double x1,
           double y1) {
    if (std::hypot(x1 - x0, y1 - y0) < 0.5) return;  // a zero vector has no direction to draw
    out << "<line class=\"" << cls << "\" x1=\"" << fixed(x0) << "\" y1=\"" << fixed(y0) << "\" x2=\"" << fixed(x1)
        << "\" y2=\"" << fixed(y1) << "\" stroke=\"" << colour << "\" stroke-width=\"1.5\" marker-end=\"url(#" << marker << ")\"/>\n";
}

const char* view_name(PlotView view) {
    switch (view) {
        case PlotView::xz: return "xz";
        case PlotView::yz: return "yz";
        case PlotView::iso: return "iso";
        default: return "xy";
    }
}


// One limit panel: a quantity of the motion over the window against its limits, each a
// dashed horizontal line; per-axis limits with the axis' |component| as a thin curve.
struct LimitCurve {
    std::string name;                        // in the legend
    std::optional<double> limit;             // its line, when given
    std::function<double(const State&)> f;   // the quantity
    const char* colour;
    double width;
};

void limit_panel(std::ostream& out, const char* cls, const std::vector<State>& states, const Window& w, double top,
                 double bottom, const std::string& label, const std::vector<LimitCurve>& curves) {
    double highest = 0;
    for (const LimitCurve& c : curves) {
        if (c.limit) highest = std::max(highest, *c.limit);
        for (const State& s : states) highest = std::max(highest, c.f(s));
    }
    if (!(highest > 0) || !std::isfinite(highest)) highest = 1;
    Frame f;
    f.left = kLeft; f.right = kRight; f.top = top; f.bottom = bottom;
    f.u0 = w.t0; f.u1 = w.t1 > w.t0 ? w.t1 : w.t0 + 1;
    f.v0 = 0; f.v1 = highest * 1.08;
    out << "<g class=\"" << cls << "\">\n";
    axis_ticks(out, f, "t [s]", label, true);
    for (const LimitCurve& c : curves) {
        std::vector<Point2> page;
        for (const State& s : states) page.push_back({f.x(s.time), f.y(c.f(s))});
        polyline(out, page, "limited", c.colour, c.width);
        if (c.limit) {
            out << "<line class=\"limit\" x1=\"" << fixed(f.left) << "\" y1=\"" << fixed(f.y(*c.limit)) << "\" x2=\""
                << fixed(f.right) << "\" y2=\"" << fixed(f.y(*c.limit)) << "\" stroke=\"" << c.colour
                << "\" stroke-width=\"1.5\" stroke-dasharray=\"6,3\"/>\n";
        }
    }
    const double kx = kRight - 235, ky = top + 10;
    out << "<g class=\"legend\" font-family=\"sans-serif\" font-size=\"12\">\n";
    out << "<rect x=\"" << fixed(kx) << "\" y=\"" << fixed(ky) << "\" width=\"225\" height=\""
        << fixed(static_cast<double>(curves.size()) * 18 + 8) << "\" fill=\"#ffffff\" fill-opacity=\"0.85\" stroke=\"#888888\"/>\n";
    for (std::size_t row = 0; row < curves.size(); ++row) {
        const LimitCurve& c = curves[row];
        const double y = ky + 14 + 18 * static_cast<double>(row);
        out << "<line x1=\"" << fixed(kx + 8) << "\" y1=\"" << fixed(y) << "\" x2=\"" << fixed(kx + 38) << "\" y2=\"" << fixed(y)
            << "\" stroke=\"" << c.colour << "\" stroke-width=\"2\"/>\n";
        out << "<text x=\"" << fixed(kx + 46) << "\" y=\"" << fixed(y + 4) << "\">" << xml_escape(c.name)
            << (c.limit ? ", limit " + xml_escape(short_number(*c.limit)) + " dashed" : std::string()) << "</text>\n";
    }
    out << "</g>\n</g>\n";
}

// The two limit panels: the states of `at` over the window (within `range`) against the limits.
void limit_panels(std::ostream& out, const std::function<State(double)>& at, const TimeWindow& range,
                  const FastestSpec& limits, const Window& w, const std::string& unit) {
    std::vector<State> states;
    for (const double t : dense_times(w)) {
        if (t >= range.t0 && t <= range.t1) states.push_back(at(t));
    }
    const char* axis_names[3] = {"x", "y", "z"};
    std::vector<LimitCurve> speeds{{"speed |v|", limits.max_speed, [](const State& s) { return norm(s.velocity); }, kVelocityColour, 2}};
    std::vector<LimitCurve> accelerations{
        {"|a|", limits.max_acceleration, [](const State& s) { return norm(s.acceleration); }, kAccelerationColour, 2}};
    for (int i = 0; i < 3; ++i) {
        const auto part = [i](const Vec3& v) { return std::abs(i == 0 ? v.x : i == 1 ? v.y : v.z); };
        if (limits.axis_speed) {
            speeds.push_back({std::string("|v_") + axis_names[i] + "|", (*limits.axis_speed)[i],
                              [part](const State& s) { return part(s.velocity); }, kAxisColours[i], 1});
        }
        if (limits.axis_acceleration) {
            accelerations.push_back({std::string("|a_") + axis_names[i] + "|", (*limits.axis_acceleration)[i],
                                     [part](const State& s) { return part(s.acceleration); }, kAxisColours[i], 1});
        }
    }
    limit_panel(out, "speed-limits", states, w, kSpeedLimitTop, kSpeedLimitBottom, "speed [" + unit + "/s]", speeds);
    limit_panel(out, "acceleration-limits", states, w, kAccelerationLimitTop, kAccelerationLimitBottom,
                "acceleration [" + unit + "/s²]", accelerations);
}

}  // namespace

PlotSubject plot_subject(const Motion& motion) {
    return {motion.name(), motion.length_unit(), {motion.start_time(), motion.end_time()}, "the motion's",
            [&motion](double t) { return motion.at(t); }, motion.fastest_limits() ? &motion : nullptr};
}

PlotSubject plot_subject(const Scene& scene, std::size_t i) {
    if (i >= scene.size()) throw std::invalid_argument("plot_subject: no body " + std::to_string(i));
    if (!scene.has_bodies()) return plot_subject(scene.body(0).motion);  // a single-body spec: its motion
    scene.prepare();
    // Room for every body's state, made once and shared by the subject's copies.
    auto states = std::make_shared<std::vector<State>>(scene.size());
    return {scene.name() + ", body " + scene.body(i).name, scene.length_unit(), scene.time_range(), "the scene's",
            [&scene, states, i](double t) {
                scene.at(t, *states);
                return (*states)[i];
            },
            scene.body(i).motion.fastest_limits() ? &scene.body(i).motion : nullptr};
}

std::vector<double> plot_ball_times(const Motion& motion, const PlotOptions& o) {
    return plot_ball_times(plot_subject(motion), o);
}
PlotView resolved_plot_view(const Motion& motion, const PlotOptions& o) {
    return resolved_plot_view(plot_subject(motion), o);
}
void write_svg_plot(std::ostream& out, const Motion& motion, const PlotOptions& o) {
    write_svg_plot(out, plot_subject(motion), o);
}

std::vector<double> plot_ball_times(const PlotSubject& subject, const PlotOptions& o) {
    const Window w = window_of(subject, o);
    const double dt = o.dt.value_or((w.t1 - w.t0) / 24);
    if (o.dt && (!(dt > 0) || !std::isfinite(dt))) throw ArgumentError({parameter("dt"), " must be a positive number"});
    if (!(dt > 0)) return {w.t0};  // an empty window: one ball
    // Counted here, on purpose, not by SampleTimes::every: its end rule (t1 itself when within
    // 1e-9 dt of a step) would add a ball or move the last one for some windows, so figures
    // would change. The plot keeps its rule: within 1e-12 relative, the last ball at min(t1, ...).
    const double count = std::floor((w.t1 - w.t0) / dt * (1 + 1e-12)) + 1;
    if (!(count <= static_cast<double>(kMaxPlotBalls))) {
        throw ArgumentError({parameter("dt"), " " + number_text(dt) + " gives " + number_text(count) +
                                                  " balls, above the limit of " + std::to_string(kMaxPlotBalls)});
    }
    std::vector<double> times;
    for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) times.push_back(std::min(w.t1, w.t0 + static_cast<double>(k) * dt));
    return times;
}

PlotView resolved_plot_view(const PlotSubject& subject, const PlotOptions& o) {
    if (o.view != PlotView::automatic) return o.view;
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const double t : dense_times(window_of(subject, o))) {
        const Vec3 p = subject.at(t).position;
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    const Vec3 range = hi - lo;
    // Drop the axis of smallest range; on a tie z goes first, then y.
    if (range.z <= range.x && range.z <= range.y) return PlotView::xy;
    if (range.y <= range.x) return PlotView::xz;
    return PlotView::yz;
}

void write_svg_plot(std::ostream& out, const PlotSubject& subject, const PlotOptions& o) {
    for (const auto& [limit, name] : {std::pair{o.max_speed, "max_speed"}, std::pair{o.max_acceleration, "max_acceleration"}}) {
        if (limit && (!(*limit > 0) || !std::isfinite(*limit))) throw ArgumentError({parameter(name), " must be a positive finite number"});
    }
    for (const double s : {o.scale_velocity, o.scale_acceleration})
        if (!(s >= 0) || !std::isfinite(s)) {
            throw ArgumentError({parameter("scale_velocity"), " and ", parameter("scale_acceleration"),
                                 " must be finite and not negative"});
        }
    const Window w = window_of(subject, o);
    const std::vector<double> balls = plot_ball_times(subject, o);
    const PlotView view = resolved_plot_view(subject, o);
    const std::vector<double> dense = dense_times(w);

    std::vector<State> dense_states, ball_states;
    for (const double t : dense) dense_states.push_back(subject.at(t));
    for (const double t : balls) ball_states.push_back(subject.at(t));

    // The trajectory frame: equal scales on both axes, holding the path and the arrow tips.
    double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
    const auto extend = [&](const Vec3& p) {
        const Point2 q = project(p, view);
        u0 = std::min(u0, q.u); u1 = std::max(u1, q.u);
        v0 = std::min(v0, q.v); v1 = std::max(v1, q.v);
    };
    for (const State& s : dense_states) extend(s.position);
    for (const State& s : ball_states) {
        extend(s.position + s.velocity * o.scale_velocity);
        extend(s.position + s.acceleration * o.scale_acceleration);
    }
    double span = std::max(u1 - u0, v1 - v0);
    // A point-like trajectory gets a unit frame; "point-like" is relative to where it is, so
    // that a path of 1e-20 length units still fills the frame.
    const double magnitude = std::max({std::abs(u0), std::abs(u1), std::abs(v0), std::abs(v1)});
    if (!(span > std::min(1e-12, 1e-12 * magnitude))) span = 1;
    span *= 1.08;  // a margin around the data
    Frame traj;
    traj.left = kLeft; traj.right = kRight; traj.top = kTrajectoryTop; traj.bottom = kTrajectoryBottom;
    const double per_unit = std::min((traj.right - traj.left), (traj.bottom - traj.top)) / span;
    const double cu = (u0 + u1) / 2, cv = (v0 + v1) / 2;
    traj.u0 = cu - (traj.right - traj.left) / 2 / per_unit; traj.u1 = cu + (traj.right - traj.left) / 2 / per_unit;
    traj.v0 = cv - (traj.bottom - traj.top) / 2 / per_unit; traj.v1 = cv + (traj.bottom - traj.top) / 2 / per_unit;
    const auto page = [&](const Vec3& p) { const Point2 q = project(p, view); return Point2{traj.x(q.u), traj.y(q.v)}; };

    // The time frame.
    double top_value = 0, omega_max = 0;
    for (const State& s : dense_states) {
        top_value = std::max({top_value, norm(s.velocity), norm(s.acceleration)});
        omega_max = std::max(omega_max, norm(s.angular_velocity));
    }
    const bool turns = omega_max > 1e-12;  // rotation none and fixed give omega = 0
    top_value = std::max(top_value, omega_max);
    if (!(top_value > 0)) top_value = 1;
    Frame time;
    time.left = kLeft; time.right = kRight; time.top = kTimeTop; time.bottom = kTimeBottom;
    time.u0 = w.t0; time.u1 = w.t1 > w.t0 ? w.t1 : w.t0 + 1;
    time.v0 = 0; time.v1 = top_value * 1.08;

    // Labels in the spec's length unit (units.length) and seconds.
    const std::string unit(length_unit_name(subject.length_unit));
    const std::string label_u = std::string(view == PlotView::yz ? "y" : view == PlotView::iso ? "iso: (x - y) cos 30°" : "x") + " [" + unit + "]";
    const std::string label_v = std::string(view == PlotView::xy ? "y" : view == PlotView::iso ? "iso: z + (x + y) / 2" : "z") + " [" + unit + "]";

    // The limits to draw: the fastest timing's, with those of the options put in.
    std::optional<FastestSpec> limits;
    if (subject.limited) limits = *subject.limited->fastest_limits();
    if (o.max_speed || o.max_acceleration) {
        if (!limits) limits.emplace();
        if (o.max_speed) limits->max_speed = o.max_speed;
        if (o.max_acceleration) limits->max_acceleration = o.max_acceleration;
    }
    const double height = limits ? kLimitsHeight : kHeight;
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << fixed(kWidth, 0) << "\" height=\""
        << fixed(height, 0) << "\" viewBox=\"0 0 " << fixed(kWidth, 0) << ' ' << fixed(height, 0) << "\">\n";
    out << "<title>scriptmotion plot: " << xml_escape(subject.name) << "</title>\n";
    out << "<defs>\n";
    for (const auto& [id, colour] : {std::array<const char*, 2>{"head-v", kVelocityColour}, std::array<const char*, 2>{"head-a", kAccelerationColour}}) {
        out << "<marker id=\"" << id << "\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" markerWidth=\"7\" markerHeight=\"7\" "
            << "markerUnits=\"userSpaceOnUse\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"" << colour << "\"/></marker>\n";
    }
    out << "</defs>\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
    out << "<text x=\"" << fixed(kWidth / 2) << "\" y=\"28\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"16\">"
        << xml_escape(subject.name) << ": view " << view_name(view) << ", t = " << xml_escape(number_text(w.t0)) << " .. "
        << xml_escape(number_text(w.t1)) << " s, a ball every " << short_number(balls.size() > 1 ? balls[1] - balls[0] : 0)
        << " s</text>\n";

    // Panel 1: the trajectory.
    out << "<g class=\"trajectory\">\n";
    axis_ticks(out, traj, label_u, label_v, true);
    std::vector<Point2> path_page;
    for (const State& s : dense_states) path_page.push_back(page(s.position));
    polyline(out, path_page, "path", kPathColour, 1.2);
    out << "<g class=\"acceleration\">\n";
    for (const State& s : ball_states) {
        const Point2 a = page(s.position), b = page(s.position + s.acceleration * o.scale_acceleration);
        arrow(out, "acceleration", kAccelerationColour, "head-a", a.u, a.v, b.u, b.v);
    }
    out << "</g>\n<g class=\"velocity\">\n";
    for (const State& s : ball_states) {
        const Point2 a = page(s.position), b = page(s.position + s.velocity * o.scale_velocity);
        arrow(out, "velocity", kVelocityColour, "head-v", a.u, a.v, b.u, b.v);
    }
    out << "</g>\n<g class=\"balls\" fill=\"" << kBallColour << "\" stroke=\"#000000\" stroke-width=\"1\">\n";
    for (const State& s : ball_states) {
        const Point2 p = page(s.position);
        out << "<circle class=\"ball\" cx=\"" << fixed(p.u) << "\" cy=\"" << fixed(p.v) << "\" r=\"" << fixed(kBallRadius) << "\"/>\n";
    }
    out << "</g>\n";
    // Small body axes (x red, y green, z blue) at the balls when the body is not in the
    // identity orientation somewhere: how it turns along the path.
    bool oriented = turns;
    for (const State& s : ball_states) oriented = oriented || !(s.orientation == Quat{1, 0, 0, 0});
    if (oriented) {
        const double length = 0.04 * span;
        out << "<g class=\"body-axes\" stroke-width=\"1.5\">\n";
        for (const State& s : ball_states) {
            const Point2 a = page(s.position);
            const std::array<std::pair<Vec3, const char*>, 3> axes{{{{1, 0, 0}, "#d62728"}, {{0, 1, 0}, "#2ca02c"}, {{0, 0, 1}, "#1f77b4"}}};
            for (const auto& [axis, colour] : axes) {
                const Point2 b = page(s.position + rotate(s.orientation, axis) * length);
                out << "<line class=\"body-axis\" x1=\"" << fixed(a.u) << "\" y1=\"" << fixed(a.v) << "\" x2=\"" << fixed(b.u)
                    << "\" y2=\"" << fixed(b.v) << "\" stroke=\"" << colour << "\"/>\n";
            }
        }
        out << "</g>\n";
    }
    // Legend, top left of the panel.
    const double lx = kLeft + 10, ly = kTrajectoryTop + 10;
    const int rows = 4;
    out << "<g class=\"legend\" font-family=\"sans-serif\" font-size=\"12\">\n";
    out << "<rect x=\"" << fixed(lx) << "\" y=\"" << fixed(ly) << "\" width=\"230\" height=\"" << fixed(rows * 18 + 8)
        << "\" fill=\"#ffffff\" fill-opacity=\"0.85\" stroke=\"#888888\"/>\n";
    out << "<line x1=\"" << fixed(lx + 8) << "\" y1=\"" << fixed(ly + 14) << "\" x2=\"" << fixed(lx + 38) << "\" y2=\"" << fixed(ly + 14) << "\" stroke=\"" << kPathColour << "\" stroke-width=\"1.2\"/>\n";
    out << "<text x=\"" << fixed(lx + 46) << "\" y=\"" << fixed(ly + 18) << "\">path r(t)</text>\n";
    out << "<circle cx=\"" << fixed(lx + 23) << "\" cy=\"" << fixed(ly + 32) << "\" r=\"" << fixed(kBallRadius) << "\" fill=\"" << kBallColour << "\" stroke=\"#000000\"/>\n";
    out << "<text x=\"" << fixed(lx + 46) << "\" y=\"" << fixed(ly + 36) << "\">position every " << short_number(balls.size() > 1 ? balls[1] - balls[0] : 0) << " s</text>\n";
    arrow(out, "legend-velocity", kVelocityColour, "head-v", lx + 8, ly + 50, lx + 38, ly + 50);
    out << "<text x=\"" << fixed(lx + 46) << "\" y=\"" << fixed(ly + 54) << "\">velocity v × " << scale_text(o.scale_velocity) << " s</text>\n";
    arrow(out, "legend-acceleration", kAccelerationColour, "head-a", lx + 8, ly + 68, lx + 38, ly + 68);
    out << "<text x=\"" << fixed(lx + 46) << "\" y=\"" << fixed(ly + 72) << "\">acceleration a × " << scale_text(o.scale_acceleration) << " s²</text>\n";
    out << "</g>\n</g>\n";

    // Panel 2: |v|, |a| and |omega| over time.
    out << "<g class=\"time\">\n";
    const std::string rates = "|v| [" + unit + "/s], |a| [" + unit + "/s²]";
    axis_ticks(out, time, "t [s]", turns ? rates + ", |ω| [rad/s]" : rates, true);
    std::vector<Point2> speed, accel, omega;
    for (const State& s : dense_states) {
        speed.push_back({time.x(s.time), time.y(norm(s.velocity))});
        accel.push_back({time.x(s.time), time.y(norm(s.acceleration))});
        omega.push_back({time.x(s.time), time.y(norm(s.angular_velocity))});
    }
    polyline(out, speed, "speed", kVelocityColour, 2);
    polyline(out, accel, "acceleration-magnitude", kAccelerationColour, 2);
    if (turns) polyline(out, omega, "angular-speed", kAngularColour, 2, " stroke-dasharray=\"6,3\"");
    const double kx = kRight - 175, ky = kTimeTop + 10;
    out << "<g class=\"legend\" font-family=\"sans-serif\" font-size=\"12\">\n";
    out << "<rect x=\"" << fixed(kx) << "\" y=\"" << fixed(ky) << "\" width=\"165\" height=\"" << fixed((turns ? 3 : 2) * 18 + 8)
        << "\" fill=\"#ffffff\" fill-opacity=\"0.85\" stroke=\"#888888\"/>\n";
    const auto key = [&](int row, const char* colour, const char* text, const char* extra) {
        const double y = ky + 14 + 18 * row;
        out << "<line x1=\"" << fixed(kx + 8) << "\" y1=\"" << fixed(y) << "\" x2=\"" << fixed(kx + 38) << "\" y2=\"" << fixed(y)
            << "\" stroke=\"" << colour << "\" stroke-width=\"2\"" << extra << "/>\n";
        out << "<text x=\"" << fixed(kx + 46) << "\" y=\"" << fixed(y + 4) << "\">" << text << "</text>\n";
    };
    key(0, kVelocityColour, "speed |v|", "");
    key(1, kAccelerationColour, "|a|", "");
    if (turns) key(2, kAngularColour, "angular speed |ω|", " stroke-dasharray=\"6,3\"");
    out << "</g>\n</g>\n";
    if (subject.limited) {
        const Motion& m = *subject.limited;
        limit_panels(out, [&m](double t) { return m.at(t); }, m.time_range(), *limits, w, unit);
    } else if (limits) {
        limit_panels(out, subject.at, subject.range, *limits, w, unit);
    }
    out << "</svg>\n";
}

}  // namespace scriptmotion
