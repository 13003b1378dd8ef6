// `scriptmotion diff` and the library's reader of eval outputs (output_table.hpp): files that
// agree, that differ in one value, that differ in shape; exit statuses and messages.

#include "test_support.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/compare/output_table.hpp>
#include <scriptmotion/output/writers.hpp>
#include <scriptmotion/sampling/sampling.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

std::string quoted(const std::filesystem::path& path) { return std::string("'").append(path.string()).append("'"); }

// The test's scratch folder, with spec.yaml in it.
std::filesystem::path folder(const ScratchDir& scratch) {
    write_file(scratch / "spec.yaml", kConstantSpeedSpec);
    return scratch.path;
}

// eval spec.yaml OPTIONS -o FILE.
std::filesystem::path eval_to(const std::filesystem::path& dir, const std::string& file, const std::string& options) {
    const CommandResult result = run_cli("eval " + quoted(dir / "spec.yaml") + " " + options + " -o " + quoted(dir / file));
    REQUIRE(result.status == 0);
    return dir / file;
}

CommandResult diff(const std::filesystem::path& a, const std::filesystem::path& b, const std::string& options = "") {
    return run_cli("diff " + quoted(a) + " " + quoted(b) + " " + options);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Replaces the first occurrence of `from` (which must be there) in a file.
void edit(const std::filesystem::path& file, const std::string& from, const std::string& to) {
    std::string text = read_file(file);
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    write_file(file, text);
}

}  // namespace

TEST_CASE("diff: outputs of the same sampling agree, in any pair of formats") {
    const ScratchDir scratch("diff-agree");
    const auto dir = folder(scratch);
    const auto csv = eval_to(dir, "a.csv", "--dt 0.1");
    const auto tsv = eval_to(dir, "a.tsv", "--dt 0.1");
    const auto json = eval_to(dir, "a.json", "--dt 0.1");
    const auto jsonl = eval_to(dir, "a.jsonl", "--dt 0.1");
    const auto again = eval_to(dir, "b.csv", "--dt 0.1");
    for (const auto& [a, b] : std::vector<std::pair<std::filesystem::path, std::filesystem::path>>{
             {csv, again}, {csv, tsv}, {csv, json}, {json, jsonl}, {tsv, jsonl}}) {
        CAPTURE(a);
        CAPTURE(b);
        const CommandResult result = diff(a, b);
        CHECK(result.status == 0);
        CHECK(result.err.empty());
        CHECK(contains(result.out, "agree: 21 rows, 20 columns, all 420 values within tolerance\n"));
    }
    // Column order does not matter: columns are matched by name.
    const auto reordered = eval_to(dir, "r.csv", "--dt 0.1 --columns px,t,py,pz,vx,vy,vz,ax,ay,az,qw,qx,qy,qz,wx,wy,wz,alphax,alphay,alphaz");
    CHECK(diff(csv, reordered).status == 0);
    // Standard input as one side.
    CHECK(run_cli("diff - " + quoted(csv), read_file(json)).status == 0);
}

TEST_CASE("diff: one value that differs is found, with its column, row and time") {
    const ScratchDir scratch("diff-one");
    const auto dir = folder(scratch);
    const auto a = eval_to(dir, "a.csv", "--dt 0.5");
    const auto b = eval_to(dir, "b.csv", "--dt 0.5");
    // Row 2 is t = 0.5; its px is 0.8153544419949645 (see the CSV): change the last digit.
    const std::string row2 = read_file(a).substr(read_file(a).find("\n0.5,") + 1);
    const std::string px = row2.substr(4, row2.find(',', 4) - 4);
    REQUIRE(px.size() > 10);
    std::string changed = px;
    changed.back() = changed.back() == '9' ? '8' : static_cast<char>(changed.back() + 1);
    edit(b, "\n0.5," + px + ",", "\n0.5," + changed + ",");
    const double difference = std::abs(std::stod(changed) - std::stod(px));

    const CommandResult result = diff(a, b);
    CHECK(result.status == 1);
    CHECK(result.err.empty());
    CHECK(contains(result.out, "differ: 1 of 100 values beyond tolerance, in 1 column; the first at row 2, t = 0.5 (px)\n"));
    // The px line: its max difference, row 2, t 0.5, the two values, and 1 beyond.
    const auto line_at = result.out.find("\npx ");
    REQUIRE(line_at != std::string::npos);
    const std::string line = result.out.substr(line_at + 1, result.out.find('\n', line_at + 1) - line_at - 1);
    CHECK(contains(line, " " + number_text(difference) + " "));
    CHECK(contains(line, " 2 "));
    CHECK(contains(line, " 0.5 "));
    CHECK(contains(line, " " + px + " "));
    CHECK(line.substr(line.size() - 2) == " 1");

    // Within either tolerance it passes; below both it does not.
    CHECK(diff(a, b, "--abs " + number_text(difference * 2)).status == 0);
    CHECK(diff(a, b, "--rel 1e-15").status == 0);
    CHECK(diff(a, b, "--abs 1e-20 --rel 1e-20").status == 1);
    // --columns leaves px out: agree.
    CHECK(diff(a, b, "--columns t,py,pz").status == 0);
    CHECK(diff(a, b, "--columns px").status == 1);
}

TEST_CASE("diff: files of different shape cannot be compared (exit 2, saying which)") {
    const ScratchDir scratch("diff-shape");
    const auto dir = folder(scratch);
    const auto a = eval_to(dir, "a.csv", "--dt 0.1");
    struct Case {
        std::string file, options, message;
    };
    const std::vector<Case> cases = {
        {"columns.csv", "--dt 0.1 --columns t,px,py,pz,s",
         "cannot be compared: different columns: vx, vy, vz, ax, ay, az, qw, qx, qy, qz, wx, wy, wz, alphax, alphay, "
         "alphaz only in " + (dir / "a.csv").string() + "; s only in " + (dir / "columns.csv").string() + "\n"},
        {"rows.json", "--dt 0.2",
         "cannot be compared: different row counts: " + (dir / "a.csv").string() + " has 21 rows, " +
             (dir / "rows.json").string() + " has 11\n"},
        {"times.jsonl", "--samples 21 --to 1.9",
         "cannot be compared: different times: row 2 has t = 0.1 in " + (dir / "a.csv").string() +
             ", t = 0.095 in " + (dir / "times.jsonl").string() + "\n"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.file);
        const auto b = eval_to(dir, c.file, c.options);
        const CommandResult result = diff(a, b);
        CHECK(result.status == 2);
        CHECK(result.out.empty());
        CHECK(result.err == "scriptmotion: error: " + (dir / "a.csv").string() + " and " + b.string() + " " + c.message);
    }
    // Restricted to columns both have, different column sets compare.
    const auto part = eval_to(dir, "part.csv", "--dt 0.1 --columns t,px,py,pz,s");
    CHECK(diff(a, part, "--columns px,py,pz").status == 0);
    const CommandResult missing = diff(a, part, "--columns px,s");
    CHECK(missing.status == 2);
    CHECK(contains(missing.err, "different columns: " + (dir / "a.csv").string() + " has no s\n"));
    // Times are checked even when t is not compared.
    const auto shifted = eval_to(dir, "shifted.csv", "--samples 21 --to 1.9");
    CHECK(diff(a, shifted, "--columns px").status == 2);
}

TEST_CASE("diff: inputs that are not outputs of eval, and files that cannot be read") {
    const ScratchDir scratch("diff-bad");
    const auto dir = folder(scratch);
    const auto a = eval_to(dir, "a.csv", "--samples 3");
    write_file(dir / "bad.csv", "t,px\n0,1\n0.5,x\n");
    const CommandResult bad = diff(a, dir / "bad.csv");
    CHECK(bad.status == 2);
    CHECK(bad.err == "scriptmotion: error: " + (dir / "bad.csv").string() + ":3:5: px: 'x' is not a number\n");
    const CommandResult spec = diff(dir / "spec.yaml", a);
    CHECK(spec.status == 2);
    CHECK(contains(spec.err, "spec.yaml:1:1: unknown column 'scriptmotion: 1' in the header"));
    const CommandResult missing = diff(a, dir / "nothing.csv");
    CHECK(missing.status == 3);
    CHECK(contains(missing.err, "nothing.csv: cannot read"));
    const CommandResult directory = diff(a, dir);
    CHECK(directory.status == 3);
    CHECK(diff(a, a, "--abs -1").status == 2);
    CHECK(diff(a, a, "--rel nan").status == 2);
    CHECK(diff(a, a, "--columns t,bogus").status == 2);
    CHECK(run_cli("diff - -").status == 2);
}

TEST_CASE("output table: the reader's messages name the file, line or sample, and what is wrong") {
    struct Case {
        std::string text, message;
    };
    const std::vector<Case> cases = {
        {"", "f: empty (not an output of eval)"},
        {"t,px\n0,1,2\n", "f:2:5: more values than the 2 columns of the header"},
        {"t,px,py\n0,1\n", "f:2:4: 2 values, but the header has 3 columns"},
        {"t,px,t\n", "f:1:6: column 't' is given twice in the header"},
        {"t,px\n0,\n", "f:2:3: px: '' is not a number"},
        {"t\tpx\n0\t1e999\n", "f:2:3: px: '1e999' is not a number"},
        {"{\"t\":0,\"p\":[1,2]}\n", "f:1: 'p' must be an array of 3 numbers"},
        {"{\"t\":0,\"p\":3}\n", "f:1: 'p' must be an array of 3 numbers"},
        {"{\"t\":0}\n{\"t\":1,\"px\":2}\n", "f:2: 'px' is not in the first sample"},
        {"{\"t\":0,\"px\":1}\n{\"t\":1}\n", "f:2: 'px' is missing"},
        {"{\"t\":0,\"t\":1}\n", "f:1: 't' is given twice"},
        {"{\"t\":\"0\"}\n", "f:1: 't' must be a number, not a string"},
        {"{\"t\":0,\"p\":[1,2,3],\"px\":1}\n", "f:1: 'px' is given twice"},
        {"{\"time\":0}\n", "f:1: unknown key 'time' (keys: t, p, v, a, q, w, alpha, s, u, speed, or a column name: t, px, "
                           "py, pz, vx, vy, vz, ax, ay, az, qw, qx, qy, qz, wx, wy, wz, alphax, alphay, alphaz, s, u, speed)"},
        {"{\"scriptmotion\":2,\"samples\":[]}", "f: \"scriptmotion\" must be 1 (the only version of the output format)"},
        {"{\"name\":\"x\"}", "f: a JSON document without \"samples\""},
        {"{\"samples\":{}}", "f: \"samples\" must be an array"},
        {"{\"samples\":[1]}", "f: \"samples\" must hold objects"},
        {"{\"samples\":[{\"t\":0},{\"t\":1,\"s\":0}]}", "f: sample 2: 's' is not in the first sample"},
        {"{\"samples\":[{\"t\":0,\"p\":[0,0,{}]}]}", "f: sample 1: a sample holds only numbers and arrays of numbers"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.text);
        CHECK_THROWS_WITH_AS(parse_output_table(c.text, "f"), c.message.c_str(), OutputTableError);
    }
    // A JSON syntax error keeps nlohmann's position.
    CHECK_THROWS_WITH_AS(parse_output_table("{\"t\":0,}\n", "f"),
                         doctest::Contains("f:1: invalid JSON: parse error at line 1, column 8"), OutputTableError);
    CHECK_THROWS_WITH_AS(parse_output_table("{\"samples\":[\n{\"t\":0}\n", "f"),
                         doctest::Contains("f: invalid JSON: parse error at line 3"), OutputTableError);
}

TEST_CASE("output table: formats are told from the content, and numbers are read exactly") {
    const std::string csv = "t,px,speed\r\n0,0.1,-2.5e-300\r\n\r\n1,nan,3\r\n";
    const OutputTable a = parse_output_table(csv, "a");
    CHECK(a.format == TableFormat::csv);
    CHECK(a.columns == std::vector<Column>{Column::t, Column::px, Column::speed});
    REQUIRE(a.rows() == 2);
    CHECK(a.at(0, 1) == 0.1);
    CHECK(a.at(0, 2) == -2.5e-300);
    CHECK(std::isnan(a.at(1, 1)));

    const OutputTable b = parse_output_table("\xEF\xBB\xBFt\tpx\n0\t1\n", "b");
    CHECK(b.format == TableFormat::tsv);
    CHECK(b.values == std::vector<double>{0, 1});

    const OutputTable c = parse_output_table("{\"px\":1e-5,\"q\":[1,0,0,0],\"t\":12345678901234567890}\n", "c");
    CHECK(c.format == TableFormat::jsonl);
    CHECK(c.columns == std::vector<Column>{Column::px, Column::qw, Column::qx, Column::qy, Column::qz, Column::t});
    CHECK(c.at(0, 5) == 12345678901234567890.0);
    CHECK(c.at(0, 0) == 1e-5);

    const OutputTable d = parse_output_table(
        "{\"name\":\"x\",\"extra\":{\"samples\":[1]},\"samples\":[{\"t\":0,\"s\":null}],\"t0\":0}", "d");
    CHECK(d.format == TableFormat::json);
    REQUIRE(d.rows() == 1);
    CHECK(std::isnan(d.at(0, 1)));

    const OutputTable empty = parse_output_table("{\"scriptmotion\":1,\"samples\":[\n]}\n", "e");
    CHECK(empty.rows() == 0);
    CHECK(empty.columns.empty());
}

TEST_CASE("output table: a value passes when it is within either tolerance") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    struct Case {
        double a, b, abs, rel;
        bool within;
    };
    const std::vector<Case> cases = {
        {1, 1, 0, 0, true},
        {0.0, -0.0, 0, 0, true},
        {1, std::nextafter(1.0, 2.0), 0, 0, false},
        {1, 1.5, 0.5, 0, true},
        {1, 1.5, 0.49, 0, false},
        {100, 101, 0, 0.01, true},     // 1 <= 0.01 * 101
        {100, 101, 0, 0.0099, false},
        {100, 101, 0.5, 0.0099, false},
        {100, 101, 1, 0.0001, true},
        {nan, nan, 0, 0, true},
        {nan, 1, 1e300, 1, false},
        {inf, inf, 0, 0, true},
        {inf, -inf, 1e300, 1, false},
        {0, 1e-300, 1e-300, 0, true},
    };
    for (const Case& c : cases) {
        CAPTURE(c.a);
        CAPTURE(c.b);
        CHECK(within_tolerance(c.a, c.b, {c.abs, c.rel}) == c.within);
        CHECK(within_tolerance(c.b, c.a, {c.abs, c.rel}) == c.within);
    }
    // compare_tables reports the max difference, where it is and how many are beyond.
    OutputTable a = parse_output_table("t,px,py\n0,1,5\n1,2,6\n2,3,7\n", "a");
    OutputTable b = parse_output_table("py,t,px\n5,0,1\n6.5,1,2\n7.25,2,3\n", "b");
    const Comparison comparison = compare_tables(a, b, {0.3, 0});
    REQUIRE(comparison.columns.size() == 3);
    CHECK(comparison.time_column == 0);
    const ColumnDifference& py = comparison.columns[2];
    CHECK(py.column == Column::py);
    CHECK(py.max_abs == 0.5);
    CHECK(py.row == 1);
    CHECK(py.a == 6);
    CHECK(py.b == 6.5);
    CHECK(py.beyond == 1);
    CHECK(py.first_beyond == 1);
    CHECK(py.max_rel == doctest::Approx(0.5 / 6.5));
    CHECK(!comparison.agree());
    CHECK(compare_tables(a, b, {0.5, 0}).agree());
}

TEST_CASE("output table: eval's npy reads back bit for bit, and a broken one is refused by name") {
    const Motion motion = motion_from_yaml(kConstantSpeedSpec);
    WriterOptions options;
    options.columns = parse_columns("t,px,vy,qw,speed");
    const SampleTimes times = SampleTimes::evenly(motion.start_time(), motion.end_time(), 7);
    std::ostringstream npy, csv;
    for (const auto& writer : {make_npy_writer(npy, options, times.size()), make_delimited_writer(csv, options, ',')}) {
        Sampler(motion).run(times, *writer);
        writer->finish();
    }
    const std::string bytes = npy.str();
    CHECK(bytes.size() % 64 == (7 * 5 * 8) % 64);  // the header is padded to 64 bytes
    const OutputTable table = parse_output_table(bytes, "x.npy");
    CHECK(table.format == TableFormat::npy);
    CHECK(table.columns == options.columns);
    REQUIRE(table.rows() == 7);
    Sampler sampler(motion);
    for (std::size_t k = 0; k < 7; ++k) {
        const State s = sampler.next(times[k]);
        CHECK(table.at(k, 0) == s.time);
        CHECK(table.at(k, 1) == s.position.x);
        CHECK(table.at(k, 4) == s.speed());
    }
    CHECK(compare_tables(table, parse_output_table(csv.str(), "x.csv"), {}).agree());
    CHECK_THROWS_WITH_AS(parse_output_table(bytes.substr(0, bytes.size() - 8), "x.npy"),
                         doctest::Contains("x.npy: npy: "), OutputTableError);
    std::string renamed = bytes;
    renamed.replace(renamed.find("'px'"), 4, "'pw'");
    CHECK_THROWS_WITH_AS(parse_output_table(renamed, "x.npy"), doctest::Contains("unknown column 'pw'"),
                         OutputTableError);
    CHECK_THROWS_AS(parse_output_table(bytes.substr(0, 9), "x.npy"), OutputTableError);
}
