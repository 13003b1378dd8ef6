// `scriptmotion plan` on a scene (scriptmotion(1) plan): every fastest body's timing written as
// its explicit velocity spline, the planned scene evaluating to the same bytes as the fastest
// one; and the solved timing's warnings, said of timing.fastest (scriptmotion-spec(5) TIMING).

#include "test_support.hpp"

#include "motion/solved_timing_warnings.hpp"

#include <doctest/doctest.h>

#include <sstream>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

// Two fastest bodies, the second carried by the first; a keyed body and a body sharing the
// carried one's motion through an alias, which are written as they are.
constexpr const char* kFastestScene = R"(scriptmotion: 1
name: two_fastest
bodies:
  cart:
    path:
      through: [[0, 0, 0], [1, 0.5, 0], [2, 0, 0]]
    # the cart's limits
    timing:
      fastest:
        max_speed: 1
        max_acceleration: 2

    rotation: {follow_path: {}}
  arm: &arm
    parent: cart
    path: {bspline: {points: [[0, 0, 0], [0, 0, 1], [0, 0.5, 1.5], [0, 1, 1.5]]}}
    timing: {fastest: {max_speed: 0.5, axis_acceleration: [1, 1, 1]}}
  twin: *arm
  pin:
    parent: cart
    keys: [{t: 0, p: [0, 0, 0]}, {t: 1, p: [0, 0, 1]}]
)";

// The lines of text that hold a YAML key `fastest:` (not a comment).
int fastest_keys(const std::string& text) {
    std::istringstream in(text);
    int count = 0;
    for (std::string line; std::getline(in, line);) {
        const std::size_t first = line.find_first_not_of(' ');
        if (first != std::string::npos && line.compare(first, 8, "fastest:") == 0) ++count;
        if (line.find("{fastest:") != std::string::npos) ++count;
    }
    return count;
}

}  // namespace

TEST_CASE("plan: a scene's fastest bodies, one carried by the other, evaluate to the same bytes") {
    ScratchDir dir("plan-scene");
    write_file(dir / "scene.yaml", kFastestScene);
    const CommandResult plan = run_cli("plan '" + (dir / "scene.yaml").string() + "' -o '" + (dir / "planned.yaml").string() + "'");
    REQUIRE(plan.status == 0);
    CHECK(plan.err.empty());
    const std::string planned = read_file(dir / "planned.yaml");
    CHECK(fastest_keys(kFastestScene) == 2);
    CHECK(fastest_keys(planned) == 0);
    // Each body's own solution, at its own indentation, named by its key.
    CHECK(planned.find("    timing:\n      # Planned by `scriptmotion plan` from bodies.cart.timing.fastest: ") != std::string::npos);
    CHECK(planned.find("    timing:\n      # Planned by `scriptmotion plan` from bodies.arm.timing.fastest: ") != std::string::npos);
    CHECK(planned.find("bodies.twin") == std::string::npos);  // the alias shares the arm's section
    // What was not the fastest timings stays as it was.
    CHECK(planned.find("    # the cart's limits\n    timing:\n") != std::string::npos);
    CHECK(planned.find("\n\n    rotation: {follow_path: {}}\n  arm: &arm\n    parent: cart\n") != std::string::npos);
    CHECK(planned.find("  twin: *arm\n  pin:\n    parent: cart\n    keys: [{t: 0, p: [0, 0, 0]}, {t: 1, p: [0, 0, 1]}]\n") !=
          std::string::npos);
    for (const std::string options : {"--samples 2001", "--samples 301 --frame parent --format json", "--body arm --dt 0.01"}) {
        INFO(options);
        const CommandResult one = run_cli("eval '" + (dir / "scene.yaml").string() + "' " + options);
        const CommandResult two = run_cli("eval '" + (dir / "planned.yaml").string() + "' " + options);
        REQUIRE(one.status == 0);
        REQUIRE(two.status == 0);
        CHECK(one.out.size() > 10000);
        CHECK(one.out == two.out);
    }
    // A valid scene, each body solved for its own path and limits (two durations).
    const CommandResult info = run_cli("info '" + (dir / "planned.yaml").string() + "'");
    CHECK(info.status == 0);
    CHECK(planned.find("# Duration 2.77") != std::string::npos);
    CHECK(planned.find("# Duration 4.49") != std::string::npos);
}

TEST_CASE("plan: a scene without a fastest body, and a timing inside a flow mapping, are refused") {
    const CommandResult none = run_cli("plan -", "scriptmotion: 1\nbodies:\n  a: {keys: [{t: 0, p: [0,0,0]}, {t: 1, p: [1,0,0]}]}\n");
    CHECK(none.status == 2);
    CHECK(none.out.empty());
    CHECK(none.err.find("<stdin>:3:3: error: bodies: no body's timing is timing.fastest") != std::string::npos);
    const CommandResult flow = run_cli(
        "plan -", "scriptmotion: 1\nbodies:\n  a: {path: {bspline: {points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2]]}}, "
                  "timing: {fastest: {max_speed: 1}}}\n");
    CHECK(flow.status == 2);
    CHECK(flow.out.empty());
    CHECK(flow.err.find("bodies.a.timing: the timing section must be a 'timing:' key at the start of its own line") !=
          std::string::npos);
}

TEST_CASE("fastest: the solved timing's warnings are said of timing.fastest, its knots' multiplicities left out") {
    SourceMap source;
    source.file = "scene.yaml";
    source.prefix = "bodies.cart";
    source.locations["bodies.cart.timing"] = {8, 5};
    source.locations["bodies.cart.timing.fastest"] = {9, 7};
    // What building the solved timing.bspline warns about, by its own key paths (none of them in the file).
    const Diagnostics solved{
        source.diagnose(Severity::warning, "timing.bspline.knots[4]", "interior knot 0.2 has multiplicity 3"),
        source.diagnose(Severity::warning, "timing.bspline.points[7]", "s(t) decreases from t = 1.5: the body reverses along the path"),
    };
    Diagnostics warnings;
    add_solved_timing_warnings(solved, source, warnings);
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0].format() ==
          "scene.yaml:9:7: warning: bodies.cart.timing.fastest: the solved timing: s(t) decreases from t = 1.5: the body "
          "reverses along the path");

    // End to end: a jerk-limited straight line's solved knots (multiplicity 3 where its phases
    // join) are not warned about in the fastest form; the planned spline's are, as any spec's.
    ScratchDir dir("plan-knots");
    write_file(dir / "line.yaml", "scriptmotion: 1\npath: {bspline: {points: [[0,0,0], [0.3,0.4,0], [0.45,0.6,0], [0.6,0.8,0]]}}\n"
                                  "timing: {fastest: {max_speed: 1, max_acceleration: 2, max_jerk: 10}}\n");
    const CommandResult fastest = run_cli("validate '" + (dir / "line.yaml").string() + "'");
    CHECK(fastest.status == 0);
    CHECK(fastest.err.find("timing.") == std::string::npos);
    REQUIRE(run_cli("plan '" + (dir / "line.yaml").string() + "' -o '" + (dir / "planned.yaml").string() + "'").status == 0);
    const CommandResult planned = run_cli("validate '" + (dir / "planned.yaml").string() + "'");
    CHECK(planned.status == 0);
    CHECK(planned.err.find("timing.bspline.knots[4]: interior knot 0.2 has multiplicity 3") != std::string::npos);
}
