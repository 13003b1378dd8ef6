// --set KEY.PATH=VALUE: overrides put into the parsed document (spec_override.hpp). Each result
// is checked against the same spec with the value written into its text instead, and each bad
// override against the exact message that names it.

#include "test_support.hpp"

#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/spec/spec_override.hpp>

#include <doctest/doctest.h>

#include <filesystem>

using namespace scriptmotion;
using namespace scriptmotion::test;
namespace fs = std::filesystem;

namespace {

const std::string kEase = R"(scriptmotion: 1
name: ease
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  ease_in_out: {start: 0, duration: 4}
)";

SpecOverrides overrides(std::initializer_list<const char*> texts) {
    return parse_overrides(std::vector<std::string>(texts.begin(), texts.end()), "ease.yaml");
}

// The states of two motions at the same times, bit for bit.
void check_same_motion(const Motion& a, const Motion& b) {
    REQUIRE(a.start_time() == b.start_time());
    REQUIRE(a.end_time() == b.end_time());
    for (int k = 0; k <= 40; ++k) {
        const double t = a.start_time() + (a.end_time() - a.start_time()) * k / 40;
        const State x = a.at(t), y = b.at(t);
        CHECK(x.position.x == y.position.x);
        CHECK(x.position.y == y.position.y);
        CHECK(x.position.z == y.position.z);
        CHECK(x.velocity.x == y.velocity.x);
        CHECK(x.acceleration.z == y.acceleration.z);
        CHECK(x.distance == y.distance);
    }
}

std::string error_of(const std::string& yaml, const SpecOverrides& o) {
    try {
        build_motion(parse_spec(yaml, "ease.yaml", o));
    } catch (const SpecError& e) {
        return e.what();
    }
    return "(no error)";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("overrides: a value set, a key added, a list item and a mapping equal the edited text") {
    check_same_motion(build_motion(parse_spec(kEase, "ease.yaml", overrides({"timing.ease_in_out.duration=3.5"}))),
                      motion_from_yaml(replaced(kEase, "duration: 4", "duration: 3.5")));
    // start absent: added, as if the file had it.
    const std::string no_start = replaced(kEase, "start: 0, ", "");
    check_same_motion(build_motion(parse_spec(no_start, "ease.yaml", overrides({"timing.ease_in_out.start=1.25"}))),
                      motion_from_yaml(replaced(kEase, "start: 0", "start: 1.25")));
    check_same_motion(build_motion(parse_spec(kEase, "ease.yaml", overrides({"path.bspline.points[2]=[3, 2.5, 1]"}))),
                      motion_from_yaml(replaced(kEase, "[3, 3, 1]", "[3, 2.5, 1]")));
    check_same_motion(build_motion(parse_spec(kEase, "ease.yaml", overrides({"timing={constant_speed: {duration: 2}}"}))),
                      motion_from_yaml(replaced(kEase, "ease_in_out: {start: 0, duration: 4}", "constant_speed: {duration: 2}")));
    // A later override applies over an earlier one.
    check_same_motion(build_motion(parse_spec(kEase, "ease.yaml", overrides({"timing.ease_in_out.duration=9",
                                                                              "timing.ease_in_out.duration=3.5"}))),
                      motion_from_yaml(replaced(kEase, "duration: 4", "duration: 3.5")));
}

TEST_CASE("overrides: an alias elsewhere keeps the file's value") {
    const std::string yaml = R"(scriptmotion: 1
path:
  bspline:
    points: [&p [0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2], *p]
timing:
  ease_in_out: {duration: 4}
)";
    const Spec spec = parse_spec(yaml, "a.yaml", parse_overrides({"path.bspline.points[0]=[0, 0, 1]"}, "a.yaml"));
    REQUIRE(spec.path->points.size() == 5);
    CHECK(spec.path->points[0].z == 1);
    CHECK(spec.path->points[4].z == 0);
}

TEST_CASE("overrides: bad overrides are errors that name them") {
    struct Case {
        const char* text;
        std::string message;
    };
    const Case cases[] = {
        {"timing.ease_in_out.duration=x", "ease.yaml: error: --set timing.ease_in_out.duration=x: expected a number, found 'x'"},
        {"timing.ease_in_out.duration=-1", "ease.yaml: error: --set timing.ease_in_out.duration=-1: duration must be > 0, found -1"},
        {"timing.ease_in_out.durationx=3",
         "ease.yaml: error: --set timing.ease_in_out.durationx=3: unknown key 'durationx', did you mean 'duration'? "
         "(expected one of: start, duration)"},
        {"timing.ease_in_out={duration: -1}",
         "ease.yaml: error: --set timing.ease_in_out={duration: -1}: timing.ease_in_out.duration: duration must be > 0, found -1"},
        {"path.bspline.points[1]=[1, 2, \"a\"]",
         "ease.yaml: error: --set path.bspline.points[1]=[1, 2, \"a\"]: path.bspline.points[1][2]: expected a number, "
         "found the string \"a\""},
        {"path.bspline.points[9]=[1, 2, 3]",
         "ease.yaml: error: --set path.bspline.points[9]=[1, 2, 3]: path.bspline.points has 4 items (indices 0 to 3), no item 9"},
        {"path.through[0]=[1, 2, 3]",
         "ease.yaml: error: --set path.through[0]=[1, 2, 3]: path.through is not in the spec, so it has no item 0: set the "
         "whole list (path.through=[...])"},
        {"timing.ease_in_out.duration.x=1",
         "ease.yaml: error: --set timing.ease_in_out.duration.x=1: timing.ease_in_out.duration is a value ('4'), not a "
         "mapping: the key path goes through it"},
        {"timing.ease_in_out.duration=[1",
         "ease.yaml: error: --set timing.ease_in_out.duration=[1: the value is not valid YAML: YAML syntax error: end of "
         "sequence flow not found"},
        {"a[x]=1",
         "ease.yaml: error: --set a[x]=1: the key path 'a[x]' is not one: write names joined by '.' and list items as [N] "
         "(timing.ease_in_out.duration, path.through[2])"},
        {"a..b=1",
         "ease.yaml: error: --set a..b=1: the key path 'a..b' is not one: write names joined by '.' and list items as [N] "
         "(timing.ease_in_out.duration, path.through[2])"},
        {"speed=1",
         "ease.yaml: error: --set speed=1: unknown key 'speed' (expected one of: scriptmotion, name, units, path, timing, "
         "keys, rotation, parameterization, start_speed, end_speed, bodies)"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.text);
        CHECK(error_of(kEase, overrides({c.text})) == c.message);
    }
    // Hostile values: not UTF-8, two documents, a tag that does not fit; the text is escaped.
    CHECK(error_of(kEase, overrides({"timing.ease_in_out.duration=\xff"})) ==
          "ease.yaml: error: --set timing.ease_in_out.duration=\\xff: the value is not valid YAML: the spec is not "
          "valid UTF-8: byte \\xff never appears in UTF-8 (save the file as UTF-8)");
    CHECK(error_of(kEase, overrides({"timing.ease_in_out.duration=1\n--- \n2"})) ==
          "ease.yaml: error: --set timing.ease_in_out.duration=1\\n--- \\n2: the value is not valid YAML: a spec is one "
          "YAML document, found a second one");
    CHECK(error_of(kEase, overrides({"timing.ease_in_out.duration=!!int 3.5"})) ==
          "ease.yaml: error: --set timing.ease_in_out.duration=!!int 3.5: the value is not valid YAML: the tag !!int "
          "does not fit '3.5': !!int is for an integer (such as 4, -7, 0x1f or 0o17)");
    CHECK_THROWS_WITH(parse_override("no-equals", "ease.yaml"), "ease.yaml: error: --set no-equals: expected KEY.PATH=VALUE (no '=' found)");
    CHECK_THROWS_WITH(parse_override("=1", "ease.yaml"), "ease.yaml: error: --set =1: expected KEY.PATH=VALUE (the key path is empty)");
}

TEST_CASE("overrides: scenes, and body names holding '.'") {
    const std::string scene = R"(scriptmotion: 1
bodies:
  tray.left:
    path: {bspline: {points: [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]}}
    timing: {constant_speed: {duration: 1}}
)";
    const SceneSpec s = parse_scene(scene, "s.yaml", parse_overrides({"bodies.tray.left.timing.constant_speed.duration=2.5"}, "s.yaml"));
    const SceneSpec edited = parse_scene(replaced(scene, "duration: 1", "duration: 2.5"), "s.yaml");
    const Scene a = build_scene(s), b = build_scene(edited);
    CHECK(a.end_time() == b.end_time());
    CHECK(a.end_time() == 2.5);
    try {
        parse_scene(scene, "s.yaml", parse_overrides({"bodies.tray.left.timing.constant_speed.duration=x"}, "s.yaml"));
        FAIL("no error");
    } catch (const SpecError& e) {
        CHECK(std::string(e.what()).find("s.yaml: error: --set bodies.tray.left.timing.constant_speed.duration=x: expected a number") == 0);
    }
    // A scene rule about an overridden value names the override too.
    const std::string two = scene + R"(  gate:
    parent: tray.left
    path: {bspline: {points: [[0, 0, 0], [0, 1, 0], [0, 2, 0], [0, 3, 0]]}}
    timing: {constant_speed: {duration: 1}}
)";
    CHECK_THROWS_WITH(build_scene(parse_scene(two, "s.yaml", parse_overrides({"bodies.gate.parent=tray.lefty"}, "s.yaml"))),
                      doctest::Contains("s.yaml: error: --set bodies.gate.parent=tray.lefty: unknown body 'tray.lefty', "
                                        "did you mean 'tray.left'?"));
}

TEST_CASE("overrides: --set on eval, info, validate and plot") {
    const std::string spec = "'" + (fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "examples" / "02_simple_ease_in_out.yaml").string() + "'";
    ScratchDir dir("overrides");
    write_file(dir / "edited.yaml", replaced(read_file(fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "examples" /
                                                       "02_simple_ease_in_out.yaml"),
                                             "duration: 4", "duration: 3.5"));
    const std::string edited = "'" + (dir / "edited.yaml").string() + "'";
    const std::string set = " --set timing.ease_in_out.duration=3.5";
    for (const std::string command : {"eval --samples 7", "info", "validate", "plot"}) {
        CAPTURE(command);
        const CommandResult with = run_cli(command + " " + spec + set);
        const CommandResult file = run_cli(command + " " + edited);
        CHECK(with.status == 0);
        CHECK(with.out == file.out);
        CHECK(!with.out.empty() == (command != "validate"));
        const CommandResult bad = run_cli(command + " " + spec + " --set timing.ease_in_out.duration=x");
        CHECK(bad.status == 2);
        CHECK(bad.out.empty());
        CHECK(bad.err.find("error: --set timing.ease_in_out.duration=x: expected a number, found 'x'\n") != std::string::npos);
    }
    // Standard input, and several overrides in order.
    const CommandResult piped = run_cli("eval - --samples 5 --set timing.ease_in_out.duration=1 --set timing.ease_in_out.duration=3.5",
                                        read_file(dir / "edited.yaml"));
    CHECK(piped.out == run_cli("eval --samples 5 " + edited).out);
    CHECK(run_cli("eval - --samples 5 --set timing.x=1", read_file(dir / "edited.yaml")).err ==
          "<stdin>: error: --set timing.x=1: unknown key 'x' (expected one of: bspline, through, constant_speed, "
          "ease_in_out, fastest, distance, start_speed, end_speed, repeat)\n");
}
