// The library's boundary: ArgumentError names parameters (the CLI renders them as flags in one
// place), read_output_table reads files only ("-" is the CLI's), SampleTimes::count_every is
// the count every() gives, and info's JSON quotes names as eval's JSON does.

#include "test_support.hpp"

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/compare/output_table.hpp>
#include <scriptmotion/output/columns.hpp>
#include <scriptmotion/output/svg_plot.hpp>
#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/summary/summary_json.hpp>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <random>
#include <sstream>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

// The parameters an ArgumentError names, in order.
std::vector<std::string> parameters_of(const ArgumentError& e) {
    std::vector<std::string> names;
    for (const auto& part : e.parts())
        if (part.parameter) names.push_back(part.text);
    return names;
}

// Runs f, which must throw ArgumentError, and returns it.
template <class F>
ArgumentError argument_error(F&& f) {
    try {
        f();
    } catch (const ArgumentError& e) {
        return e;
    }
    FAIL("no ArgumentError");
    return ArgumentError({});
}

std::string upper(std::string_view name) {
    std::string out(name);
    for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return "<" + out + ">";
}

}  // namespace

TEST_CASE("ArgumentError: what() names parameters as given; message() maps only the parameter parts") {
    const ArgumentError e({parameter("from"), " {to} from ", parameter("to"), " 'to'"});
    CHECK(std::string(e.what()) == "from {to} from to 'to'");
    CHECK(e.message(upper) == "<FROM> {to} from <TO> 'to'");
    const std::invalid_argument& base = e;  // callers that only know std::invalid_argument still catch it
    CHECK(std::string(base.what()) == e.what());
}

TEST_CASE("ArgumentError: the library's checks name their parameters, and user text is never one") {
    const Motion motion = motion_from_yaml(kConstantSpeedSpec);  // t in [0, 2]
    const auto after = argument_error([&] { checked_window(motion.time_range(), "the motion's", 1.5, 0.5); });
    CHECK(parameters_of(after) == std::vector<std::string>{"from", "to"});
    CHECK(after.message(upper) == "<FROM> 1.5 is after <TO> 0.5");
    const auto outside = argument_error([&] { checked_window(motion.time_range(), "the motion's", std::nullopt, 3.0); });
    CHECK(parameters_of(outside) == std::vector<std::string>{"to"});
    CHECK(outside.message(upper) == "<TO> = 3 is outside the motion's time range [0, 2]");

    // A column list that holds a parameter's name, braces and all, stays the user's text.
    const auto unknown = argument_error([] { parse_columns("t,columns{columns}"); });
    CHECK(parameters_of(unknown) == std::vector<std::string>{"columns"});
    CHECK(unknown.message(upper).rfind("<COLUMNS>: unknown column 'columns{columns}' (columns: t, px,", 0) == 0);
    const auto twice = argument_error([] { parse_columns("px,t,px"); });
    CHECK(twice.message(upper) == "<COLUMNS>: column 'px' is given twice");
    const auto group_twice = argument_error([] { parse_columns("qx,q"); });
    CHECK(group_twice.message(upper) == "<COLUMNS>: column 'qx' is given twice");
    const auto typo = argument_error([] { parse_columns("t,alpah"); });
    CHECK(parameters_of(typo) == std::vector<std::string>{"columns"});
    CHECK(typo.message(upper) == "<COLUMNS>: unknown column 'alpah' (columns: " + column_names(", ") +
                                     "; groups: p, v, a, q, w, alpha), did you mean 'alpha'?");
    CHECK(argument_error([] { parse_columns("t,,px"); }).message(upper).find("did you mean") == std::string::npos);

    PlotOptions plot;
    plot.dt = -1;
    CHECK(argument_error([&] { plot_ball_times(motion, plot); }).message(upper) == "<DT> must be a positive number");
    plot.dt = 1e-6;
    CHECK(parameters_of(argument_error([&] { plot_ball_times(motion, plot); })) == std::vector<std::string>{"dt"});
    plot.dt.reset();
    plot.scale_acceleration = -1;
    std::ostringstream svg;
    const auto scale = argument_error([&] { write_svg_plot(svg, motion, plot); });
    CHECK(parameters_of(scale) == std::vector<std::string>{"scale_velocity", "scale_acceleration"});
    CHECK(svg.str().empty());
}

TEST_CASE("ArgumentError: the CLI writes each parameter as its flag, texts as before") {
    const std::string spec = kConstantSpeedSpec;
    const struct {
        std::string args;
        std::string err;
    } cases[] = {
        {"eval - --dt 0.1 --from 1.5 --to 0.5", "--from 1.5 is after --to 0.5"},
        {"eval - --dt 0.1 --to 3", "--to = 3 is outside the motion's time range [0, 2]"},
        {"eval - --at 0,3", "--at = 3 is outside the motion's time range [0, 2]"},
        {"eval - --dt 0.1 --columns t,speeed",
         "--columns: unknown column 'speeed' (columns: " + column_names(", ") + "; groups: p, v, a, q, w, alpha), did you mean 'speed'?"},
        {"plot - --dt 1e-6", "--dt 1e-06 gives 2000001 balls, above the limit of 10000"},
        {"plot - --from 1 --to 0.5", "--from 1 is after --to 0.5"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.args);
        const CommandResult r = run_cli(c.args, spec);
        CHECK(r.status == 2);
        CHECK(r.out.empty());
        CHECK(r.err == "scriptmotion: error: " + c.err + "\n");
    }
    ScratchDir dir("library-errors");
    write_file(dir / "a.csv", "t,px\n0,1\n");
    const CommandResult columns = run_cli("diff '" + (dir / "a.csv").string() + "' - --columns px,px", "t,px\n0,1\n");
    CHECK(columns.status == 2);
    CHECK(columns.err == "scriptmotion: error: --columns: column 'px' is given twice\n");
}

TEST_CASE("read_output_table: a path is a file (\"-\" too); a stream is read to its end") {
    std::istringstream in("t,px\n0,1\n0.5,2\n");
    const OutputTable table = read_output_table(in, "<stdin>");
    CHECK(table.source == "<stdin>");
    CHECK(table.rows() == 2);
    CHECK(table.at(1, 1) == 2);
    std::istringstream bad("t\n0\n");
    bad.setstate(std::ios::badbit);
    CHECK_THROWS_WITH_AS(read_output_table(bad, "in"), "in: cannot read", InputError);
    ScratchDir dir("read-table");
    const std::string missing = (dir / "-").string() + ": cannot read: ";
    CHECK_THROWS_WITH_AS(read_output_table((dir / "-").string()), doctest::Contains(missing.c_str()), InputError);
    write_file(dir / "-", "t\n7\n");
    CHECK(read_output_table((dir / "-").string()).at(0, 0) == 7);
}

TEST_CASE("compare_tables: the message names both tables") {
    const OutputTable a = parse_output_table("t,px\n0,1\n", "a.csv");
    const OutputTable b = parse_output_table("t,py\n0,1\n", "b.csv");
    CHECK_THROWS_WITH_AS(compare_tables(a, b, {}),
                         "a.csv and b.csv cannot be compared: different columns: px only in a.csv; py only in b.csv",
                         NotComparableError);
}

TEST_CASE("SampleTimes::count_every is the size of every(), also where t1 falls on or near a step") {
    std::mt19937_64 random(15);
    std::uniform_real_distribution<double> unit(0, 1);
    for (int i = 0; i < 20000; ++i) {
        const double t0 = (unit(random) - 0.5) * 100;
        const double steps = std::floor(unit(random) * 1000);
        const double dt = std::ldexp(0.5 + unit(random), static_cast<int>(unit(random) * 20) - 10);
        // t1 on a step, within 1e-9 dt of one (either side), or anywhere.
        const double nudge[] = {0, 5e-10, -5e-10, 2e-9, -2e-9, unit(random)};
        const double t1 = t0 + (steps + nudge[i % 6]) * dt;
        if (!(t1 >= t0)) continue;
        CAPTURE(t0);
        CAPTURE(t1);
        CAPTURE(dt);
        const SampleTimes times = SampleTimes::every(t0, t1, dt);
        REQUIRE(SampleTimes::count_every(t0, t1, dt) == static_cast<double>(times.size()));
        CHECK(times[times.size() - 1] <= t1);
    }
    CHECK(SampleTimes::count_every(0, 0, 1) == 1);
    CHECK(SampleTimes::count_every(0, 1, 5) == 2);
    CHECK(SampleTimes::count_every(0, 0.3, 0.1) == 4);  // 0.3 / 0.1 is 2.9999999999999996
    // A dt far too small to count gives a huge or infinite count at once, not a loop.
    CHECK(SampleTimes::count_every(0, 4, 1e-300) > 1e300);
    CHECK(std::isinf(SampleTimes::count_every(0, 4, 5e-324)));
}

TEST_CASE("eval --max-samples: the limit is checked against the exact count --dt writes") {
    // 0.3 / 0.1 < 3 in doubles, yet --dt 0.1 over [0, 0.3] writes 4 samples (t1 within 1e-9 dt).
    const CommandResult exact = run_cli("eval - --to 0.3 --dt 0.1 --max-samples 4", kConstantSpeedSpec);
    CHECK(exact.status == 0);
    CHECK(csv_numbers(exact.out).size() == 4);
    const CommandResult over = run_cli("eval - --to 0.3 --dt 0.1 --max-samples 3", kConstantSpeedSpec);
    CHECK(over.status == 2);
    CHECK(over.out.empty());
    CHECK(over.err ==
          "scriptmotion: error: --dt asks for 4 samples, above the limit of 3 (raise it with --max-samples)\n");
}

TEST_CASE("info --json and eval --format json quote a name with control characters alike") {
    // YAML double-quoted escapes: tab, newline, quote, backslash, U+0001, U+001F, U+00FC.
    const std::string spec = std::string(kConstantSpeedSpec) + "name: \"a\\tb\\nc\\\"d\\\\e\\x01\\x1f\\u00fc\"\n";
    const std::string name = "a\tb\nc\"d\\e\x01\x1f\xc3\xbc";
    const CommandResult info = run_cli("info - --json", spec);
    const CommandResult eval = run_cli("eval - --samples 2 --format json", spec);
    REQUIRE(info.status == 0);
    REQUIRE(eval.status == 0);
    const auto quoted_name = [](const std::string& json) {
        const std::string key = "\"name\":";
        const std::size_t begin = json.find(key);
        REQUIRE(begin != std::string::npos);
        const std::size_t end = json.find(",\"t", begin);
        REQUIRE(end != std::string::npos);
        return json.substr(begin + key.size(), end - begin - key.size());
    };
    CHECK(quoted_name(info.out) == quoted_name(eval.out));
    CHECK(quoted_name(info.out) == "\"a\\tb\\nc\\\"d\\\\e\\u0001\\u001f\xc3\xbc\"");
    CHECK(nlohmann::json::parse(info.out).at("name") == name);
    CHECK(nlohmann::json::parse(eval.out).at("name") == name);
    // The library's summary_json is what info prints.
    const Motion motion = motion_from_yaml(spec);
    CHECK(summary_json(motion.name(), summarize(motion)) + "\n" == info.out);
}
