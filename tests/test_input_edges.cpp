// Input at the edges (issue 14, groups 4 to 6): numeric options outside their meaning, user text
// quoted in messages (escaped, cut short, located), and spec text that is not plain UTF-8 YAML
// with LF line breaks (other encodings, line breaks, tags). Every error is exit status 2 with a
// located message and nothing on standard output.

#include "test_support.hpp"

#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/sampling/sampling.hpp>

#include <doctest/doctest.h>

#include <filesystem>

using namespace scriptmotion;
using namespace scriptmotion::test;
namespace fs = std::filesystem;

namespace {

const fs::path kExample = fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "examples" / "01_simple_constant_speed.yaml";

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

// A small spec over the time range [0, 4].
constexpr const char* kSpec =
    "scriptmotion: 1\n"
    "name: edges\n"
    "path:\n"
    "  bspline:\n"
    "    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]\n"
    "timing:\n"
    "  ease_in_out: {start: 0, duration: 4}\n";

// The error of a command that must fail with exit 2, a one-line message and no output.
std::string refused(const CommandResult& r) {
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(!r.err.empty());
    CHECK(r.err.find('\n') == r.err.size() - 1);
    return r.err;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
        text.replace(at, from.size(), to);
    }
    return text;
}

}  // namespace

// ---- Group 4: numeric options ----------------------------------------------------------------

TEST_CASE("input edges: every numeric option refuses NaN, infinities and values outside its meaning") {
    const ScratchDir dir("edges-options");
    write_file(dir.path / "a.csv", run_cli("eval " + quoted(kExample) + " --samples 3").out);
    const std::string spec = quoted(kExample);
    const std::string a = quoted(dir.path / "a.csv");
    struct Case {
        std::string command;  // before the option
        std::string option;
        std::vector<std::string> values;
        std::string expected;
    };
    const std::string eval = "eval " + spec + " -o out.csv";
    const std::string eval_dt = eval + " --dt 1";
    const std::string plot = "plot " + spec + " -o out.svg";
    const std::vector<Case> cases = {
        {eval, "--dt", {"nan", "inf", "-inf", "0", "-0", "-1", "abc", "0x10", "1e999", "", "1,5"}, "a positive number of seconds"},
        {eval, "--rate", {"nan", "inf", "0", "-5", "1e-309", "5e-324"},
         "a positive number of samples per second (at least 1e-308, so that 1/HZ is finite)"},
        {eval, "--samples", {"-5", "-1", "0", "1", "2.5", "1e16", "nan", "inf", "18446744073709551611"},
         "an integer from 2 to 1e15"},
        {eval_dt, "--max-samples", {"0", "-1", "1.5", "1e16", "nan", "inf"}, "an integer from 1 to 1e15"},
        {eval_dt, "--precision", {"0", "18", "-3", "2.5", "nan", "inf"}, "an integer from 1 to 17"},
        {eval, "--tolerance", {"0", "-1e-3", "nan", "inf"}, "a positive finite number"},
        {eval_dt, "--mesh-size", {"0", "-1", "nan", "inf"}, "a positive finite number"},
        {eval_dt, "--from", {"nan", "inf", "-inf", "x"}, "a finite time"},
        {eval_dt, "--to", {"nan", "-inf", "1e400"}, "a finite time"},
        {"info " + spec, "--max-speed", {"-1", "nan", "inf"}, "a finite number >= 0"},
        {"info " + spec, "--max-accel", {"-1e-300", "nan"}, "a finite number >= 0"},
        {"info " + spec, "--max-angular-speed", {"-inf", "nan"}, "a finite number >= 0"},
        {"info " + spec, "--max-angular-accel", {"-2", "inf"}, "a finite number >= 0"},
        {"diff " + a + " " + a, "--abs", {"-1", "nan", "inf"}, "a finite number >= 0"},
        {"diff " + a + " " + a, "--rel", {"-0.5", "nan", "inf"}, "a finite number >= 0"},
        {plot, "--dt", {"0", "-1", "nan", "inf"}, "a positive number of seconds"},
        {plot, "--from", {"nan", "inf"}, "a finite time"},
        {plot, "--to", {"-inf"}, "a finite time"},
        {plot, "--scale-v", {"-1", "nan", "inf"}, "a finite number >= 0"},
        {plot, "--scale-a", {"-1", "-inf", "nan"}, "a finite number >= 0"},
    };
    for (const Case& c : cases) {
        for (const std::string& value : c.values) {
            const std::string command = c.command + " " + c.option + " '" + value + "'";
            CAPTURE(command);
            const std::string err = refused(run_cli_in(dir.path, command));
            // The option and the value as given, never a wrapped or converted one.
            CHECK(err == "scriptmotion: error: " + c.option + " '" + value + "': expected " + c.expected + "\n");
            CHECK_FALSE(fs::exists(dir.path / "out.csv"));
            CHECK_FALSE(fs::exists(dir.path / "out.svg"));
        }
    }
    // --option=value is read the same way.
    CHECK(refused(run_cli("eval " + spec + " --samples=-5")) ==
          "scriptmotion: error: --samples '-5': expected an integer from 2 to 1e15\n");
}

TEST_CASE("input edges: option values at the ends of their ranges are accepted") {
    const std::string spec = quoted(kExample);
    const auto rows = [&](const std::string& options) {
        const CommandResult r = run_cli("eval " + spec + " --columns t " + options);
        INFO(options << ": " << r.err);
        CHECK(r.status == 0);
        return r.out;
    };
    CHECK(rows("--samples 2") == "t\n0\n4\n");
    CHECK(rows("--samples 1e1") == rows("--samples 10"));          // integer-valued text
    CHECK(rows("--dt ' +0.5 '") == rows("--dt 0.5"));               // a '+' and spaces
    CHECK(rows("--rate 1e-308") == "t\n0\n4\n");                    // 1/HZ = 1e308, longer than the range
    CHECK(rows("--samples 2 --max-samples 2") == "t\n0\n4\n");
    CHECK(rows("--at 1 --max-samples 1") == "t\n1\n");
    CHECK(rows("--samples 3 --precision 1") == "t\n0\n2\n4\n");
    CHECK(rows("--samples 3 --precision 17") == "t\n0\n2\n4\n");
    CHECK(rows("--dt 1 --from -0 --to 2") == "t\n0\n1\n2\n");
    // Limits are still checked against the request.
    CHECK(refused(run_cli("eval " + spec + " --samples 3 --max-samples 2")) ==
          "scriptmotion: error: --samples 3 is above the limit of 2 (raise it with --max-samples)\n");
    CHECK(run_cli("plot " + spec + " --scale-v 0 --scale-a 0").status == 0);
    CHECK(run_cli("info " + spec + " --max-speed 0").status == 1);  // valid, and exceeded
    CHECK(run_cli("info " + spec + " --max-angular-speed 0").status == 0);
}

TEST_CASE("input edges: a --dt longer than the time range writes t0 and t1; other --dt output is unchanged") {
    const std::string spec = quoted(kExample);
    const auto rows = [&](const std::string& options) {
        const CommandResult r = run_cli("eval " + spec + " --columns t " + options);
        CHECK(r.status == 0);
        return r.out;
    };
    CHECK(rows("--dt 5") == "t\n0\n4\n");
    CHECK(rows("--dt 1e300") == "t\n0\n4\n");
    CHECK(rows("--dt 4") == "t\n0\n4\n");
    CHECK(rows("--dt 3") == "t\n0\n3\n");
    CHECK(rows("--dt 10 --from 1 --to 3") == "t\n1\n3\n");
    CHECK(rows("--dt 10 --from 2 --to 2") == "t\n2\n");
    // The full rows are those of the two ends.
    CHECK(run_cli("eval " + spec + " --dt 7").out == run_cli("eval " + spec + " --at 0,4").out);
    CHECK(refused(run_cli("eval " + spec + " --dt 5 --max-samples 1")) ==
          "scriptmotion: error: --dt asks for 2 samples, above the limit of 1 (raise it with --max-samples)\n");
    // A step so small that the count overflows a double: no computed inf in the message.
    const std::string tiny = refused(run_cli("eval " + spec + " --dt 5e-324"));
    CHECK(tiny == "scriptmotion: error: --dt asks for more than 1e+15 samples, above the limit of 1e+08 "
                  "(raise it with --max-samples)\n");

    // The library's rule, and the ordinary steps as before: t0 + k dt, the last exactly t1.
    const SampleTimes longer = SampleTimes::every(0, 4, 5);
    REQUIRE(longer.size() == 2);
    CHECK(longer[0] == 0);
    CHECK(longer[1] == 4);
    const SampleTimes point = SampleTimes::every(2, 2, 5);
    REQUIRE(point.size() == 1);
    CHECK(point[0] == 2);
    const SampleTimes steps = SampleTimes::every(0.1, 4, 0.3);
    REQUIRE(steps.size() == 14);
    for (std::size_t k = 0; k < steps.size(); ++k) CHECK(steps[k] == 0.1 + static_cast<double>(k) * 0.3);
    const SampleTimes exact = SampleTimes::every(0, 3, 0.1);
    REQUIRE(exact.size() == 31);
    CHECK(exact[30] == 3);
    CHECK(exact[29] == 29 * 0.1);
}

// ---- Group 5: user text in messages ----------------------------------------------------------

TEST_CASE("text quote: control characters, NUL, CR, DEL and bytes that are not UTF-8 are escaped") {
    using namespace std::string_literals;
    struct Case {
        std::string text, quoted;
    };
    const std::vector<Case> cases = {
        {"abc", "'abc'"},
        {"", "''"},
        {"a\0b"s, "'a\\x00b'"},
        {"a\rb\nc\td", "'a\\rb\\nc\\td'"},
        {"\x7f\x01\x1b[31m", "'\\x7f\\x01\\x1b[31m'"},
        {"back\\slash", "'back\\\\slash'"},
        {"it's", "'it\\'s'"},
        {"\xff\xfe", "'\\xff\\xfe'"},                      // never UTF-8
        {"\xc0\xaf", "'\\xc0\\xaf'"},                      // overlong
        {"\xed\xa0\x80", "'\\xed\\xa0\\x80'"},             // a surrogate
        {"\xe2\x82", "'\\xe2\\x82'"},                      // cut short
        {"\xf4\x90\x80\x80", "'\\xf4\\x90\\x80\\x80'"},    // above U+10FFFF
        {"\xc2\x9b" "1m", "'\\u009b1m'"},                  // C1 CSI
        {"a\xe2\x80\xaez", "'a\\u202ez'"},                 // right-to-left override
        {"caf\xc3\xa9 \xf0\x9f\x98\x80", "'caf\xc3\xa9 \xf0\x9f\x98\x80'"},  // UTF-8 kept
    };
    for (const Case& c : cases) {
        CAPTURE(c.text);
        CHECK(quote_text(c.text) == c.quoted);
    }
    CHECK(quote_text("say \"hi\"", '"') == "\"say \\\"hi\\\"\"");
    CHECK(quote_text("it's", 0) == "it's");
}

TEST_CASE("text quote: long text is cut at 80 characters, with its full length") {
    CHECK(quote_text(std::string(80, 'a')) == "'" + std::string(80, 'a') + "'");
    CHECK(quote_text(std::string(81, 'a')) == "'" + std::string(80, 'a') + "...' (81 bytes)");
    const std::string huge(10u << 20, 'x');
    const std::string q = quote_text(huge);
    CHECK(q == "'" + std::string(80, 'x') + "...' (10485760 bytes)");
    // Escapes count as what they show; a UTF-8 character as one and never split.
    CHECK(quote_text(std::string(30, '\0')) == "'" + [] { std::string s; for (int i = 0; i < 20; ++i) s += "\\x00"; return s; }() + "...' (30 bytes)");
    std::string accents;
    for (int i = 0; i < 100; ++i) accents += "\xc3\xa9";
    std::string eighty;
    for (int i = 0; i < 80; ++i) eighty += "\xc3\xa9";
    CHECK(quote_text(accents) == "'" + eighty + "...' (200 bytes)");
    CHECK(escape_text("abcdef", 3) == "abc...");
}

TEST_CASE("input edges: a 10 MB bad --times line gives a short, escaped message at FILE:LINE:COL") {
    const ScratchDir dir("edges-times");
    const fs::path times = dir.path / "times.txt";
    std::string bad = std::string("ab") + '\0' + "c\rd";
    bad += std::string((10u << 20) - bad.size(), 'x');
    write_file(times, "0\n\n   " + bad + "  \n1\n");
    const std::string command = "eval " + quoted(kExample) + " --columns t --times " + quoted(times);
    const std::string expected = "scriptmotion: error: " + times.string() + ":3:4: 'ab\\x00c\\rd" + std::string(70, 'x') +
                                 "...' (10485760 bytes) is not a number\n";
    // With -o nothing is written at all.
    const CommandResult to_file = run_cli_in(dir.path, command + " -o out.csv");
    CHECK(refused(to_file) == expected);
    CHECK(to_file.err.size() < 300);
    CHECK_FALSE(fs::exists(dir.path / "out.csv"));
    // To standard output, as a co-process: the header and the answers before the bad line only.
    const CommandResult streamed = run_cli(command);
    CHECK(streamed.status == 2);
    CHECK(streamed.err == expected);
    CHECK(streamed.out == "t\n0\n");

    // A short bad line: the time without its spaces, located at its first character.
    write_file(times, "1\n  \t 1.5\xff  \r\n");
    CHECK(refused(run_cli(command + " -o " + quoted(dir.path / "out.csv"))) ==
          "scriptmotion: error: " + times.string() + ":2:5: '1.5\\xff' is not a number\n");
    write_file(times, "1\n  9\n");
    CHECK(refused(run_cli(command + " -o " + quoted(dir.path / "out.csv"))) ==
          "scriptmotion: error: " + times.string() + ":2:3: t = 9 is outside the motion's time range [0, 4]\n");
    CHECK_FALSE(fs::exists(dir.path / "out.csv"));
}

TEST_CASE("input edges: --at items, --columns names and named choices are numbered, quoted and escaped") {
    const std::string spec = quoted(kExample);
    CHECK(refused(run_cli("eval " + spec + " --at '0,1,\t2x\xff'")) ==
          "scriptmotion: error: --at item 3: '\\t2x\\xff' is not a number\n");
    CHECK(refused(run_cli("eval " + spec + " --at '1,,2'")) == "scriptmotion: error: --at item 2: '' is not a number\n");
    const std::string long_item(100000, '7');
    const std::string err = refused(run_cli("eval " + spec + " --at '1," + long_item + "x'"));
    CHECK(err == "scriptmotion: error: --at item 2: '" + std::string(80, '7') + "...' (100001 bytes) is not a number\n");
    const std::string column = refused(run_cli("eval " + spec + " --dt 1 --columns 't,p\x7fx\x1b'"));
    CHECK(column.rfind("scriptmotion: error: --columns: unknown column 'p\\x7fx\\x1b' (columns: t, px,", 0) == 0);
    const std::string long_column = refused(run_cli("eval " + spec + " --dt 1 --columns 't," + std::string(100000, 'c') + "'"));
    CHECK(long_column.size() < 400);
    CHECK(long_column.find("...' (100000 bytes) (columns: t, px,") != std::string::npos);
    CHECK(refused(run_cli("eval " + spec + " --dt 1 --format 'x\ty'")).rfind("scriptmotion: error: --format: unknown format 'x\\ty' (", 0) == 0);
    CHECK(refused(run_cli("plot " + spec + " --view 'x\ty\x1b'")) ==
          "scriptmotion: error: --view: 'x\\ty\\x1b' is not one of auto, xy, xz, yz, iso\n");
    CHECK(refused(run_cli("eval " + spec + " --dt 1 --format gltf --up '" + std::string(1000, 'u') + "'")) ==
          "scriptmotion: error: --up: '" + std::string(80, 'u') + "...' (1000 bytes) is not one of y, z\n");
    CHECK(refused(run_cli("eval " + spec + " --dt 1 --format gltf --interpolation '\xff'")) ==
          "scriptmotion: error: --interpolation: '\\xff' is not one of cubic, linear\n");
}

TEST_CASE("input edges: diff locates a bad cell at FILE:LINE:COL and quotes at most 80 characters of it") {
    const ScratchDir dir("edges-diff");
    const fs::path good = dir.path / "good.csv";
    write_file(good, run_cli("eval " + quoted(kExample) + " --samples 3 --columns t,px").out);
    const fs::path bad = dir.path / "bad.csv";
    write_file(bad, "t,px\n0,0\n\n2," + std::string(10u << 20, 'y') + "\n4,4\n");
    const auto diff = [&](const fs::path& file) { return run_cli("diff " + quoted(good) + " " + quoted(file)); };
    const CommandResult huge = diff(bad);
    CHECK(refused(huge) == "scriptmotion: error: " + bad.string() + ":4:3: px: '" + std::string(80, 'y') +
                               "...' (10485760 bytes) is not a number\n");
    CHECK(huge.err.size() < 300);
    write_file(bad, "t\tpx\n0\t0\n2\t\x01\r3\xfe\n");
    CHECK(refused(diff(bad)) == "scriptmotion: error: " + bad.string() + ":3:3: px: '\\x01\\r3\\xfe' is not a number\n");
    write_file(bad, "\xef\xbb\xbft,p\x1bx\n");  // a byte order mark is not a column
    CHECK(refused(diff(bad)).rfind("scriptmotion: error: " + bad.string() + ":1:3: unknown column 'p\\x1bx' in the header", 0) == 0);
    write_file(bad, "{\"t\":0,\"px\":0}\n{\"t\\u0001\":1}\n");
    CHECK(refused(diff(bad)).rfind("scriptmotion: error: " + bad.string() + ":2: unknown key 't\\x01' (keys:", 0) == 0);
    // nlohmann's message holds the whole token it stopped in: bounded here.
    write_file(bad, "{\"t\":0,\"px\":\"" + std::string(1u << 20, 'z') + "\xff");
    const std::string json = refused(diff(bad));
    CHECK(json.rfind("scriptmotion: error: " + bad.string() + ":1: invalid JSON: ", 0) == 0);
    CHECK(json.size() < 600);
    CHECK(json.find('\xff') == std::string::npos);
    CHECK(refused(run_cli("diff " + quoted(good) + " " + quoted(good) + " --columns 't,\xff'"))
              .rfind("scriptmotion: error: --columns: unknown column '\\xff'", 0) == 0);
}

TEST_CASE("input edges: spec text in messages is quoted, escaped and bounded") {
    const std::string big_key(10u << 20, 'k');
    // An explicit key ("? KEY"): YAML limits implicit keys to 1024 characters.
    const CommandResult big = run_cli("validate -", std::string(kSpec) + "? " + big_key + "\n: 1\n");
    CHECK(refused(big) == "<stdin>:8:3: error: unknown key '" + std::string(80, 'k') +
                              "...' (10485760 bytes) (expected one of: scriptmotion, name, units, path, timing, keys, rotation, "
                              "parameterization, start_speed, end_speed, bodies)\n");
    CHECK(refused(run_cli("validate -", std::string(kSpec) + "\"a\\x01\\u202Eb\\r\": 1\n")) ==
          "<stdin>:8:1: error: unknown key 'a\\x01\\u202eb\\r' (expected one of: scriptmotion, name, units, path, timing, keys, "
          "rotation, parameterization, start_speed, end_speed, bodies)\n");
    const std::string digits = "1" + std::string(5000, '0');
    CHECK(refused(run_cli("validate -", replace_all(kSpec, "  bspline:\n", "  bspline:\n    degree: " + digits + "\n"))) ==
          "<stdin>:5:13: error: path.bspline.degree: the number 1" + std::string(79, '0') +
              "... (5001 bytes) does not fit in a double\n");
    CHECK(refused(run_cli("validate -", replace_all(kSpec, "  bspline:\n", "  bspline:\n    degree: 1" + std::string(20, '0') + "\n"))) ==
          "<stdin>:5:13: error: path.bspline.degree: expected an integer from -1000 to 1000, found 1" + std::string(20, '0') + "\n");
    const std::string text(1000, 't');
    const std::string found = refused(run_cli("validate -", replace_all(kSpec, "duration: 4", "duration: \"" + text + "\"")));
    CHECK(found == "<stdin>:7:37: error: timing.ease_in_out.duration: expected a number, found the string \"" +
                       std::string(80, 't') + "...\" (1000 bytes)\n");
    // yaml-cpp's own message, with the byte it stopped at.
    CHECK(refused(run_cli("validate -", "scriptmotion: 1\nname: \"a\\\xc3\xa9\"\n")) ==
          "<stdin>:2:11: error: YAML syntax error: unknown escape character: \\xc3\n");
}

// ---- Group 6: encoding, line breaks, tags ----------------------------------------------------

TEST_CASE("spec encoding: UTF-16 and UTF-32 are refused at 1:1, naming the encoding") {
    struct Case {
        std::string mark, encoding, family;
        std::size_t width;
        bool big_endian;
    };
    using namespace std::string_literals;
    const std::vector<Case> cases = {{"\xFF\xFE", "UTF-16LE", "UTF-16", 2, false},
                                     {"\xFE\xFF", "UTF-16BE", "UTF-16", 2, true},
                                     {"\xFF\xFE\0\0"s, "UTF-32LE", "UTF-32", 4, false},
                                     {"\0\0\xFE\xFF"s, "UTF-32BE", "UTF-32", 4, true}};
    for (const Case& c : cases) {
        CAPTURE(c.encoding);
        std::string text = c.mark;
        for (const char ch : std::string(kSpec)) {
            std::string unit(c.width, '\0');
            unit[c.big_endian ? c.width - 1 : 0] = ch;
            text += unit;
        }
        for (const char* command : {"validate -", "eval - --dt 1"}) {
            CHECK(refused(run_cli(command, text)) ==
                  "<stdin>:1:1: error: the spec is " + c.encoding + " text (it starts with the " + c.encoding +
                      " byte order mark), but a spec must be UTF-8: convert it, e.g. with iconv -f " + c.family +
                      " -t UTF-8\n");
        }
    }
    // Without a mark, UTF-16 shows as NUL bytes: the first is located.
    std::string utf16;
    for (const char ch : std::string(kSpec)) utf16 += std::string{ch, '\0'};
    CHECK(refused(run_cli("validate -", utf16)) ==
          "<stdin>:1:2: error: a NUL byte (\\x00): the spec is not UTF-8 text (a UTF-16 or UTF-32 file, or a binary one?)\n");
}

TEST_CASE("spec encoding: a UTF-8 byte order mark is skipped; columns after it are the same") {
    const CommandResult plain = run_cli("eval - --samples 5 --format json", kSpec);
    const CommandResult marked = run_cli("eval - --samples 5 --format json", "\xEF\xBB\xBF" + std::string(kSpec));
    CHECK(plain.status == 0);
    CHECK(marked.status == 0);
    CHECK(marked.out == plain.out);
    const std::string flow = "{scriptmotion: 1, nmae: x}\n";
    const std::string expected = "<stdin>:1:19: error: unknown key 'nmae', did you mean 'name'? (expected one of: "
                                 "scriptmotion, name, units, path, timing, keys, rotation, parameterization, start_speed, end_speed, bodies)\n";
    CHECK(refused(run_cli("validate -", flow)) == expected);
    CHECK(refused(run_cli("validate -", "\xEF\xBB\xBF" + flow)) == expected);
}

TEST_CASE("spec encoding: each kind of bad byte is an error at its line and column") {
    struct Case {
        std::string name_value;  // the text after "name: " on line 2
        int column;
        std::string message;
    };
    const std::vector<Case> cases = {
        {"\xc3\xa9\xc3\xa9\xff", 11, "the spec is not valid UTF-8: byte \\xff never appears in UTF-8 (save the file as UTF-8)"},
        {"\xf4\x90\x80\x80", 7,
         "the spec is not valid UTF-8: \\xf4\\x90\\x80\\x80 encodes U+110000, above U+10FFFF, the last Unicode character "
         "(save the file as UTF-8)"},
        {"ab\xe2\x82", 9, "the spec is not valid UTF-8: \\xe2\\x82 is the start of a UTF-8 sequence cut short (save the file as UTF-8)"},
        {"\xe0\x80\xaf", 7, "the spec is not valid UTF-8: \\xe0\\x80\\xaf is an overlong encoding of U+002F, not allowed in UTF-8 (save the file as UTF-8)"},
        {"\xf0\x82\x82\xac", 7, "the spec is not valid UTF-8: \\xf0\\x82\\x82\\xac is an overlong encoding of U+20AC, not allowed in UTF-8 (save the file as UTF-8)"},
        {"\xed\xbf\xbf", 7, "the spec is not valid UTF-8: \\xed\\xbf\\xbf encodes U+DFFF, a UTF-16 surrogate, not allowed in UTF-8 (save the file as UTF-8)"},
        {"x\xc2\x9b", 8, "a control character (\\u009b), which YAML does not allow in a file; to put it in a string, write it as the escape \"\\u009b\" in double quotes"},
        {"x\x7f", 8, "a control character (\\x7f), which YAML does not allow in a file; to put it in a string, write it as the escape \"\\x7f\" in double quotes"},
        {"x\xef\xbf\xbe", 8, "a control character (\\ufffe), which YAML does not allow in a file; to put it in a string, write it as the escape \"\\ufffe\" in double quotes"},
        {std::string("x") + '\0', 8, "a NUL byte (\\x00): the spec is not UTF-8 text (a UTF-16 or UTF-32 file, or a binary one?)"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.message);
        const std::string text = replace_all(kSpec, "name: edges\n", "name: " + c.name_value + "\n");
        for (const char* command : {"validate -", "eval - --dt 1"}) {
            CHECK(refused(run_cli(command, text)) == "<stdin>:2:" + std::to_string(c.column) + ": error: " + c.message + "\n");
        }
    }
    // Valid UTF-8 of every length, NEL and tabs are fine, and reach the output as they are.
    const std::string name = "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\xc2\x85";
    const CommandResult ok = run_cli("eval - --samples 2 --format json", replace_all(kSpec, "name: edges", "name: \"" + name + "\"\t"));
    CHECK(ok.status == 0);
    CHECK(ok.out.find("\"name\":\"" + name + "\"") != std::string::npos);
}

TEST_CASE("spec line breaks: CR, CRLF and a mix are line breaks, with the same lines and columns") {
    const std::string lf = read_file(kExample);
    const std::string cr = replace_all(lf, "\n", "\r");
    const std::string crlf = replace_all(lf, "\n", "\r\n");
    std::string mixed;
    int line = 0;
    for (const char c : lf) {
        if (c != '\n') {
            mixed += c;
            continue;
        }
        mixed += std::vector<std::string>{"\n", "\r", "\r\n"}[static_cast<std::size_t>(line++ % 3)];
    }
    const CommandResult reference = run_cli("eval - --samples 7 --format json", lf);
    REQUIRE(reference.status == 0);
    for (const std::string& text : {cr, crlf, mixed}) {
        CHECK(run_cli("eval - --samples 7 --format json", text).out == reference.out);
    }
    // An error after many lines is located identically.
    const std::string broken = replace_all(lf, "duration: 4}", "duration: 4, strat: 1}");
    const std::string located = refused(run_cli("validate -", broken));
    CHECK(located.rfind("<stdin>:23:43: error: timing.constant_speed: unknown key 'strat', did you mean 'start'?", 0) == 0);
    for (const std::string& text : {replace_all(broken, "\n", "\r"), replace_all(broken, "\n", "\r\n")}) {
        CHECK(refused(run_cli("validate -", text)) == located);
    }
    // Inside a block scalar a CR is a line break too: the text holds LF.
    const std::string block = replace_all(kSpec, "name: edges\n", "name: |\n  two\n  lines\n");
    const CommandResult lf_block = run_cli("eval - --samples 2 --format json", block);
    CHECK(lf_block.out.find("\"name\":\"two\\nlines\\n\"") != std::string::npos);
    CHECK(run_cli("eval - --samples 2 --format json", replace_all(block, "\n", "\r")).out == lf_block.out);
}

TEST_CASE("spec tags: YAML's own tags work on the nodes they fit") {
    const std::string tagged =
        "!!map\n"
        "scriptmotion: !!int 1\n"
        "name: !!str edges\n"
        "path: !!map\n"
        "  bspline:\n"
        "    degree: !!int 0x3\n"
        "    points: !!seq [[0, 0, !!float 0], [!!int 1, 2.0, 0], !!seq [3, 3, 1], [4, 1, !!float 2]]\n"
        "    closed: !!bool false\n"
        "timing:\n"
        "  ease_in_out: {start: !!float 0, duration: !!float 4}\n"
        "rotation: {follow_path: !!null }\n";
    const std::string plain =
        "scriptmotion: 1\nname: edges\npath:\n  bspline:\n    degree: 3\n"
        "    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]\n    closed: false\n"
        "timing:\n  ease_in_out: {start: 0, duration: 4}\nrotation: {follow_path: }\n";
    const CommandResult a = run_cli("eval - --samples 9 --format json", tagged);
    const CommandResult b = run_cli("eval - --samples 9 --format json", plain);
    CHECK(a.status == 0);
    CHECK(a.err.empty());
    CHECK(a.out == b.out);
    // !!str makes a number a string (the name), and ! does the same.
    const CommandResult named = run_cli("eval - --samples 2 --format json", replace_all(kSpec, "name: edges", "name: ! 42"));
    CHECK(named.out.find("\"name\":\"42\"") != std::string::npos);
}

TEST_CASE("spec tags: a tag that does not fit its node, or is not YAML's own, names the key path") {
    struct Case {
        std::string from, to, message;
    };
    const std::vector<Case> cases = {
        {"duration: 4", "duration: !!int 4.5",
         "7:37: error: timing.ease_in_out.duration: the tag !!int does not fit '4.5': !!int is for an integer (such as 4, -7, 0x1f or 0o17)"},
        {"duration: 4", "duration: !!float abc",
         "7:37: error: timing.ease_in_out.duration: the tag !!float does not fit 'abc': !!float is for a number (such as 4.5, 1e-3 or 4)"},
        {"duration: 4", "duration: !!float 0x10",
         "7:37: error: timing.ease_in_out.duration: the tag !!float does not fit '0x10': !!float is for a number (such as 4.5, 1e-3 or 4)"},
        {"duration: 4", "duration: !!float",
         "7:37: error: timing.ease_in_out.duration: the tag !!float does not fit an empty value: !!float is for a number (such as 4.5, 1e-3 or 4)"},
        {"duration: 4", "duration: !!str 4",
         "7:37: error: timing.ease_in_out.duration: expected a number, found the string \"4\" (tagged !!str)"},
        {"duration: 4", "duration: !!bool 4", "7:37: error: timing.ease_in_out.duration: the tag !!bool does not fit '4': !!bool is for true or false"},
        {"duration: 4", "duration: !!null 4", "7:37: error: timing.ease_in_out.duration: the tag !!null does not fit '4': !!null is for a null (~, null, or nothing)"},
        {"duration: 4", "duration: !!seq 4", "7:37: error: timing.ease_in_out.duration: the tag !!seq does not fit '4': !!seq is for a list"},
        {"duration: 4", "duration: !!timestamp 4",
         "7:37: error: timing.ease_in_out.duration: unsupported tag '!!timestamp' (the tags allowed are YAML's own !!str, "
         "!!int, !!float, !!bool, !!null, !!seq and !!map, where they fit the value)"},
        {"[1, 2, 0]", "[1, 2, !!int 0.5]",
         "5:32: error: path.bspline.points[1][2]: the tag !!int does not fit '0.5': !!int is for an integer (such as 4, -7, 0x1f or 0o17)"},
        {"points: [", "points: !!map [",
         "5:13: error: path.bspline.points: the tag !!map does not fit a list: !!map is for a mapping"},
        {"  ease_in_out: {", "  ease_in_out: !!str {",
         "7:16: error: timing.ease_in_out: the tag !!str does not fit a mapping: !!str is for a scalar"},
        {"  ease_in_out:", "  !x ease_in_out:",
         "7:3: error: timing: unsupported tag '!x' (the tags allowed are YAML's own !!str, !!int, !!float, !!bool, "
         "!!null, !!seq and !!map, where they fit the value)"},
        {"name: edges", "name: !<tag:example.com,2026:name> edges",
         "2:7: error: name: unsupported tag 'tag:example.com,2026:name' (the tags allowed are YAML's own !!str, !!int, "
         "!!float, !!bool, !!null, !!seq and !!map, where they fit the value)"},
    };
    for (const Case& c : cases) {
        const std::string text = replace_all(kSpec, c.from, c.to);
        CAPTURE(text);
        for (const char* command : {"validate -", "eval - --dt 1"}) {
            CHECK(refused(run_cli(command, text)) == "<stdin>:" + c.message + "\n");
        }
    }
    // Under a key that is not in the format, the path names the user's key, escaped.
    CHECK(refused(run_cli("validate -", std::string(kSpec) + "\"odd\\tkey\": {x: !!int y}\n")) ==
          "<stdin>:8:17: error: odd\\tkey.x: the tag !!int does not fit 'y': !!int is for an integer (such as 4, -7, 0x1f or 0o17)\n");
}

TEST_CASE("input edges: CLI11's own parse errors quote the arguments escaped and cut short") {
    // An unknown argument is repeated by CLI11; a terminal escape and a 100 kB argument must not reach stderr raw.
    const CommandResult escape = run_cli("eval x --bogus \"$(printf '\\033[31mred')\"");
    CHECK(escape.status == 2);
    CHECK(escape.out.empty());
    CHECK(escape.err.find('\x1b') == std::string::npos);
    CHECK(escape.err.find("\\x1b[31mred") != std::string::npos);
    const CommandResult huge = run_cli("eval x --bogus " + std::string(100000, 'a'));
    CHECK(huge.status == 2);
    CHECK(huge.err.size() < 500);
}

TEST_CASE("library: load_spec reads files only; read_spec reads a stream under the name given") {
    // "-" is standard input for the command line alone (cli/spec_input.cpp): the library
    // looks for a file of that name, which the test's working directory does not hold.
    CHECK_THROWS_WITH_AS(load_spec("-"), doctest::Contains("-: cannot open"), InputError);
    std::istringstream in("scriptmotion: 1\nname: streamed\n"
                          "path: {bspline: {degree: 2, points: [[0, 0, 0], [1, 1, 0], [2, 0, 0]]}}\n"
                          "timing: {constant_speed: {start: 0, duration: 2}}\n");
    CHECK(read_spec(in, "<stdin>").name == "streamed");
    std::istringstream bad("scriptmotion: 2\n");
    CHECK_THROWS_WITH_AS(read_spec(bad, "<stdin>"), doctest::Contains("<stdin>:1:"), SpecError);
}
