// specs/invalid: one broken rule per file, its first line "# expect: LINE:COL: error: MESSAGE".
// Each must give exactly that message (prefixed by the file name), exit status 2, and no output.

#include "test_support.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

using namespace scriptmotion::test;
namespace fs = std::filesystem;

TEST_CASE("invalid corpus: every file gives its expected message, exit 2 and no output") {
    const fs::path dir = fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "invalid";
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() == ".yaml") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    REQUIRE(files.size() >= 30);
    const fs::path out_dir = temp_dir("invalid");
    for (const fs::path& file : files) {
        const std::string text = read_file(file);
        const std::string prefix = "# expect: ";
        REQUIRE_MESSAGE(text.rfind(prefix, 0) == 0, file.filename().string() << " lacks its '# expect:' first line");
        const std::string expected = file.filename().string() + ":" + text.substr(prefix.size(), text.find('\n') - prefix.size());
        const std::string quoted = "'" + file.filename().string() + "'";
        // Run from the corpus folder so that the message names the file as given.
        for (const std::string& command : {"validate " + quoted, "eval " + quoted + " --dt 0.5 -o '" + (out_dir / "out.csv").string() + "'"}) {
            const CommandResult r = run_cli_in(dir, command);
            INFO(file.filename().string() << ": " << command);
            CHECK(r.status == 2);
            CHECK(r.err == expected + "\n");
            CHECK(r.out.empty());
            CHECK_FALSE(fs::exists(out_dir / "out.csv"));
        }
    }
    fs::remove_all(out_dir);
}
