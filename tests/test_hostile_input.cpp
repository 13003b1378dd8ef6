// Hostile input: none of it may crash, hang, or cost memory out of proportion (scriptmotion(1) LIMITS).
// Each case must end with exit status 2 or 3 and a one-line message.

#include "test_support.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <random>

using namespace scriptmotion;
using namespace scriptmotion::test;
namespace fs = std::filesystem;

namespace {

// Peak resident memory of a child run, in KiB, by GNU time's %M when available.
CommandResult run_measured(const std::string& args, long& max_rss_kib) {
    const fs::path dir = temp_dir("rss");
    max_rss_kib = -1;
    const std::string time_command = "/usr/bin/time -f %M -o '" + (dir / "rss").string() + "' '" +
                                     std::string(SCRIPTMOTION_CLI) + "' " + args + " >/dev/null 2>'" +
                                     (dir / "err").string() + "'";
    const int raw = std::system(time_command.c_str());
    CommandResult measured;
    measured.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    measured.err = read_file(dir / "err");
    const std::string rss = read_file(dir / "rss");
    if (!rss.empty() && std::isdigit(static_cast<unsigned char>(rss[0]))) max_rss_kib = std::stol(rss);
    fs::remove_all(dir);
    return measured;
}

}  // namespace

TEST_CASE("hostile input: an alias bomb is refused before it expands") {
    std::string bomb = "scriptmotion: 1\na0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
    for (int i = 1; i < 9; ++i) {
        bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
        for (int k = 0; k < 10; ++k) bomb += (k ? ", *a" : "*a") + std::to_string(i - 1);
        bomb += "]\n";
    }
    const CommandResult r = run_cli("validate -", bomb);  // 10^9 nodes if expanded
    CHECK(r.status == 2);
    CHECK(r.err.find("through its aliases") != std::string::npos);
}

TEST_CASE("hostile input: deep nesting is an error, not a stack overflow") {
    for (const std::string open : {"[", "{a: ", "- "}) {
        std::string text = "scriptmotion: 1\npath: ";
        for (int i = 0; i < 100000; ++i) text += open == "- " ? "\n" + std::string(static_cast<std::size_t>(i % 50), ' ') + "- " : open;
        const CommandResult r = run_cli("validate -", text);
        INFO(open);
        CHECK(r.status == 2);
        CHECK(r.err.rfind("<stdin>:", 0) == 0);
    }
}

TEST_CASE("hostile input: a 100 MB file is refused without reading it all") {
    const fs::path dir = temp_dir("huge");
    const fs::path big = dir / "big.yaml";
    {
        std::ofstream out(big, std::ios::binary);
        out << "scriptmotion: 1\n";
        const std::string line = "# " + std::string(1000, 'x') + "\n";
        for (int i = 0; i < 100000; ++i) out << line;
    }
    REQUIRE(fs::file_size(big) > 100'000'000);
    long rss = 0;
    const CommandResult r = run_measured("validate '" + big.string() + "'", rss);
    CHECK(r.status == 2);
    CHECK(r.err.find("larger than 16 MiB") != std::string::npos);
    MESSAGE("100 MB spec: refused with peak memory " << rss << " KiB");
    if (rss > 0) CHECK(rss < 64 * 1024);
    fs::remove_all(dir);
}

TEST_CASE("hostile input: binary garbage, an empty file and a directory") {
    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 20; ++trial) {
        std::string garbage(4096, '\0');
        for (char& c : garbage) c = static_cast<char>(rng() % 256);
        if (trial % 2) std::replace(garbage.begin(), garbage.end(), '\0', 'x');  // also without NUL bytes
        const CommandResult r = run_cli("validate -", garbage);
        CHECK(r.status == 2);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
    CHECK(run_cli("validate -", "").status == 2);
    CHECK(run_cli("validate -", "\n\n# only a comment\n").status == 2);
    CHECK(run_cli("validate /").status == 3);
}

TEST_CASE("hostile input: a request for 10^15 samples is refused unless allowed") {
    const std::string spec = "'" + (fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "examples" / "01_simple_constant_speed.yaml").string() + "'";
    const CommandResult r = run_cli("eval " + spec + " --dt 4e-15");
    CHECK(r.status == 2);
    CHECK(r.err.find("above the limit of 1e+08 (raise it with --max-samples)") != std::string::npos);
    CHECK(run_cli("eval " + spec + " --samples 1000000000000000").status == 2);
    // Allowed by --max-samples, a modest request runs.
    CHECK(run_cli("eval " + spec + " --dt 1e-3 --max-samples 5000 --columns t").status == 0);
    CHECK(run_cli("eval " + spec + " --dt 1e-3 --max-samples 4000 --columns t").status == 2);
}

TEST_CASE("hostile input: a full disk or a read-only folder leaves no partial file") {
    const std::string spec = "'" + (fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "examples" / "01_simple_constant_speed.yaml").string() + "'";
    if (fs::exists("/dev/full")) {
        const fs::path err = temp_dir("full") / "err";
        const std::string command = "'" + std::string(SCRIPTMOTION_CLI) + "' eval " + spec + " --dt 1e-4 >/dev/full 2>'" + err.string() + "'";
        const int raw = std::system(command.c_str());
        CHECK(WEXITSTATUS(raw) == 3);
        CHECK(read_file(err).find("error") != std::string::npos);
        fs::remove_all(err.parent_path());
    }
    const fs::path dir = temp_dir("readonly");
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
    const CommandResult r = run_cli("eval " + spec + " --dt 0.5 -o '" + (dir / "out.csv").string() + "'");
    if (::geteuid() != 0) {  // root writes anywhere
        CHECK(r.status == 3);
        CHECK_FALSE(fs::exists(dir / "out.csv"));
    }
    fs::permissions(dir, fs::perms::owner_all);
    fs::remove_all(dir);
}
