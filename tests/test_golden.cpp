// Golden files: every example spec, sampled with tests/golden/options.txt, must reproduce its
// tests/golden/<example>.csv, compared with the tool's own `diff` to 1e-12 (absolute or
// relative): a change in the last bits is not a change of behaviour, anything larger is. The
// golden numbers themselves are checked independently by tests/reference/check_golden.py.

#include "test_support.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <filesystem>

using namespace scriptmotion::test;
namespace fs = std::filesystem;

namespace {

// Every example of specs/FOLDER reproduces tests/golden/SUBFOLDER/<example>.csv.
void check_golden_files(const std::string& folder, const fs::path& golden_folder, std::size_t at_least) {
    const fs::path root(SCRIPTMOTION_SOURCE_DIR);
    std::string options = read_file(root / "tests" / "golden" / "options.txt");
    options.erase(options.find_last_not_of("\n") + 1);
    std::vector<fs::path> specs;
    for (const auto& entry : fs::directory_iterator(root / "specs" / folder)) {
        if (entry.path().extension() == ".yaml") specs.push_back(entry.path());
    }
    std::sort(specs.begin(), specs.end());
    REQUIRE(specs.size() >= at_least);
    for (const fs::path& spec : specs) {
        const fs::path golden = golden_folder / (spec.stem().string() + ".csv");
        INFO(spec.filename().string());
        REQUIRE_MESSAGE(fs::exists(golden), "missing " << golden.string() << ": run scripts/update-golden "
                                                       << "specs/" << folder << "/" << spec.filename().string()
                                                       << " and check the numbers it prints");
        const fs::path output = temp_dir("golden") / "out.csv";
        const CommandResult e = run_cli("eval '" + spec.string() + "' " + options + " -o '" + output.string() + "'");
        CHECK(e.status == 0);
        CHECK(e.err.empty());
        const CommandResult d = run_cli("diff '" + golden.string() + "' '" + output.string() + "' --abs 1e-12 --rel 1e-12");
        CHECK_MESSAGE(d.status == 0, d.out << d.err);
        fs::remove_all(output.parent_path());
    }
}

}  // namespace

TEST_CASE("golden: every example reproduces its golden file exactly") {
    check_golden_files("examples", fs::path(SCRIPTMOTION_SOURCE_DIR) / "tests" / "golden", 4);
}

// Their numbers are checked independently by tests/scene_independent.py (composed again in numpy).
TEST_CASE("golden: every scene example reproduces its golden file (every body, a body column)") {
    check_golden_files("scenes", fs::path(SCRIPTMOTION_SOURCE_DIR) / "tests" / "golden" / "scenes", 3);
}

TEST_CASE("golden: one example in every other format reproduces its golden file") {
    const fs::path root(SCRIPTMOTION_SOURCE_DIR);
    const fs::path spec = root / "specs" / "examples" / "02_simple_ease_in_out.yaml";
    for (const std::string format : {"tsv", "json", "jsonl", "gltf"}) {
        const fs::path golden = root / "tests" / "golden" / "formats" / ("02_simple_ease_in_out." + format);
        INFO(golden.string());
        REQUIRE_MESSAGE(fs::exists(golden), "missing: run scripts/update-golden");
        const fs::path output = temp_dir("golden-" + format) / ("out." + format);
        CHECK(run_cli("eval '" + spec.string() + "' --samples 11 -o '" + output.string() + "'").status == 0);
        if (format == "gltf") {
            CHECK(read_file(output) == read_file(golden));  // float32 buffers: exact
        } else {
            const CommandResult d = run_cli("diff '" + golden.string() + "' '" + output.string() + "' --abs 1e-12 --rel 1e-12");
            CHECK_MESSAGE(d.status == 0, d.out << d.err);
        }
        fs::remove_all(output.parent_path());
    }
}

TEST_CASE("golden: the same input gives byte-identical output twice") {
    const fs::path spec = fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "examples" / "04_advanced_ease_in_out.yaml";
    const CommandResult first = run_cli("eval '" + spec.string() + "' --dt 0.001");
    const CommandResult second = run_cli("eval '" + spec.string() + "' --dt 0.001");
    CHECK(first.status == 0);
    CHECK(first.out.size() > 100000);
    CHECK(first.out == second.out);
}
