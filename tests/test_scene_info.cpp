// `scriptmotion info`, `plot` and `validate` on a scene: each body's figures from its world
// states (checked against Scene::at on a fine grid), plot --body drawing the body's world
// positions, and the usage errors.

#include "test_support.hpp"

#include <scriptmotion/output/svg_plot.hpp>
#include <scriptmotion/summary/summary.hpp>
#include <scriptmotion/scene/scene.hpp>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <regex>
#include <sstream>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

// The issue's turntable rig, and a lamp carried by the table that aims at a fixed point.
const char* const kRig = R"(scriptmotion: 1
name: turntable_rig
bodies:
  table:
    path: {bspline: {points: [[0,0,0], [1,0,0], [2,0,0], [3,0,0]]}}
    timing: {constant_speed: {start: 0, duration: 4}}
    rotation:
      through: [{t: 0, axis: [0,0,1], angle_deg: 0}, {t: 2, axis: [0,0,1], angle_deg: 120},
                {t: 4, axis: [0,0,1], angle_deg: 240}]
  slider:
    parent: table
    path: {through: [[0.5,0,0.1], [0.2,0.3,0.1], [-0.2,0.1,0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
  camera:
    keys: [{t: 0, p: [5,5,2]}, {t: 2, p: [0,6,3]}, {t: 4, p: [-5,5,2]}]
    rotation:
      look_at: {body: slider, forward: [0,0,-1], up: [0,0,1]}
  lamp:
    parent: table
    keys: [{t: -1, p: [0,0,2]}, {t: 5, p: [0,0.5,2]}]
    rotation:
      look_at: {point: [1, 1, 0]}
)";

Scene rig() { return build_scene(parse_scene(kRig, "rig.yaml")); }

// The extremes of body i's world |v|, |a|, |omega|, |alpha| over n + 1 even samples of the
// scene's range, taken here independently of summarize's grid and refinement.
struct Sampled {
    double min_speed = INFINITY, max_speed = 0, max_acceleration = 0, max_angular_speed = 0, max_angular_acceleration = 0;
};
Sampled sampled(const Scene& scene, std::size_t i, int n) {
    Sampled s;
    std::vector<State> states(scene.size());
    for (int k = 0; k <= n; ++k) {
        scene.at(scene.start_time() + (scene.end_time() - scene.start_time()) * k / n, states);
        const State& b = states[i];
        s.min_speed = std::min(s.min_speed, norm(b.velocity));
        s.max_speed = std::max(s.max_speed, norm(b.velocity));
        s.max_acceleration = std::max(s.max_acceleration, norm(b.acceleration));
        s.max_angular_speed = std::max(s.max_angular_speed, norm(b.angular_velocity));
        s.max_angular_acceleration = std::max(s.max_angular_acceleration, norm(b.angular_acceleration));
    }
    return s;
}

// Body i's world state at t.
State world(const Scene& scene, std::size_t i, double t) {
    std::vector<State> states(scene.size());
    scene.at(t, states);
    return states[i];
}

// A reported extreme E {"value","t","position"} is attained: the body's world state at E.t has
// that value of the quantity and that position.
void check_attained(const Scene& scene, std::size_t i, const nlohmann::json& e, double (*quantity)(const State&)) {
    const State s = world(scene, i, e["t"].get<double>());
    CHECK(quantity(s) == doctest::Approx(e["value"].get<double>()).epsilon(1e-12));
    for (int c = 0; c < 3; ++c) {
        CHECK(e["position"][c].get<double>() == doctest::Approx(std::array{s.position.x, s.position.y, s.position.z}[c]).epsilon(1e-12));
    }
}

double speed(const State& s) { return norm(s.velocity); }
double acceleration(const State& s) { return norm(s.acceleration); }
double angular_speed(const State& s) { return norm(s.angular_velocity); }
double angular_acceleration(const State& s) { return norm(s.angular_acceleration); }

std::vector<std::array<double, 2>> ball_centres(const std::string& svg) {
    std::vector<std::array<double, 2>> centres;
    const std::regex ball("<circle class=\"ball\" cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\"");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), ball); it != std::sregex_iterator(); ++it)
        centres.push_back({std::stod((*it)[1]), std::stod((*it)[2])});
    return centres;
}

}  // namespace

TEST_CASE("scene info: --json gives each body's world figures, bounded below by a fine sampling and attained") {
    const Scene scene = rig();
    const CommandResult r = run_cli("info - --json", kRig);
    REQUIRE(r.status == 0);
    CHECK(r.err.empty());
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["scriptmotion"] == 1);
    CHECK(j["name"] == "turntable_rig");
    CHECK(j["t0"] == 0);  // the intersection: the lamp's [-1, 5] holds the others' [0, 4]
    CHECK(j["t1"] == 4);
    CHECK(j["length_unit"] == "m");
    REQUIRE(j["bodies"].size() == 4);
    const char* names[] = {"table", "slider", "camera", "lamp"};
    for (std::size_t i = 0; i < 4; ++i) {
        CAPTURE(names[i]);
        const auto& b = j["bodies"][i];
        CHECK(b["name"] == names[i]);
        CHECK(b["t0"] == 0);
        CHECK(b["t1"] == 4);
        CHECK(b["path_length"].get<double>() == scene.body(i).motion.path_length());
        const Sampled s = sampled(scene, i, 40000);
        const double slack = 1e-12;
        CHECK(b["max_speed"]["value"].get<double>() >= s.max_speed * (1 - slack));
        CHECK(b["min_speed"]["value"].get<double>() <= s.min_speed * (1 + slack));
        CHECK(b["max_acceleration"]["value"].get<double>() >= s.max_acceleration * (1 - slack));
        CHECK(b["max_angular_speed"]["value"].get<double>() >= s.max_angular_speed * (1 - slack));
        CHECK(b["max_angular_acceleration"]["value"].get<double>() >= s.max_angular_acceleration * (1 - slack));
        // ... and not far above it: the fine sampling comes within its spacing of the extreme.
        CHECK(b["max_speed"]["value"].get<double>() <= s.max_speed * (1 + 1e-4) + 1e-12);
        check_attained(scene, i, b["min_speed"], speed);
        check_attained(scene, i, b["max_speed"], speed);
        check_attained(scene, i, b["max_acceleration"], acceleration);
        check_attained(scene, i, b["max_angular_speed"], angular_speed);
        check_attained(scene, i, b["max_angular_acceleration"], angular_acceleration);
    }
    CHECK(j["bodies"][0]["parent"].is_null());
    CHECK(j["bodies"][0]["look_at"].is_null());
    CHECK(j["bodies"][1]["parent"] == "table");
    CHECK(j["bodies"][2]["parent"].is_null());
    CHECK(j["bodies"][2]["look_at"] == nlohmann::json::parse(R"({"body":"slider"})"));
    CHECK(j["bodies"][3]["parent"] == "table");
    CHECK(j["bodies"][3]["look_at"] == nlohmann::json::parse(R"({"point":[1,1,0]})"));
    // The slider turns with the table: its world angular speed is the table's, not its own 0.
    CHECK(j["bodies"][1]["max_angular_speed"]["value"].get<double>() ==
          doctest::Approx(j["bodies"][0]["max_angular_speed"]["value"].get<double>()).epsilon(1e-9));
    CHECK(j["bodies"][1]["max_angular_speed"]["value"].get<double>() > 0.5);
}

TEST_CASE("scene info: a body moved by nothing else is summarised as its motion alone") {
    const Scene scene = rig();
    const MotionSummary body = summarize(scene, 0), alone = summarize(scene.body(0).motion);
    CHECK(body.max_speed.value == alone.max_speed.value);
    CHECK(body.max_angular_acceleration.time == alone.max_angular_acceleration.time);
    // A carried body's extremes are its world motion's, not its own: the slider alone does not turn.
    CHECK(summarize(scene.body(1).motion).max_angular_speed.value == 0);
    CHECK(summarize(scene, 1).max_angular_speed.value > 0);
}

TEST_CASE("scene info: the text report has a header and one block per body with the JSON's figures") {
    const CommandResult text = run_cli("info -", kRig);
    const CommandResult json = run_cli("info - --json", kRig);
    REQUIRE(text.status == 0);
    REQUIRE(json.status == 0);
    const auto j = nlohmann::json::parse(json.out);
    CHECK(text.out.rfind("name: turntable_rig\nbodies: 4 (table, slider, camera, lamp)\nlength unit: m\ntime range: [0, 4]\n\n", 0) == 0);
    CHECK(text.out.find("\nbody: slider\nparent: table\nlooks at: nothing\npath length: ") != std::string::npos);
    CHECK(text.out.find("\nbody: camera\nparent: none\nlooks at: body slider\n") != std::string::npos);
    CHECK(text.out.find("\nbody: lamp\nparent: table\nlooks at: point [1, 1, 0]\n") != std::string::npos);
    // Each block's max speed line is the JSON's, in the same order.
    std::istringstream lines(text.out);
    std::vector<std::string> max_speeds;
    for (std::string line; std::getline(lines, line);)
        if (line.rfind("max speed: ", 0) == 0) max_speeds.push_back(line.substr(11, line.find(' ', 11) - 11));
    REQUIRE(max_speeds.size() == 4);
    for (std::size_t i = 0; i < 4; ++i) CHECK(std::stod(max_speeds[i]) == j["bodies"][i]["max_speed"]["value"].get<double>());
}

TEST_CASE("scene info: a --max-* limit names the body that exceeds it") {
    const Scene scene = rig();
    const double slider = summarize(scene, 1).max_speed.value, camera = summarize(scene, 2).max_speed.value;
    REQUIRE(camera > slider);
    const CommandResult r = run_cli("info - --max-speed " + std::to_string((slider + camera) / 2), kRig);
    CHECK(r.status == 1);
    CHECK(r.err.find("scriptmotion: limit exceeded: body camera: speed ") != std::string::npos);
    CHECK(r.err.find("body slider") == std::string::npos);
    CHECK(run_cli("info - --max-speed " + std::to_string(2 * camera + 10), kRig).status == 0);
}

TEST_CASE("scene plot: --body draws the body's world positions at the balls") {
    const Scene scene = rig();
    for (const std::size_t i : {std::size_t{1}, std::size_t{2}}) {
        const std::string name = scene.body(i).name;
        CAPTURE(name);
        const CommandResult r = run_cli("plot - --body " + name + " --dt 0.25 --view xy", kRig);
        REQUIRE(r.status == 0);
        CHECK(r.err.empty());
        CHECK(r.out.rfind("<svg", 0) == 0);
        CHECK(r.out.size() > 7);
        CHECK(r.out.substr(r.out.size() - 7) == "</svg>\n");
        CHECK(r.out.find("<title>scriptmotion plot: turntable_rig, body " + name + "</title>") != std::string::npos);
        const auto centres = ball_centres(r.out);
        REQUIRE(centres.size() == 17);
        // The xy view is u = cu + k x, v = cv - k y: fit k and the offsets by least squares on x,
        // then every ball must sit within the 2-decimal rounding of the body's world position.
        std::vector<Vec3> p;
        for (std::size_t b = 0; b < centres.size(); ++b) p.push_back(world(scene, i, 0.25 * static_cast<double>(b)).position);
        double mx = 0, mu = 0, my = 0, mv = 0;
        for (std::size_t b = 0; b < p.size(); ++b) mx += p[b].x, mu += centres[b][0], my += p[b].y, mv += centres[b][1];
        const double n = static_cast<double>(p.size());
        mx /= n, mu /= n, my /= n, mv /= n;
        double sxu = 0, sxx = 0;
        for (std::size_t b = 0; b < p.size(); ++b) sxu += (p[b].x - mx) * (centres[b][0] - mu), sxx += (p[b].x - mx) * (p[b].x - mx);
        const double k = sxu / sxx;
        CHECK(k > 0);
        for (std::size_t b = 0; b < p.size(); ++b) {
            CAPTURE(b);
            CHECK(std::fabs(centres[b][0] - (mu + k * (p[b].x - mx))) < 0.02);
            CHECK(std::fabs(centres[b][1] - (mv - k * (p[b].y - my))) < 0.02);
        }
    }
}

TEST_CASE("scene plot: the library draws the same figure as the command") {
    const Scene scene = rig();
    PlotOptions options;
    options.dt = 0.5;
    std::ostringstream svg;
    write_svg_plot(svg, plot_subject(scene, 2), options);
    const CommandResult r = run_cli("plot - --body camera --dt 0.5", kRig);
    REQUIRE(r.status == 0);
    CHECK(svg.str() == r.out);
    // A window outside the scene's range is refused naming it.
    options.to = 4.5;
    CHECK_THROWS_WITH_AS(plot_ball_times(plot_subject(scene, 2), options), doctest::Contains("the scene's time range [0, 4]"),
                         ArgumentError);
}

TEST_CASE("scene plot and validate: usage errors exit 2 and say what to do") {
    const CommandResult none = run_cli("plot -", kRig);
    CHECK(none.status == 2);
    CHECK(none.out.empty());
    CHECK(none.err.rfind("scriptmotion: error: ", 0) == 0);
    CHECK(none.err.find("--body NAME (the bodies are: 'table', 'slider', 'camera', 'lamp')") != std::string::npos);

    const CommandResult typo = run_cli("plot - --body slidr", kRig);
    CHECK(typo.status == 2);
    CHECK(typo.out.empty());
    CHECK(typo.err.find("--body: no body 'slidr' in the scene (bodies: ") != std::string::npos);
    CHECK(typo.err.find("did you mean 'slider'?") != std::string::npos);
    CHECK(typo.err.find("(bodies: 'table', 'slider', 'camera', 'lamp')") != std::string::npos);
    const CommandResult far = run_cli("plot - --body zzzzzzzz", kRig);
    CHECK(far.status == 2);
    CHECK(far.err.find("did you mean") == std::string::npos);

    const CommandResult single = run_cli("plot - --body table", kConstantSpeedSpec);
    CHECK(single.status == 2);
    CHECK(single.err.find("is a single-body spec, not a scene: leave --body out") != std::string::npos);
    CHECK(run_cli("plot -", kConstantSpeedSpec).status == 0);

    CHECK(run_cli("plot - --body camera --to 5", kRig).status == 2);

    // validate builds the scene: warnings name the body's key paths (the table's collinear
    // control points) and exit 0; a bad parent is located.
    const CommandResult ok = run_cli("validate -", kRig);
    CHECK(ok.status == 0);
    CHECK(ok.err.rfind("<stdin>:5:", 0) == 0);
    CHECK(ok.err.find(": warning: bodies.table.path.bspline.points[0]: ") != std::string::npos);
    std::string bad = kRig;
    bad.replace(bad.find("parent: table"), 13, "parent: tabel");
    const CommandResult located = run_cli("validate -", bad);
    CHECK(located.status == 2);
    CHECK(located.err.find("<stdin>:11:") == 0);
    CHECK(located.err.find("bodies.slider.parent") != std::string::npos);
    CHECK(run_cli("info -", bad).status == 2);
}

TEST_CASE("scene info: a body that depends on too many breakpoints is refused at the cycles' key") {
    // The slider rides a table going round 1e8 times: 5e8 breakpoints in the scene's range.
    // The table alone is summarised from its first cycle, as a single-body spec would be.
    const char* const spec = R"(scriptmotion: 1
name: busy
bodies:
  table:
    path: {through: [[1,0,0], [0,1,0], [-1,0,0], [0,-1,0]], closed: true}
    timing: {constant_speed: {start: 0, duration: 1}, repeat: 100000000}
  slider:
    parent: table
    keys: [{t: 0, p: [0,0,1]}, {t: 1e9, p: [1,0,1]}]
)";
    const Scene scene = build_scene(parse_scene(spec, "busy.yaml"));
    CHECK(summarize(scene, 0).repeat == 100000000);
    CHECK_THROWS_AS(summarize(scene, 1), SummaryTooLarge);
    const CommandResult r = run_cli("info -", spec);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.rfind("<stdin>:6:", 0) == 0);
    CHECK(r.err.find("error: bodies.table.timing.repeat: info would have to sample body 'slider'") != std::string::npos);
}
