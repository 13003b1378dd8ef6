// eval on a scene (scriptmotion(1) SCENES) and diff of its outputs: the body column in every
// text and binary format, read back and compared (==) with SceneSampler's states; --body,
// --frame, the co-process mode, the errors; the writers' scene interface.

#include "test_support.hpp"

#include <scriptmotion/compare/output_table.hpp>
#include <scriptmotion/output/writers.hpp>
#include <scriptmotion/scene/scene_run.hpp>
#include <scriptmotion/scene/scene_sampling.hpp>
#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

// A turntable moving along x and turning, a slider carried by it, a camera aiming at the
// slider, and a lamp aiming at a fixed point: parents, look_at of both kinds, three ranges
// whose intersection is [0.5, 4].
constexpr const char* kSceneSpec = R"(scriptmotion: 1
name: rig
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
    keys: [{t: 0, p: [5,5,2]}, {t: 2, p: [0,6,3]}, {t: 4.5, p: [-5,5,2]}]
    rotation:
      look_at: {body: slider, forward: [0,0,-1], up: [0,0,1]}
  lamp:
    keys: [{t: 0.5, p: [0,-4,3]}, {t: 4, p: [1,-4,3]}]
    rotation:
      look_at: {point: [1, 2, 0]}
)";

const std::vector<std::string> kBodies = {"table", "slider", "camera", "lamp"};

struct SceneFixture {
    ScratchDir scratch{"scene-cli"};
    std::string spec;
    Scene scene;
    SceneFixture() : spec((scratch / "rig.yaml").string()), scene(build_scene(parse_scene(kSceneSpec, "rig.yaml"))) {
        write_file(scratch / "rig.yaml", kSceneSpec);
    }
    std::string path(const std::string& name) const { return (scratch / name).string(); }
};

// The states SceneSampler gives at each time, time-major: rows[k * bodies + i] is body i at times[k].
std::vector<State> sampled(const Scene& scene, const std::vector<double>& times, SceneFrame frame = SceneFrame::world,
                           std::optional<double> step = std::nullopt) {
    SceneSampler sampler(scene, frame, step);
    std::vector<State> rows, states(scene.size());
    for (double t : times) {
        sampler.next(t, states);
        rows.insert(rows.end(), states.begin(), states.end());
    }
    return rows;
}

// The value of `column` in a state, as the writers take it (world-frame rates).
double value_of(const State& s, Column column) {
    switch (column) {
        case Column::t: return s.time;
        case Column::px: return s.position.x;
        case Column::py: return s.position.y;
        case Column::pz: return s.position.z;
        case Column::vx: return s.velocity.x;
        case Column::vy: return s.velocity.y;
        case Column::vz: return s.velocity.z;
        case Column::ax: return s.acceleration.x;
        case Column::ay: return s.acceleration.y;
        case Column::az: return s.acceleration.z;
        case Column::qw: return s.orientation.w;
        case Column::qx: return s.orientation.x;
        case Column::qy: return s.orientation.y;
        case Column::qz: return s.orientation.z;
        case Column::wx: return s.angular_velocity.x;
        case Column::wy: return s.angular_velocity.y;
        case Column::wz: return s.angular_velocity.z;
        case Column::alphax: return s.angular_acceleration.x;
        case Column::alphay: return s.angular_acceleration.y;
        case Column::alphaz: return s.angular_acceleration.z;
        case Column::s: return s.distance;
        case Column::u: return s.path_parameter;
        case Column::speed: return s.speed();
    }
    return 0;
}

// Every value and body of a table read back equals the expected rows (bodies cycling in order).
void check_table(const OutputTable& table, const std::vector<State>& expected, const std::vector<std::string>& bodies) {
    REQUIRE(table.body_column);
    REQUIRE(table.rows() == expected.size());
    std::size_t mismatches = 0;
    for (std::size_t row = 0; row < table.rows(); ++row) {
        CHECK(table.body(row) == bodies[row % bodies.size()]);
        for (std::size_t c = 0; c < table.columns.size(); ++c)
            if (!(table.at(row, c) == value_of(expected[row], table.columns[c]))) ++mismatches;
    }
    CHECK(mismatches == 0);
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::vector<double> every(const Scene& scene, double dt) {
    const SampleTimes times = SampleTimes::every(scene.start_time(), scene.end_time(), dt);
    std::vector<double> list;
    for (std::size_t k = 0; k < times.size(); ++k) list.push_back(times[k]);
    return list;
}

}  // namespace

TEST_CASE("scene cli: every format has a leading body column holding SceneSampler's states exactly") {
    SceneFixture f;
    REQUIRE(f.scene.start_time() == 0.5);
    REQUIRE(f.scene.end_time() == 4);
    const std::vector<State> expected = sampled(f.scene, every(f.scene, 0.25));
    REQUIRE(expected.size() == 15 * 4);
    for (const std::string format : {"csv", "tsv", "json", "jsonl", "npy"}) {
        CAPTURE(format);
        const std::string out = f.path("all." + format);
        const CommandResult r = run_cli("eval '" + f.spec + "' --dt 0.25 --columns t,px,py,pz,vx,vy,vz,ax,ay,az,qw,qx,qy,qz,"
                                        "wx,wy,wz,alphax,alphay,alphaz,s,u,speed -o '" + out + "'");
        REQUIRE_MESSAGE(r.status == 0, r.err);
        check_table(read_output_table(out), expected, kBodies);
    }
    const std::string csv = read_file(f.path("all.csv"));
    CHECK(csv.rfind("body,t,px,", 0) == 0);
    CHECK(lines_of(csv)[1].rfind("table,0.5,", 0) == 0);
    CHECK(lines_of(csv)[4].rfind("lamp,0.5,", 0) == 0);
    CHECK(lines_of(csv)[5].rfind("table,0.75,", 0) == 0);
    CHECK(read_file(f.path("all.tsv")).rfind("body\tt\tpx\t", 0) == 0);
    // npy: the body field first, '<U6' for "camera"/"slider", then the doubles.
    const std::string npy = read_file(f.path("all.npy"));
    CHECK(npy.find("{'descr': [('body', '<U6'), ('t', '<f8'),") != std::string::npos);
    CHECK(npy.find("'shape': (60,)") != std::string::npos);
}

TEST_CASE("scene cli: the JSON document lists the bodies and every sample starts with its body") {
    SceneFixture f;
    const CommandResult r = run_cli("eval '" + f.spec + "' --at 1,2 --columns t,px,py,pz --format json --length-unit cm");
    REQUIRE_MESSAGE(r.status == 0, r.err);
    const auto lines = lines_of(r.out);
    REQUIRE(lines.size() == 1 + 8 + 1);
    CHECK(lines[1].rfind("{\"body\":\"table\",\"t\":1,\"p\":[", 0) == 0);
    CHECK(lines[2].rfind(",{\"body\":\"slider\",\"t\":1,", 0) == 0);
    const auto doc = nlohmann::json::parse(r.out);
    CHECK(doc.at("name") == "rig");
    CHECK(doc.at("t0") == 0.5);
    const auto expected = nlohmann::json::parse(R"([
        {"name":"table","parent":null,"look_at":null},
        {"name":"slider","parent":"table","look_at":null},
        {"name":"camera","parent":null,"look_at":"slider"},
        {"name":"lamp","parent":null,"look_at":[100,200,0]}])");
    CHECK(doc.at("bodies") == expected);
    // The document's keys in order: the header, then bodies, then samples.
    CHECK(r.out.find("\"t1\":4,\"bodies\":[") != std::string::npos);
    CHECK(doc.at("samples").size() == 8);
    const std::string jsonl = run_cli("eval '" + f.spec + "' --at 1 --columns t --format jsonl").out;
    CHECK(jsonl == "{\"body\":\"table\",\"t\":1}\n{\"body\":\"slider\",\"t\":1}\n{\"body\":\"camera\",\"t\":1}\n"
                   "{\"body\":\"lamp\",\"t\":1}\n");
}

TEST_CASE("scene cli: --body NAME writes that body's rows of the full output, as one body's output") {
    SceneFixture f;
    for (const std::string format : {"csv", "jsonl"}) {
        CAPTURE(format);
        const CommandResult all = run_cli("eval '" + f.spec + "' --dt 0.5 --format " + format);
        REQUIRE(all.status == 0);
        for (std::size_t i = 0; i < kBodies.size(); ++i) {
            const CommandResult one = run_cli("eval '" + f.spec + "' --dt 0.5 --format " + format + " --body " + kBodies[i]);
            REQUIRE_MESSAGE(one.status == 0, one.err);
            const auto full = lines_of(all.out), mine = lines_of(one.out);
            const std::string prefix = format == "csv" ? kBodies[i] + "," : "{\"body\":\"" + kBodies[i] + "\",";
            std::vector<std::string> expected;
            if (format == "csv") expected.push_back(full.front().substr(std::string("body,").size()));
            for (const std::string& line : full)
                if (line.rfind(prefix, 0) == 0) expected.push_back((format == "csv" ? "" : "{") + line.substr(prefix.size()));
            CHECK(mine == expected);
        }
    }
    // The default header of one body, and the JSON document named after the body with no "bodies".
    const CommandResult one = run_cli("eval '" + f.spec + "' --dt 1 --body camera --format json");
    REQUIRE(one.status == 0);
    const auto doc = nlohmann::json::parse(one.out);
    CHECK(doc.at("name") == "camera");
    CHECK_FALSE(doc.contains("bodies"));
    CHECK_FALSE(doc.at("samples").at(0).contains("body"));
    const CommandResult npy = run_cli("eval '" + f.spec + "' --dt 1 --body camera -o '" + f.path("camera.npy") + "'");
    REQUIRE(npy.status == 0);
    const OutputTable table = read_output_table(f.path("camera.npy"));
    CHECK_FALSE(table.body_column);
    CHECK(table.rows() == 4);
}

TEST_CASE("scene cli: --frame parent gives each body's state in its parent's frame") {
    SceneFixture f;
    const std::vector<double> times = every(f.scene, 0.5);
    const CommandResult r = run_cli("eval '" + f.spec + "' --dt 0.5 --frame parent -o '" + f.path("parent.csv") + "'");
    REQUIRE_MESSAGE(r.status == 0, r.err);
    const OutputTable parent = read_output_table(f.path("parent.csv"));
    check_table(parent, sampled(f.scene, times, SceneFrame::parent), kBodies);
    // A body without a parent is the same in both frames; the slider is not.
    REQUIRE(run_cli("eval '" + f.spec + "' --dt 0.5 -o '" + f.path("world.csv") + "'").status == 0);
    const OutputTable world = read_output_table(f.path("world.csv"));
    bool slider_differs = false;
    for (std::size_t row = 0; row < world.rows(); ++row)
        for (std::size_t c = 0; c < world.columns.size(); ++c) {
            if (world.body(row) == "slider") slider_differs = slider_differs || world.at(row, c) != parent.at(row, c);
            if (world.body(row) == "table") CHECK(world.at(row, c) == parent.at(row, c));
        }
    CHECK(slider_differs);
    // --body with --frame parent: that body's rows of the parent-frame output.
    const CommandResult slider = run_cli("eval '" + f.spec + "' --dt 0.5 --frame parent --body slider --columns t,px,qz");
    REQUIRE(slider.status == 0);
    const auto rows = csv_numbers(slider.out);
    REQUIRE(rows.size() == times.size());
    const std::vector<State> states = sampled(f.scene, times, SceneFrame::parent);
    for (std::size_t k = 0; k < rows.size(); ++k) {
        CHECK(rows[k][1] == states[k * 4 + 1].position.x);
        CHECK(rows[k][2] == states[k * 4 + 1].orientation.z);
    }
}

TEST_CASE("scene cli: --velocity step, --body-frame and --precision apply per body") {
    SceneFixture f;
    const std::vector<double> times = every(f.scene, 0.25);
    const CommandResult r = run_cli("eval '" + f.spec + "' --dt 0.25 --velocity step -o '" + f.path("step.npy") + "'");
    REQUIRE_MESSAGE(r.status == 0, r.err);
    check_table(read_output_table(f.path("step.npy")), sampled(f.scene, times, SceneFrame::world, 0.25), kBodies);
    // A step shorter than the doubles' spacing at the scene's range, named as given.
    const CommandResult tiny = run_cli("eval '" + f.spec + "' --samples 3 --velocity step --step 1e-300");
    CHECK(tiny.status == 2);
    CHECK(tiny.err.find("--step = 1e-300 is shorter than") != std::string::npos);
    CHECK(tiny.err.find("the scene's time range [0.5, 4]") != std::string::npos);
    const CommandResult body_frame = run_cli("eval '" + f.spec + "' --at 2 --body-frame --columns wx,wy,wz --precision 3");
    REQUIRE(body_frame.status == 0);
    CHECK(lines_of(body_frame.out).size() == 5);
}

TEST_CASE("scene cli: the window, --at and --outside take the scene's time range") {
    SceneFixture f;
    const CommandResult early = run_cli("eval '" + f.spec + "' --at 0.25");
    CHECK(early.status == 2);
    CHECK(early.err == "scriptmotion: error: --at = 0.25 is outside the scene's time range [0.5, 4]\n");
    const CommandResult clamped = run_cli("eval '" + f.spec + "' --at 0.25 --outside clamp --columns t");
    REQUIRE(clamped.status == 0);
    CHECK(clamped.out == "body,t\ntable,0.5\nslider,0.5\ncamera,0.5\nlamp,0.5\n");
    const CommandResult window = run_cli("eval '" + f.spec + "' --from 1 --to 2 --samples 3 --columns t --body lamp");
    REQUIRE(window.status == 0);
    CHECK(window.out == "t\n1\n1.5\n2\n");
}

TEST_CASE("scene cli: --max-samples counts the rows, times times bodies") {
    SceneFixture f;
    const CommandResult over = run_cli("eval '" + f.spec + "' --samples 10 --max-samples 39");
    CHECK(over.status == 2);
    CHECK(over.err == "scriptmotion: error: --samples 10 x 4 bodies = 40 rows is above the limit of 39 "
                      "(raise it with --max-samples)\n");
    CHECK(run_cli("eval '" + f.spec + "' --samples 10 --max-samples 40").status == 0);
    CHECK(run_cli("eval '" + f.spec + "' --samples 10 --max-samples 10 --body table").status == 0);
    const CommandResult dt = run_cli("eval '" + f.spec + "' --dt 0.5 --max-samples 31");
    CHECK(dt.status == 2);
    CHECK(dt.err.find("--dt asks for 8 samples x 4 bodies = 32 rows, above the limit of 31") != std::string::npos);
}

TEST_CASE("scene cli: the co-process answers each time with every body's row") {
    SceneFixture f;
    const CommandResult r = run_cli("eval '" + f.spec + "' --times - --format jsonl", "1\n\n 2.5 \r\n4\n");
    REQUIRE_MESSAGE(r.status == 0, r.err);
    const OutputTable table = parse_output_table(r.out, "answers");
    check_table(table, sampled(f.scene, {1, 2.5, 4}), kBodies);
    // A bad line stops it at its place, the answers before it written.
    const CommandResult bad = run_cli("eval '" + f.spec + "' --times - --columns t --body slider", "1\n9\n2\n");
    CHECK(bad.status == 2);
    CHECK(bad.out == "t\n1\n");
    CHECK(bad.err == "scriptmotion: error: <stdin>:2:1: t = 9 is outside the scene's time range [0.5, 4]\n");
    // npy needs the row count first: refused with --times, for a scene too.
    CHECK(run_cli("eval '" + f.spec + "' --times - --format npy", "1\n").status == 2);
}

TEST_CASE("scene cli: refusals exit 2 and write no output file") {
    SceneFixture f;
    write_file(f.scratch / "one.yaml", kConstantSpeedSpec);
    const std::string one = f.path("one.yaml");
    struct Case {
        std::string args, message;
    };
    const std::vector<Case> cases = {
        {"'" + f.spec + "' --dt 1 --body slidr",
         "scriptmotion: error: --body: no body 'slidr' in the scene (bodies: 'table', 'slider', 'camera', 'lamp'), did you mean "
         "'slider'?\n"},
        {"'" + f.spec + "' --dt 1 --body gantry",
         "scriptmotion: error: --body: no body 'gantry' in the scene (bodies: 'table', 'slider', 'camera', 'lamp')\n"},
        {"'" + one + "' --dt 1 --body scripted_body",
         "scriptmotion: error: --body applies to a scene (a spec with 'bodies')\n"},
        {"'" + one + "' --dt 1 --frame world", "scriptmotion: error: --frame applies to a scene (a spec with 'bodies')\n"},
        {"'" + one + "' --dt 1 --frame parent", "scriptmotion: error: --frame applies to a scene (a spec with 'bodies')\n"},
        {"'" + f.spec + "' --dt 1 --columns body,t",
         "scriptmotion: error: --columns: 'body' is not chosen: a scene's output has it first whenever it holds several "
         "bodies; list the numeric columns only\n"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.args);
        const std::string out = f.path("out.csv");
        const CommandResult r = run_cli("eval " + c.args + " -o '" + out + "'");
        CHECK(r.status == 2);
        CHECK(r.err == c.message);
        CHECK_FALSE(std::filesystem::exists(out));
    }
    CHECK(run_cli("eval '" + f.spec + "' --dt 1 --frame sideways").status == 2);
}

TEST_CASE("scene cli: diff compares scene outputs body by body in every format") {
    SceneFixture f;
    for (const std::string format : {"csv", "tsv", "json", "jsonl", "npy"})
        REQUIRE(run_cli("eval '" + f.spec + "' --dt 0.5 -o '" + f.path("a." + format) + "'").status == 0);
    for (const std::string format : {"tsv", "json", "jsonl", "npy"}) {
        CAPTURE(format);
        const CommandResult same = run_cli("diff '" + f.path("a.csv") + "' '" + f.path("a." + format) + "'");
        CHECK(same.status == 0);
        CHECK(same.out.find("agree: 32 rows, 20 columns, all 640 values within tolerance") != std::string::npos);
        CHECK(same.out.find("column  max_abs_diff  row  body  t") != std::string::npos);
    }
    // One value of the camera's changed: a difference, reported with its row and body.
    auto lines = lines_of(read_file(f.path("a.csv")));
    REQUIRE(lines[7].rfind("camera,1,", 0) == 0);
    lines[7].replace(0, lines[7].find(',', 9), "camera,1,1234");
    std::string changed;
    for (const auto& line : lines) changed += line + "\n";
    write_file(f.scratch / "changed.csv", changed);
    const CommandResult differ = run_cli("diff '" + f.path("a.npy") + "' '" + f.path("changed.csv") + "'");
    CHECK(differ.status == 1);
    CHECK(differ.out.find("differ: 1 of 640 values beyond tolerance, in 1 column; the first at row 7, t = 1, body 'camera' "
                          "(px)") != std::string::npos);
    // Two rows' bodies swapped: not comparable, the row and both names said.
    std::swap(lines[1], lines[2]);
    std::string swapped;
    for (const auto& line : lines) swapped += line + "\n";
    write_file(f.scratch / "swapped.csv", swapped);
    const CommandResult mixed = run_cli("diff '" + f.path("a.jsonl") + "' '" + f.path("swapped.csv") + "'");
    CHECK(mixed.status == 2);
    CHECK(mixed.err == "scriptmotion: error: " + f.path("a.jsonl") + " and " + f.path("swapped.csv") +
                           " cannot be compared: different bodies: row 1 is body 'table' in " + f.path("a.jsonl") +
                           ", 'slider' in " + f.path("swapped.csv") + "\n");
    // A scene's output against one body's: the body column is a column of its own.
    REQUIRE(run_cli("eval '" + f.spec + "' --dt 0.5 --body table -o '" + f.path("table.csv") + "'").status == 0);
    const CommandResult apart = run_cli("diff '" + f.path("a.json") + "' '" + f.path("table.csv") + "' --columns t");
    CHECK(apart.status == 2);
    CHECK(apart.err.find("different columns: body only in " + f.path("a.json")) != std::string::npos);
}

TEST_CASE("scene cli: the reader refuses a body column that is not one") {
    struct Case {
        std::string text, message;
    };
    const std::vector<Case> cases = {
        {"body,t\ntable,0\n,1\n", "f:3:1: body: an empty name"},
        {"body,t,body\n", "f:1:8: column 'body' is given twice in the header"},
        {"body\ntable\n", "f:1:1: no column in the header but 'body'"},
        {"{\"body\":\"a\",\"t\":0}\n{\"t\":1}\n", "f:2: 'body' is missing"},
        {"{\"t\":0}\n{\"body\":\"a\",\"t\":1}\n", "f:2: 'body' is not in the first sample"},
        {"{\"body\":1,\"t\":0}\n", "f:1: 'body' must be a string (the name of the row's body)"},
        {"{\"body\":\"a\",\"body\":\"b\",\"t\":0}\n", "f:1: 'body' is given twice"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.text);
        CHECK_THROWS_WITH_AS(parse_output_table(c.text, "f"), c.message.c_str(), OutputTableError);
    }
    const OutputTable table = parse_output_table("t,body,px\n0,a,1\n0,b,2\n1,a,3\n", "f");
    CHECK(table.columns == std::vector<Column>{Column::t, Column::px});
    CHECK(table.body_names == std::vector<std::string>{"a", "b"});
    CHECK(table.body(2) == "a");
    CHECK(table.at(2, 1) == 3);
}

TEST_CASE("scene cli: a scene's writer writes each state's body; one body's ignores the body") {
    WriterOptions options;
    options.columns = {Column::t};
    options.bodies = {{"a", "", "", std::nullopt}, {"bb", "a", "", std::nullopt}};
    State state;
    state.time = 1.5;
    std::ostringstream csv;
    auto writer = make_delimited_writer(csv, options, ',');
    writer->write(state, 1);
    writer->write(state, 0);
    CHECK_THROWS_AS(writer->write(state, 2), std::invalid_argument);
    writer->finish();
    CHECK(csv.str() == "body,t\nbb,1.5\na,1.5\n");
    options.bodies.clear();
    std::ostringstream plain;
    auto single = make_json_lines_writer(plain, options);
    single->write(state, 7);
    single->finish();
    CHECK(plain.str() == "{\"t\":1.5}\n");
}

TEST_CASE("scene cli: SceneRun writes time-major rows, or one body's") {
    const Scene scene = build_scene(parse_scene(kSceneSpec, "rig.yaml"));
    struct Recorder final : SampleSink {
        std::vector<std::pair<std::size_t, double>> rows;
        void write(const State& state, std::size_t body) override { rows.emplace_back(body, state.time); }
    };
    Recorder all, one;
    SceneRun(scene, SceneFrame::world, std::nullopt, std::nullopt).run(SampleTimes::listed({1, 2}), all);
    SceneRun(scene, SceneFrame::world, std::nullopt, 2).run(SampleTimes::listed({1, 2}), one);
    CHECK(all.rows == std::vector<std::pair<std::size_t, double>>{{0, 1}, {1, 1}, {2, 1}, {3, 1}, {0, 2}, {1, 2}, {2, 2}, {3, 2}});
    CHECK(one.rows == std::vector<std::pair<std::size_t, double>>{{2, 1}, {2, 2}});
    CHECK_THROWS_AS(SceneRun(scene, SceneFrame::world, std::nullopt, 4), std::invalid_argument);
}
