// `scriptmotion plot`: exit statuses, one ball per sample, determinism, the golden figure
// tests/golden/plot_02.svg (scripts/update-plots), and balls placed where eval says.

#include "test_support.hpp"

#include <scriptmotion/output/svg_plot.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>

using namespace scriptmotion::test;
namespace fs = std::filesystem;

namespace {

std::string example(const std::string& name) {
    return "'" + (fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "examples" / name).string() + "'";
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

// The centres of the balls, in document order.
std::vector<std::array<double, 2>> ball_centres(const std::string& svg) {
    std::vector<std::array<double, 2>> centres;
    const std::regex ball("<circle class=\"ball\" cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\"");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), ball); it != std::sregex_iterator(); ++it)
        centres.push_back({std::stod((*it)[1]), std::stod((*it)[2])});
    return centres;
}

}  // namespace

TEST_CASE("plot: writes an SVG with one ball per sample") {
    const ScratchDir scratch("plot");
    const fs::path& dir = scratch.path;
    const struct {
        std::string options;
        std::size_t balls;
    } cases[] = {
        {"", 25},                       // default: duration / 24
        {"--dt 0.5", 9},                // 02 lasts 4 T: t = 0, 0.5, ..., 4
        {"--dt 0.3", 14},               // 0 .. 3.9, the end not on a step
        {"--from 1 --to 3 --dt 1", 3},
        {"--view iso --scale-v 0.5 --scale-a 0", 25},
    };
    for (const auto& c : cases) {
        CAPTURE(c.options);
        const fs::path out = dir / "out.svg";
        const CommandResult r = run_cli("plot " + example("02_simple_ease_in_out.yaml") + " " + c.options + " -o '" + out.string() + "'");
        REQUIRE(r.status == 0);
        CHECK(r.err.empty());
        const std::string svg = read_file(out);
        CHECK(svg.rfind("<svg", 0) == 0);
        CHECK(svg.find("</svg>") != std::string::npos);
        CHECK(count(svg, "class=\"ball\"") == c.balls);
        CHECK(svg.find("angular-speed") == std::string::npos);  // 02 does not turn
    }
}

TEST_CASE("plot: a turning body gets the angular speed curve") {
    const CommandResult r = run_cli("plot " + example("11_rotation_through_keys.yaml"));
    REQUIRE(r.status == 0);
    CHECK(r.out.find("class=\"angular-speed\"") != std::string::npos);
}

TEST_CASE("plot: the same input gives byte-identical output twice") {
    for (const char* spec : {"01_simple_constant_speed.yaml", "10_follow_path_helix.yaml"}) {
        const CommandResult a = run_cli(std::string("plot ") + example(spec));
        const CommandResult b = run_cli(std::string("plot ") + example(spec));
        REQUIRE(a.status == 0);
        CHECK(a.out == b.out);
    }
}

TEST_CASE("plot: example 02 reproduces tests/golden/plot_02.svg") {
    const fs::path golden = fs::path(SCRIPTMOTION_SOURCE_DIR) / "tests" / "golden" / "plot_02.svg";
    REQUIRE_MESSAGE(fs::exists(golden), "missing " << golden.string() << ": run scripts/update-plots");
    const CommandResult r = run_cli("plot " + example("02_simple_ease_in_out.yaml"));
    REQUIRE(r.status == 0);
    CHECK_MESSAGE(r.out == read_file(golden), "the figure changed: check it, then run scripts/update-plots");
}

TEST_CASE("plot: the balls are where eval puts the body") {
    // Independent of the golden file: the xy view is an affine map with equal scales and y down.
    const CommandResult plot = run_cli("plot " + example("02_simple_ease_in_out.yaml") + " --dt 0.5 --view xy");
    const CommandResult eval = run_cli("eval " + example("02_simple_ease_in_out.yaml") + " --dt 0.5 --columns px,py");
    REQUIRE(plot.status == 0);
    REQUIRE(eval.status == 0);
    const auto centres = ball_centres(plot.out);
    const auto rows = csv_numbers(eval.out);
    REQUIRE(centres.size() == rows.size());
    const std::size_t last = rows.size() - 1;
    const double k = (centres[last][0] - centres[0][0]) / (rows[last][0] - rows[0][0]);
    CHECK(k > 0);
    CHECK((centres[0][1] - centres[last][1]) / (rows[last][1] - rows[0][1]) == doctest::Approx(k).epsilon(0.01));
    for (std::size_t i = 0; i < rows.size(); ++i) {
        CAPTURE(i);
        CHECK(std::fabs(centres[i][0] - (centres[0][0] + k * (rows[i][0] - rows[0][0]))) < 0.02);
        CHECK(std::fabs(centres[i][1] - (centres[0][1] - k * (rows[i][1] - rows[0][1]))) < 0.02);
    }
}

TEST_CASE("plot: automatic view drops the axis of smallest range") {
    const auto motion = motion_from_yaml("scriptmotion: 1\npath: {bspline: {degree: 2, points: [[0, 0, 0], [0.5, 2.5, 1.5], [1, 5, 3]]}}\n"
                                         "timing: {constant_speed: {start: 0, duration: 1}}\n");
    CHECK(scriptmotion::resolved_plot_view(motion, {}) == scriptmotion::PlotView::yz);
    scriptmotion::PlotOptions iso;
    iso.view = scriptmotion::PlotView::iso;
    CHECK(scriptmotion::resolved_plot_view(motion, iso) == scriptmotion::PlotView::iso);
}

TEST_CASE("plot: bad options exit 2 and write nothing") {
    const ScratchDir scratch("plot-bad");
    const fs::path& dir = scratch.path;
    const fs::path out = dir / "out.svg";
    for (const char* options : {"--dt 0", "--dt -1", "--dt 1e-9", "--view top", "--scale-v -1", "--scale-a nan",
                                "--from 5", "--from 3 --to 1", "--to -1", "--frobnicate"}) {
        CAPTURE(options);
        const CommandResult r = run_cli("plot " + example("02_simple_ease_in_out.yaml") + " " + options + " -o '" + out.string() + "'");
        CHECK(r.status == 2);
        CHECK(r.err.rfind("scriptmotion: error: ", 0) == 0);
        CHECK_FALSE(fs::exists(out));
    }
    CHECK(run_cli("plot").status == 2);
}

TEST_CASE("plot: a turning body gets its axes drawn at every ball, an unrotated one none") {
    const std::string dir = std::string(SCRIPTMOTION_SOURCE_DIR) + "/specs/examples/";
    const CommandResult turning = run_cli("plot '" + dir + "10_follow_path_helix.yaml' --dt 1");
    REQUIRE(turning.status == 0);
    std::size_t balls = 0, axes = 0;
    for (std::size_t at = 0; (at = turning.out.find("class=\"ball\"", at)) != std::string::npos; ++at) ++balls;
    for (std::size_t at = 0; (at = turning.out.find("class=\"body-axis\"", at)) != std::string::npos; ++at) ++axes;
    CHECK(balls == 9);
    CHECK(axes == 3 * balls);
    const CommandResult still = run_cli("plot '" + dir + "02_simple_ease_in_out.yaml'");
    CHECK(still.out.find("body-axis") == std::string::npos);
}

namespace {

// The smallest y (the highest point on the page) of the first polyline of class `cls` after
// the group `group`, and the y of that group's first limit line.
std::array<double, 2> panel_top_and_limit(const std::string& svg, const std::string& group) {
    const std::size_t at = svg.find("<g class=\"" + group + "\">");
    REQUIRE(at != std::string::npos);
    const std::size_t points = svg.find("points=\"", svg.find("class=\"limited\"", at)) + 8;
    std::istringstream in(svg.substr(points, svg.find('"', points) - points));
    double top = 1e300, x, y;
    char comma;
    while (in >> x >> comma >> y) top = std::min(top, y);
    const std::size_t limit = svg.find("<line class=\"limit\"", at);
    const std::size_t y1 = svg.find("y1=\"", limit) + 4;
    return {top, std::stod(svg.substr(y1))};
}

}  // namespace

TEST_CASE("plot: a fastest timing's limit panels show |v| and |a| reaching their limits; --max-speed draws them for any spec") {
    using namespace scriptmotion;
    const Motion feeder = motion_from_yaml(read_file(fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "fastest" / "feeder_fastest.yaml"));
    std::ostringstream out;
    write_svg_plot(out, feeder, PlotOptions{});
    const std::string svg = out.str();
    CHECK(svg.find("height=\"1410\"") != std::string::npos);
    // The speed and |a| curves touch their dashed limits (to a page unit: 601 samples).
    for (const char* group : {"speed-limits", "acceleration-limits"}) {
        CAPTURE(group);
        const auto [top, limit] = panel_top_and_limit(svg, group);
        CHECK(std::abs(top - limit) <= 1.0);
    }
    // Another timing: no limit panels unless asked; asked, example 02's speed passes 1.2.
    const Motion ease = motion_from_yaml(read_file(fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "examples" / "02_simple_ease_in_out.yaml"));
    std::ostringstream plain, limited;
    write_svg_plot(plain, ease, PlotOptions{});
    CHECK(plain.str().find("speed-limits") == std::string::npos);
    CHECK(plain.str().find("height=\"900\"") != std::string::npos);
    PlotOptions options;
    options.max_speed = 1.2;
    write_svg_plot(limited, ease, options);
    const auto [top, limit] = panel_top_and_limit(limited.str(), "speed-limits");
    CHECK(top < limit - 50);
    CHECK(limited.str().find("acceleration-limits") != std::string::npos);  // |a| drawn, no line
    options.max_speed = 0;
    std::ostringstream bad;
    CHECK_THROWS_AS(write_svg_plot(bad, ease, options), ArgumentError);
}
