// The command line: exit statuses, messages for bad option values, atomic -o, standard input.

#include "test_support.hpp"

#include <doctest/doctest.h>

#include <filesystem>

using namespace scriptmotion::test;
namespace fs = std::filesystem;

namespace {

std::string example(const std::string& name) {
    return "'" + (fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "examples" / name).string() + "'";
}

}  // namespace

TEST_CASE("cli: --version and --help") {
    const CommandResult version = run_cli("--version");
    CHECK(version.status == 0);
    CHECK(version.out.rfind("scriptmotion ", 0) == 0);
    const CommandResult help = run_cli("--help");
    CHECK(help.status == 0);
    CHECK(help.out.find("eval") != std::string::npos);
    CHECK(help.out.find("validate") != std::string::npos);
    CHECK(run_cli("eval --help").out.find("--dt") != std::string::npos);
    CHECK(run_cli("").status == 2);
    CHECK(run_cli("frobnicate").status == 2);
}

TEST_CASE("cli: bad option values exit 2 with a message and write nothing") {
    const std::string spec = example("01_simple_constant_speed.yaml");
    struct Case {
        std::string options, message;
    };
    const Case cases[] = {
        {"--dt -1", "scriptmotion: error: --dt '-1': expected a positive number of seconds\n"},
        {"--dt 0", "scriptmotion: error: --dt '0': expected a positive number of seconds\n"},
        {"--rate 0", "scriptmotion: error: --rate '0': expected a positive number of samples per second (at least 1e-308, so that 1/HZ is finite)\n"},
        {"--at abc", "scriptmotion: error: --at item 1: 'abc' is not a number\n"},
        {"--at 1,2,x", "scriptmotion: error: --at item 3: 'x' is not a number\n"},
        {"--at 9", "scriptmotion: error: --at = 9 is outside the motion's time range [0, 4]\n"},
        {"--from 3 --to 1 --dt 0.1", "scriptmotion: error: --from 3 is after --to 1\n"},
        {"--from -1 --dt 0.1", "scriptmotion: error: --from = -1 is outside the motion's time range [0, 4]\n"},
        {"--samples 1", "scriptmotion: error: --samples '1': expected an integer from 2 to 1e15\n"},
        {"--dt 0.1 --samples 3", "scriptmotion: error: --dt excludes --samples\n"},
        {"", "scriptmotion: error: give one of --dt, --rate, --samples, --at, --times\n"},
        {"--dt 1e-12", "scriptmotion: error: --dt asks for 4000000000001 samples, above the limit of 1e+08 (raise it with --max-samples)\n"},
        {"--format xml --dt 1", "scriptmotion: error: --format: unknown format 'xml' (expected csv, tsv, json, jsonl, npy, gltf, glb or usda)\n"},
    };
    for (const Case& c : cases) {
        const CommandResult r = run_cli("eval " + spec + " " + c.options);
        INFO(c.options);
        CHECK(r.status == 2);
        CHECK(r.err == c.message);
        CHECK(r.out.empty());
    }
}

TEST_CASE("cli: a missing spec or a directory is an I/O failure, exit 3") {
    CHECK(run_cli("eval /nonexistent/spec.yaml --dt 1").status == 3);
    CHECK(run_cli("validate /nonexistent/spec.yaml").status == 3);
    const CommandResult dir = run_cli("eval /tmp --dt 1");
    CHECK(dir.status == 3);
    CHECK(dir.err == "scriptmotion: error: /tmp: cannot read: is a directory\n");
}

TEST_CASE("cli: -o writes atomically and a failed run leaves the old file untouched") {
    const fs::path dir = temp_dir("atomic");
    const fs::path out = dir / "out.csv";
    write_file(out, "old contents\n");
    const CommandResult bad = run_cli("eval " + example("01_simple_constant_speed.yaml") + " --at 99 -o '" + out.string() + "'");
    CHECK(bad.status == 2);
    CHECK(read_file(out) == "old contents\n");
    const CommandResult good = run_cli("eval " + example("01_simple_constant_speed.yaml") + " --samples 3 -o '" + out.string() + "'");
    CHECK(good.status == 0);
    CHECK(good.out.empty());
    CHECK(read_file(out) == run_cli("eval " + example("01_simple_constant_speed.yaml") + " --samples 3").out);
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++files;
    CHECK(files == 1);  // no temporary file left behind
    CHECK(run_cli("eval " + example("01_simple_constant_speed.yaml") + " --dt 1 -o /nonexistent/dir/out.csv").status == 3);
    fs::remove_all(dir);
}

TEST_CASE("cli: a spec on standard input is named <stdin>") {
    const std::string spec = read_file(fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "examples" / "01_simple_constant_speed.yaml");
    const CommandResult ok = run_cli("eval - --samples 3", spec);
    CHECK(ok.status == 0);
    CHECK(ok.out == run_cli("eval " + example("01_simple_constant_speed.yaml") + " --samples 3").out);
    const CommandResult bad = run_cli("validate -", "scriptmotion: 2\n");
    CHECK(bad.status == 2);
    CHECK(bad.err == "<stdin>:1:15: error: scriptmotion: expected the format version, the integer 1, found '2'\n");
}

TEST_CASE("cli: eval samples per scriptmotion(1): --dt includes t1 within 1e-9 dt, --samples ends exactly") {
    const std::string spec = example("03_advanced_constant_speed.yaml");  // time range [1, 7]
    const auto dt = csv_numbers(run_cli("eval " + spec + " --dt 0.1 --columns t").out);
    REQUIRE(dt.size() == 61);
    CHECK(dt.front()[0] == 1);
    CHECK(dt.back()[0] == 7);
    CHECK(dt[30][0] == 1 + 30 * 0.1);  // computed, never accumulated
    const auto samples = csv_numbers(run_cli("eval " + spec + " --samples 7 --columns t").out);
    REQUIRE(samples.size() == 7);
    CHECK(samples.front()[0] == 1);
    CHECK(samples.back()[0] == 7);
    const auto window = csv_numbers(run_cli("eval " + spec + " --from 2 --to 3 --dt 0.25 --columns t").out);
    REQUIRE(window.size() == 5);
    CHECK(window.back()[0] == 3);
    const auto at = csv_numbers(run_cli("eval " + spec + " --at 1.5,2,6.75 --columns t,s").out);
    REQUIRE(at.size() == 3);
    CHECK(at[1][0] == 2);
}

TEST_CASE("cli: validate prints warnings and exits 0") {
    const CommandResult r = run_cli("validate -", R"(scriptmotion: 1
path: {bspline: {points: [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 1, 0]]}}
timing: {constant_speed: {duration: 1}}
)");
    CHECK(r.status == 0);
    CHECK(r.err == "<stdin>:2:27: warning: path.bspline.points[0]: control points 0 to 2 are collinear: the path's derivative may vanish near them\n");
}
