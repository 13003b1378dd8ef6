// USD output (output/usd.hpp): prim names, the exact .usda text of a tiny stage, and stages of
// small scenes checked against Scene::at. OpenUSD itself reads eval's files back in
// tests/python/test_usd.py (validators, XformCache, the Sdf round trip).

#include "test_support.hpp"

#include <scriptmotion/output/usd.hpp>
#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace scriptmotion;
using namespace scriptmotion::test;

TEST_CASE("usd: prim names replace what an identifier may not hold, a leading digit, and clashes") {
    CHECK(usd_prim_name("arm") == "arm");
    CHECK(usd_prim_name("arm.left") == "arm_left");
    CHECK(usd_prim_name("a b-c/d") == "a_b_c_d");
    CHECK(usd_prim_name("2nd") == "_2nd");
    CHECK(usd_prim_name("") == "_");
    CHECK(usd_prim_name("caf\xc3\xa9") == "caf_");  // one UTF-8 sequence, one _
    CHECK(usd_prim_name("_x9") == "_x9");
    const std::vector<std::string> names{"a.b", "a_b", "a-b", "a_b_2"};
    CHECK(usd_prim_names(names) == std::vector<std::string>{"a_b", "a_b_2", "a_b_3", "a_b_2_2"});
    const std::vector<std::string> reserved{"box"};
    CHECK(usd_prim_names(std::vector<std::string>{"box", "box"}, reserved) == std::vector<std::string>{"box_2", "box_3"});
}

TEST_CASE("usd: the text of a tiny stage, laid out as Sdf writes it") {
    UsdStage stage;
    stage.doc = "tiny";
    stage.meters_per_unit = 0.01;
    stage.z_up = true;
    stage.time_codes_per_second = 24;
    stage.start_time_code = 0;
    stage.end_time_code = 12;
    stage.cube_size = 0.5;
    UsdBody a;
    a.prim = "a";
    a.cube = "a_box";
    a.time_codes = {0, 12};
    a.translate = {{0, 0, 0}, {1.5, -2, 1e-20}};
    a.orient = {{1, 0, 0, 0}, {std::sqrt(0.5), 0, 0, std::sqrt(0.5)}};
    a.velocity = {{0.1, 0, 0}, {3, 0, 0}};
    a.angular_velocity = {{0, 0, 90}, {0, 0, -7.5}};
    UsdBody b = a;
    b.prim = "b";
    b.cube = "b_box";
    b.parent = 0;
    stage.bodies = {a, b};
    stage.cube_size = 0;
    std::ostringstream out;
    write_usda(out, stage);
    // One body prim's text, at `indent` (the child's own lines are the parent's, indented further).
    const auto prim = [](const std::string& name, const std::string& indent, const std::string& children) {
        std::string text = R"(def Xform "NAME" (
    prepend apiSchemas = ["PhysicsRigidBodyAPI"]
)
{
    vector3f physics:angularVelocity.timeSamples = {
        0: (0, 0, 90),
        12: (0, 0, -7.5),
    }
    bool physics:kinematicEnabled = 1
    vector3f physics:velocity.timeSamples = {
        0: (0.1, 0, 0),
        12: (3, 0, 0),
    }
    quatd xformOp:orient.timeSamples = {
        0: (1, 0, 0, 0),
        12: (0.7071067811865476, 0, 0, 0.7071067811865476),
    }
    double3 xformOp:translate.timeSamples = {
        0: (0, 0, 0),
        12: (1.5, -2, 1e-20),
    }
    uniform token[] xformOpOrder = ["xformOp:translate", "xformOp:orient"]
)";
        text.replace(text.find("NAME"), 4, name);
        text += children + "}\n";
        std::string indented;
        for (std::size_t at = 0; at < text.size();) {
            const std::size_t end = text.find('\n', at) + 1;
            indented += (end - at > 1 ? indent : "") + text.substr(at, end - at);  // a blank line stays blank
            at = end;
        }
        return indented;
    };
    const std::string expected = R"(#usda 1.0
(
    defaultPrim = "World"
    doc = "tiny"
    endTimeCode = 12
    framesPerSecond = 24
    metersPerUnit = 0.01
    startTimeCode = 0
    timeCodesPerSecond = 24
    upAxis = "Z"
)

def Xform "World"
{
)" + prim("a", "    ", "\n" + prim("b", "    ", "")) + "}\n\n";
    CHECK(out.str() == expected);

    // The Cube child: its extent in float32, its scale the glTF box's proportions.
    stage.cube_size = 0.5;
    stage.bodies.resize(1);
    std::ostringstream with_cube;
    write_usda(with_cube, stage);
    CHECK(with_cube.str().find(R"(
        uniform token[] xformOpOrder = ["xformOp:translate", "xformOp:orient"]

        def Cube "a_box"
        {
            float3[] extent = [(-0.25, -0.25, -0.25), (0.25, 0.25, 0.25)]
            double size = 0.5
            float3 xformOp:scale = (1, 0.5, 0.25)
            uniform token[] xformOpOrder = ["xformOp:scale"]
        }
    }
}
)") != std::string::npos);
}

namespace {

// A turntable turning a full turn in 4 s, carrying a pin 0.3 m out (scriptmotion-spec(5) SCENES).
constexpr const char* kTurntable = R"(scriptmotion: 1
name: turntable
bodies:
  table:
    keys: [{t: 0, p: [0, 0, 0]}, {t: 4, p: [0.2, 0, 0]}]
    rotation:
      through:
        - {t: 0, axis: [0, 0, 1], angle_deg: 0}
        - {t: 1, axis: [0, 0, 1], angle_deg: 90}
        - {t: 2, axis: [0, 0, 1], angle_deg: 180}
        - {t: 3, axis: [0, 0, 1], angle_deg: 270}
        - {t: 4, axis: [0, 0, 1], angle_deg: 360}
  pin.1:
    parent: table
    keys: [{t: 0, p: [0, 0.3, 0]}, {t: 4, p: [0, 0.3, 0.2]}]
)";

}  // namespace

TEST_CASE("usd: a scene's stage: a child prim with its own motion, velocities in its xform's space") {
    const Scene scene = build_scene(parse_scene(kTurntable, "turntable.yaml"));
    UsdOptions options;
    options.time_codes_per_second = 2;
    options.mesh = false;
    const UsdStage stage = usd_stage_at(scene, SampleTimes::every(0, 4, 0.5), options);
    REQUIRE(stage.bodies.size() == 2);
    CHECK(stage.bodies[0].prim == "table");
    CHECK(stage.bodies[1].prim == "pin_1");
    CHECK(!stage.bodies[0].parent);
    CHECK(stage.bodies[1].parent == 0);
    CHECK(stage.start_time_code == 0);
    CHECK(stage.end_time_code == 8);
    CHECK(stage.cube_size == 0);
    std::vector<State> world(2), own(2);
    std::vector<SampleHint> hints(2);
    for (std::size_t k = 0; k < stage.bodies[1].time_codes.size(); ++k) {
        const double t = stage.bodies[1].time_codes[k] / 2;
        scene.at(t, world, own, hints);
        // The table's omega about z, in degrees a second.
        CHECK(stage.bodies[0].angular_velocity[k].z == doctest::Approx(world[0].angular_velocity.z * 180 / std::numbers::pi).epsilon(1e-15));
        CHECK(stage.bodies[0].angular_velocity[k].x == 0);
        // The pin's prim holds its own motion: the parent-frame state, not the world one.
        CHECK(norm(stage.bodies[1].translate[k] - own[1].position) <= 1e-15);
        CHECK(norm(stage.bodies[1].velocity[k] - own[1].velocity) <= 1e-15);
        CHECK(norm(stage.bodies[1].angular_velocity[k]) == 0);
        // Composing the prims gives the world state.
        const Vec3 composed = stage.bodies[0].translate[k] + rotate(stage.bodies[0].orient[k], stage.bodies[1].translate[k]);
        CHECK(norm(composed - world[1].position) <= 1e-14);
    }
    // Keys counted over every body before anything is built.
    CHECK_THROWS_AS(usd_stage_at(scene, SampleTimes::every(0, 4, 4.0 / kMaxUsdKeys), options), ArgumentError);
}

TEST_CASE("usd: --tolerance keys: the planner's, and more where USD's own orient blend would be off") {
    const Scene scene = build_scene(parse_scene(kTurntable, "turntable.yaml"));
    UsdOptions options;
    options.mesh = false;
    const UsdStage coarse = usd_stage_within(scene, 0, 4, 1e-2, 1000, options);
    const UsdStage fine = usd_stage_within(scene, 0, 4, 1e-5, 100000, options);
    CHECK(coarse.bodies[0].time_codes.size() < fine.bodies[0].time_codes.size());
    CHECK(coarse.start_time_code == 0);
    CHECK(coarse.end_time_code == 4 * 60);
    CHECK_THROWS_AS(usd_stage_within(scene, 0, 4, 1e-9, 50, options), ArgumentError);
}

TEST_CASE("usd: eval --format usda: -o picks it, the same bytes run to run; refusals exit 2 with nothing written") {
    const CommandResult a = run_cli("eval - --dt 0.5 --format usda", kConstantSpeedSpec);
    const CommandResult b = run_cli("eval - --dt 0.5 --format usda", kConstantSpeedSpec);
    REQUIRE(a.status == 0);
    CHECK(a.out == b.out);
    CHECK(a.out.rfind("#usda 1.0\n", 0) == 0);
    CHECK(a.out.find("timeCodesPerSecond = 2\n") != std::string::npos);
    CHECK(a.out.find("def Xform \"scripted_body\"") != std::string::npos);
    CHECK(a.out.find("bool physics:kinematicEnabled = 1\n") != std::string::npos);
    const struct {
        const char* args;
        const char* message;
    } refused[] = {
        {"eval - --dt 0.5 --format usda --columns t,px", "do not apply to --format usda"},
        {"eval - --dt 0.5 --format usda --interpolation linear", "USD interpolates linearly"},
        {"eval - --tolerance 1e-3 --format usda --velocity step", "needs --step H"},
        {"eval - --dt 0.5 --format usda --frame parent", "--frame applies to a scene"},
        {"eval - --dt 1e-7 --format usda", "at most 2097152 keys"},
    };
    for (const auto& c : refused) {
        CAPTURE(c.args);
        const CommandResult r = run_cli(c.args, kConstantSpeedSpec);
        CHECK(r.status == 2);
        CHECK(r.out.empty());
        CHECK(r.err.find(c.message) != std::string::npos);
    }
}
