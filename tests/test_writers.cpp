// Writers (scriptmotion(1) COLUMNS, JSON AND JSON LINES): every format read back by a real parser
// (nlohmann for JSON and JSON Lines, the library's own reader for CSV and TSV) gives exactly
// the numbers of the CSV; key layout under --columns; -0, non-finite values, precision;
// byte-identical output from run to run.

#include "test_support.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/compare/output_table.hpp>
#include <scriptmotion/output/writers.hpp>
#include <scriptmotion/sampling/sampling.hpp>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <sstream>

using namespace scriptmotion;
using namespace scriptmotion::test;
using nlohmann::ordered_json;

namespace {

// A name that needs escaping, and a fixed orientation whose four components all differ, so
// that the order of "q" is checked.
const char* const kSpec = R"(scriptmotion: 1
name: "probe \"quoted\" \u00fc"
path:
  bspline:
    points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2], [6,0,1]]
timing:
  ease_in_out: {start: 0.25, duration: 2}
rotation:
  fixed: [1, 2, 3, 4]
)";

// spec.yaml in the test's scratch folder.
std::filesystem::path spec_file(const ScratchDir& scratch) {
    write_file(scratch / "spec.yaml", kSpec);
    return scratch / "spec.yaml";
}

std::string quoted(const std::filesystem::path& path) { return std::string("'").append(path.string()).append("'"); }

// The CSV of the same sampling, read by the library's reader.
OutputTable csv_table(const std::filesystem::path& spec, const std::string& options) {
    const CommandResult csv = run_cli("eval " + quoted(spec) + " " + options);
    REQUIRE(csv.status == 0);
    return parse_output_table(csv.out, "csv");
}

double csv_value(const OutputTable& table, std::size_t row, Column column) {
    const auto index = table.find(column);
    REQUIRE(index);
    return table.at(row, *index);
}

// Checks one JSON sample object against row `row` of the CSV table, key by key, exactly.
void check_sample(const ordered_json& sample, const OutputTable& csv, std::size_t row) {
    struct Group { const char* key; std::vector<Column> columns; };
    const std::vector<Group> groups = {
        {"t", {Column::t}},
        {"p", {Column::px, Column::py, Column::pz}},
        {"v", {Column::vx, Column::vy, Column::vz}},
        {"a", {Column::ax, Column::ay, Column::az}},
        {"q", {Column::qw, Column::qx, Column::qy, Column::qz}},
        {"w", {Column::wx, Column::wy, Column::wz}},
        {"alpha", {Column::alphax, Column::alphay, Column::alphaz}},
    };
    REQUIRE(sample.is_object());
    CHECK(sample.size() == groups.size());
    std::size_t position = 0;
    for (auto it = sample.begin(); it != sample.end(); ++it, ++position) {
        REQUIRE(position < groups.size());
        const Group& group = groups[position];
        CHECK(it.key() == group.key);  // the order of scriptmotion(1) COLUMNS
        if (group.columns.size() == 1) {
            REQUIRE(it.value().is_number());
            CHECK(it.value().get<double>() == csv_value(csv, row, group.columns[0]));
        } else {
            REQUIRE(it.value().is_array());
            REQUIRE(it.value().size() == group.columns.size());
            for (std::size_t k = 0; k < group.columns.size(); ++k) {
                CHECK(it.value()[k].get<double>() == csv_value(csv, row, group.columns[k]));
            }
        }
    }
}

}  // namespace

TEST_CASE("writers: json, jsonl and tsv read back to exactly the numbers of the csv") {
    const ScratchDir scratch("writers-formats");
    const auto spec = spec_file(scratch);
    for (const std::string sampling : {"--samples 9", "--dt 0.1", "--at 0.25,1,2.25"}) {
        CAPTURE(sampling);
        const OutputTable csv = csv_table(spec, sampling);
        REQUIRE(csv.rows() >= 3);
        CHECK(csv.format == TableFormat::csv);
        CHECK(csv.columns == default_columns());
        CHECK(csv_value(csv, 0, Column::qw) != csv_value(csv, 0, Column::qz));

        // JSON Lines: one object per line.
        const CommandResult jsonl = run_cli("eval " + quoted(spec) + " " + sampling + " --format jsonl");
        REQUIRE(jsonl.status == 0);
        std::istringstream lines(jsonl.out);
        std::string line;
        std::size_t row = 0;
        while (std::getline(lines, line)) {
            REQUIRE(row < csv.rows());
            check_sample(ordered_json::parse(line), csv, row++);
        }
        CHECK(row == csv.rows());
        CHECK(jsonl.out.back() == '\n');

        // JSON: one document with metadata.
        const CommandResult json = run_cli("eval " + quoted(spec) + " " + sampling + " --format json");
        REQUIRE(json.status == 0);
        const ordered_json document = ordered_json::parse(json.out);
        std::vector<std::string> keys;
        for (auto it = document.begin(); it != document.end(); ++it) keys.push_back(it.key());
        CHECK(keys == std::vector<std::string>{"scriptmotion", "name", "t0", "t1", "samples"});
        CHECK(document["scriptmotion"] == 1);
        CHECK(document["name"] == "probe \"quoted\" \xc3\xbc");
        CHECK(document["t0"].get<double>() == 0.25);
        CHECK(document["t1"].get<double>() == 2.25);
        REQUIRE(document["samples"].size() == csv.rows());
        for (std::size_t k = 0; k < csv.rows(); ++k) check_sample(document["samples"][k], csv, k);

        // TSV, by the library's reader.
        const CommandResult tsv = run_cli("eval " + quoted(spec) + " " + sampling + " --format tsv");
        REQUIRE(tsv.status == 0);
        CHECK(tsv.out.find(',') == std::string::npos);
        const OutputTable table = parse_output_table(tsv.out, "tsv");
        CHECK(table.format == TableFormat::tsv);
        CHECK(table.columns == csv.columns);
        CHECK(table.values == csv.values);

        // And the reader gives the same numbers from the JSON forms.
        CHECK(parse_output_table(json.out, "json").values == csv.values);
        CHECK(parse_output_table(jsonl.out, "jsonl").values == csv.values);
    }
}

TEST_CASE("writers: the text of every number is the same in csv and json") {
    const ScratchDir scratch("writers-text");
    const auto spec = spec_file(scratch);
    const CommandResult csv = run_cli("eval " + quoted(spec) + " --samples 5 --columns t,px,py,pz,speed");
    const CommandResult jsonl = run_cli("eval " + quoted(spec) + " --samples 5 --columns t,px,py,pz,speed --format jsonl");
    REQUIRE(csv.status == 0);
    REQUIRE(jsonl.status == 0);
    std::istringstream csv_lines(csv.out), json_lines(jsonl.out);
    std::string a, b;
    std::getline(csv_lines, a);  // header
    while (std::getline(csv_lines, a)) {
        REQUIRE(std::getline(json_lines, b));
        std::vector<std::string> fields;
        std::istringstream split(a);
        for (std::string field; std::getline(split, field, ',');) fields.push_back(field);
        REQUIRE(fields.size() == 5);
        CHECK(b == "{\"t\":" + fields[0] + ",\"p\":[" + fields[1] + "," + fields[2] + "," + fields[3] +
                       "],\"speed\":" + fields[4] + "}");
    }
}

TEST_CASE("writers: --columns in json keeps whole groups as arrays and parts as column names") {
    const ScratchDir scratch("writers-columns");
    const auto spec = spec_file(scratch);
    struct Case {
        std::string columns;
        std::vector<std::string> keys;
    };
    const std::vector<Case> cases = {
        {"t,s,u,speed", {"t", "s", "u", "speed"}},
        {"speed,t", {"speed", "t"}},
        {"t,px,pz", {"t", "px", "pz"}},
        {"qz,t,qx,qw,qy", {"q", "t"}},           // a whole group, placed at its first component
        {"py,t,pz,px,vx", {"p", "t", "vx"}},
        {"alphaz,wx,wy,wz,u", {"alphaz", "w", "u"}},
    };
    const OutputTable all = csv_table(spec, "--samples 4 --columns t,px,py,pz,vx,qw,qx,qy,qz,wx,wy,wz,alphaz,s,u,speed");
    for (const Case& c : cases) {
        CAPTURE(c.columns);
        const CommandResult result = run_cli("eval " + quoted(spec) + " --samples 4 --format jsonl --columns " + c.columns);
        REQUIRE(result.status == 0);
        std::istringstream lines(result.out);
        std::string line;
        for (std::size_t row = 0; std::getline(lines, line); ++row) {
            const ordered_json sample = ordered_json::parse(line);
            std::vector<std::string> keys;
            for (auto it = sample.begin(); it != sample.end(); ++it) keys.push_back(it.key());
            CHECK(keys == c.keys);
            if (sample.contains("q")) {
                CHECK(sample["q"][0].get<double>() == csv_value(all, row, Column::qw));
                CHECK(sample["q"][3].get<double>() == csv_value(all, row, Column::qz));
            }
            if (sample.contains("p")) CHECK(sample["p"][1].get<double>() == csv_value(all, row, Column::py));
            if (sample.contains("px")) CHECK(sample["px"].get<double>() == csv_value(all, row, Column::px));
            if (sample.contains("s")) CHECK(sample["s"].get<double>() == csv_value(all, row, Column::s));
            if (sample.contains("speed")) CHECK(sample["speed"].get<double>() == csv_value(all, row, Column::speed));
        }
        // The reader maps the keys back to the same columns, whatever their layout.
        const OutputTable back = parse_output_table(result.out, "jsonl");
        const auto asked = parse_columns(c.columns);
        CHECK(back.columns.size() == asked.size());
        for (const Column column : asked) CHECK(back.find(column));
    }
}

TEST_CASE("writers: --columns takes group names, each standing for its components in order") {
    std::vector<Column> all_but_t = default_columns();
    all_but_t.erase(all_but_t.begin());
    CHECK(parse_columns("p,v,a,q,w,alpha") == all_but_t);
    CHECK(parse_columns("speed,q,t") == std::vector<Column>{Column::speed, Column::qw, Column::qx, Column::qy, Column::qz, Column::t});
    const ScratchDir scratch("writers-column-groups");
    const auto spec = spec_file(scratch);
    const CommandResult grouped = run_cli("eval " + quoted(spec) + " --samples 3 --columns t,q,alpha,speed");
    const CommandResult spelled =
        run_cli("eval " + quoted(spec) + " --samples 3 --columns t,qw,qx,qy,qz,alphax,alphay,alphaz,speed");
    REQUIRE(grouped.status == 0);
    CHECK(grouped.out.rfind("t,qw,qx,qy,qz,alphax,alphay,alphaz,speed\n", 0) == 0);
    CHECK(grouped.out == spelled.out);
}

TEST_CASE("writers: --precision applies to every number, in every format") {
    const ScratchDir scratch("writers-precision");
    const auto spec = spec_file(scratch);
    const OutputTable csv = csv_table(spec, "--samples 6 --precision 4");
    const CommandResult json = run_cli("eval " + quoted(spec) + " --samples 6 --precision 4 --format json");
    REQUIRE(json.status == 0);
    CHECK(parse_output_table(json.out, "json").values == csv.values);
    CHECK(json.out.rfind("{\"scriptmotion\":1,\"name\":\"probe \\\"quoted\\\" \xc3\xbc\",\"t0\":0.25,\"t1\":2.25,", 0) == 0);
    const CommandResult two = run_cli("eval " + quoted(spec) + " --samples 6 --precision 2 --format json");
    CHECK(nlohmann::json::parse(two.out)["t1"].get<double>() == 2.2);  // metadata too
    // Every sample value has at most 4 significant digits.
    const OutputTable full = csv_table(spec, "--samples 6");
    for (std::size_t i = 0; i < full.values.size(); ++i) {
        char buffer[kMaxNumberChars];
        const std::string four(buffer, write_number(buffer, full.values[i], 4));
        CHECK(csv.values[i] == std::stod(four));
    }
    const CommandResult bad = run_cli("eval " + quoted(spec) + " --samples 6 --precision 18");
    CHECK(bad.status == 2);
}

TEST_CASE("writers: -0 is written 0 and a value that is not finite is null in json") {
    State state;
    state.time = -0.0;
    state.position = {-0.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
    state.velocity = {1e300, -1e-300, 0.1};
    WriterOptions options;
    options.columns = parse_columns("t,px,py,pz,vx,vy,vz");

    std::ostringstream csv;
    auto writer = make_delimited_writer(csv, options, ',');
    writer->write(state, 0);
    writer->finish();
    CHECK(csv.str() == "t,px,py,pz,vx,vy,vz\n0,0,nan,inf,1e+300,-1e-300,0.1\n");

    std::ostringstream jsonl;
    writer = make_json_lines_writer(jsonl, options);
    writer->write(state, 0);
    writer->finish();
    CHECK(jsonl.str() == "{\"t\":0,\"p\":[0,null,null],\"v\":[1e+300,-1e-300,0.1]}\n");
    CHECK(nlohmann::json::accept(jsonl.str()));

    std::ostringstream json;
    DocumentInfo info;
    info.name = "a\nb";
    info.t0 = -0.0;
    info.t1 = 2;
    writer = make_json_writer(json, options, info);
    writer->write(state, 0);
    writer->write(state, 0);
    writer->finish();
    CHECK(json.str() ==
          "{\"scriptmotion\":1,\"name\":\"a\\nb\",\"t0\":0,\"t1\":2,\"samples\":[\n"
          "{\"t\":0,\"p\":[0,null,null],\"v\":[1e+300,-1e-300,0.1]}\n"
          ",{\"t\":0,\"p\":[0,null,null],\"v\":[1e+300,-1e-300,0.1]}\n"
          "]}\n");
    CHECK(nlohmann::json::accept(json.str()));

    std::ostringstream empty;
    writer = make_json_writer(empty, options, info);
    writer->finish();
    CHECK(nlohmann::json::parse(empty.str())["samples"].empty());
}

TEST_CASE("writers: output larger than the block buffer streams through intact") {
    const Motion motion = motion_from_yaml(kSpec);
    for (const char* format : {"csv", "json", "jsonl"}) {
        CAPTURE(format);
        std::ostringstream out;
        WriterOptions options;
        options.columns = parse_columns("t,px,py,pz,vx,vy,vz,ax,ay,az,qw,qx,qy,qz,wx,wy,wz,alphax,alphay,alphaz,s,u,speed");
        DocumentInfo info;
        auto writer = std::string(format) == "csv"    ? make_delimited_writer(out, options, ',')
                      : std::string(format) == "json" ? make_json_writer(out, options, info)
                                                      : make_json_lines_writer(out, options);
        Sampler(motion).run(SampleTimes::evenly(motion.start_time(), motion.end_time(), 3000), *writer);
        writer->finish();
        CHECK(out.str().size() > (1u << 17));
        const OutputTable table = parse_output_table(out.str(), format);
        CHECK(table.rows() == 3000);
        CHECK(table.columns == options.columns);
        CHECK(table.at(2999, 0) == motion.end_time());
    }
}

TEST_CASE("writers: the format comes from -o's extension unless --format is given") {
    const ScratchDir scratch("writers-extension");
    const auto spec = spec_file(scratch);
    const auto dir = spec.parent_path();
    struct Case { std::string file, options; TableFormat format; };
    for (const Case& c : std::vector<Case>{{"out.json", "", TableFormat::json},
                                           {"out.jsonl", "", TableFormat::jsonl},
                                           {"out.tsv", "", TableFormat::tsv},
                                           {"out.txt", "", TableFormat::csv},
                                           {"out.csv", "--format jsonl", TableFormat::jsonl}}) {
        CAPTURE(c.file);
        const CommandResult result = run_cli("eval " + quoted(spec) + " --samples 3 " + c.options + " -o " + quoted(dir / c.file));
        REQUIRE(result.status == 0);
        CHECK(result.out.empty());
        CHECK(parse_output_table(read_file(dir / c.file), c.file).format == c.format);
    }
    const CommandResult gltf = run_cli("eval " + quoted(spec) + " --samples 3 --format yaml");
    CHECK(gltf.status == 2);
    CHECK(gltf.err.find("unknown format 'yaml'") != std::string::npos);
}

TEST_CASE("writers: the same input gives byte-identical output twice") {
    const ScratchDir scratch("writers-determinism");
    const auto spec = spec_file(scratch);
    for (const std::string options : {"--dt 0.01", "--dt 0.01 --format tsv", "--dt 0.01 --format json",
                                      "--dt 0.01 --format jsonl", "--samples 101 --precision 6 --body-frame",
                                      "--rate 30 --columns t,s,u,speed,qw,qx,qy,qz"}) {
        CAPTURE(options);
        const CommandResult first = run_cli("eval " + quoted(spec) + " " + options);
        const CommandResult second = run_cli("eval " + quoted(spec) + " " + options);
        REQUIRE(first.status == 0);
        CHECK(first.out.size() > 1000);
        CHECK(first.out == second.out);
    }
}
