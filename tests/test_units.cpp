// Length units (base/units.hpp; scriptmotion-spec(5) "units", eval --length-unit): the exact
// factors, the identity between equal units, the rounding of every pair measured against
// extended precision, and the command line: eval's conversion, info and plot naming the unit.

#include "test_support.hpp"

#include <scriptmotion/base/units.hpp>
#include <scriptmotion/output/columns.hpp>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <random>
#include <string_view>

using namespace scriptmotion;
using namespace scriptmotion::test;
namespace fs = std::filesystem;

namespace {

// The unit in metres, exactly, as a fraction of 10000.
long double tenth_millimetres(LengthUnit unit) {
    switch (unit) {
        case LengthUnit::m: return 10000;
        case LengthUnit::cm: return 100;
        case LengthUnit::mm: return 10;
        case LengthUnit::in: return 254;
        case LengthUnit::ft: return 3048;
    }
    return 0;
}

// |y - exact| in ulps of y, the exact value v a / b taken in long double (about 2^-10 ulp off).
double ulps(double y, long double exact) {
    const double ulp = std::nextafter(std::abs(y), std::numeric_limits<double>::infinity()) - std::abs(y);
    return static_cast<double>(std::abs(static_cast<long double>(y) - exact) / ulp);
}

fs::path example(const std::string& name) { return fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "examples" / name; }
std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

const std::string kAllColumns = "t,px,py,pz,vx,vy,vz,ax,ay,az,qw,qx,qy,qz,wx,wy,wz,alphax,alphay,alphaz,s,u,speed";

}  // namespace

TEST_CASE("units: names, lookup and the exact factors of the inch and the foot") {
    CHECK(length_unit_names(", ", " or ") == "m, cm, mm, in or ft");
    for (LengthUnit unit : kLengthUnits) CHECK(find_length_unit(length_unit_name(unit)) == unit);
    CHECK_FALSE(find_length_unit("km").has_value());
    CHECK_FALSE(find_length_unit("M").has_value());
    CHECK_FALSE(find_length_unit("").has_value());
    CHECK(LengthConversion(LengthUnit::in, LengthUnit::m)(1) == 0.0254);
    CHECK(LengthConversion(LengthUnit::ft, LengthUnit::m)(1) == 0.3048);
    CHECK(LengthConversion(LengthUnit::ft, LengthUnit::in)(1) == 12);
    CHECK(LengthConversion(LengthUnit::in, LengthUnit::ft)(12) == 1);
    CHECK(LengthConversion(LengthUnit::m, LengthUnit::mm)(1.5) == 1500);
    CHECK(LengthConversion(LengthUnit::mm, LengthUnit::m)(1) == 0.001);
    CHECK(LengthConversion(LengthUnit::cm, LengthUnit::mm)(3) == 30);
    CHECK(LengthConversion(LengthUnit::in, LengthUnit::mm)(1) == 25.4);
    CHECK(LengthConversion(LengthUnit::ft, LengthUnit::cm)(1) == 30.48);
    CHECK(LengthConversion().identity());
}

TEST_CASE("units: converting to the same unit is the identity, bit for bit") {
    const double values[] = {0.0, -0.0, 1e-310, -3.5, 0.1, 1e300, std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::infinity()};
    for (LengthUnit unit : kLengthUnits) {
        const LengthConversion same(unit, unit);
        CHECK(same.identity());
        for (double v : values) CHECK(std::bit_cast<std::uint64_t>(same(v)) == std::bit_cast<std::uint64_t>(v));
        for (LengthUnit other : kLengthUnits)
            if (other != unit) CHECK_FALSE(LengthConversion(unit, other).identity());
    }
}

TEST_CASE("units: every pair is within half an ulp (whole multiples) or 1.5 ulp of v a / b") {
    std::mt19937_64 random(18);
    std::uniform_real_distribution<double> mantissa(1, 2);
    std::uniform_int_distribution<int> exponent(-200, 200);
    double worst_whole = 0, worst_other = 0;
    for (LengthUnit from : kLengthUnits) {
        for (LengthUnit to : kLengthUnits) {
            if (from == to) continue;
            const LengthConversion convert(from, to), back(to, from);
            const long double a = tenth_millimetres(from), b = tenth_millimetres(to);
            const bool whole = std::fmod(a, b) == 0 || std::fmod(b, a) == 0;
            INFO(length_unit_name(from) << " to " << length_unit_name(to));
            double worst = 0;
            for (int i = 0; i < 20000; ++i) {
                const double v = std::ldexp(mantissa(random), exponent(random)) * (i % 2 == 0 ? 1 : -1);
                const double y = convert(v);
                worst = std::max(worst, ulps(y, static_cast<long double>(v) * a / b));
                // There and back again: at most two such roundings, relative to v.
                CHECK(std::abs(back(y) - v) <= 4 * std::numeric_limits<double>::epsilon() * std::abs(v));
            }
            CHECK(worst <= (whole ? 0.5 : 1.5) + 1.0 / 256);
            (whole ? worst_whole : worst_other) = std::max(whole ? worst_whole : worst_other, worst);
        }
    }
    MESSAGE("largest error: " << worst_whole << " ulp between whole multiples, " << worst_other << " ulp otherwise");
    CHECK(worst_whole > 0.25);  // the measurement sees the rounding at all
}

TEST_CASE("units: eval --length-unit converts p, v, a, s and speed, nothing else; the spec's own unit is the identity") {
    const fs::path spec = example("06_feeder_tray_loop.yaml");  // units: {length: mm}
    const std::string base = "eval " + quoted(spec) + " --samples 9 --to 0.04 --columns " + kAllColumns;
    const CommandResult mm = run_cli(base);
    REQUIRE(mm.status == 0);
    const CommandResult same = run_cli(base + " --length-unit mm");
    REQUIRE(same.status == 0);
    CHECK(same.out == mm.out);  // no multiplication at all
    const std::vector<Column> columns = parse_columns(kAllColumns);
    const auto rows_mm = csv_numbers(mm.out);
    REQUIRE(rows_mm.size() == 9);
    for (LengthUnit to : {LengthUnit::m, LengthUnit::cm, LengthUnit::in, LengthUnit::ft}) {
        INFO("--length-unit " << length_unit_name(to));
        const CommandResult r = run_cli(base + " --length-unit " + std::string(length_unit_name(to)));
        REQUIRE(r.status == 0);
        CHECK(r.out.substr(0, r.out.find('\n')) == mm.out.substr(0, mm.out.find('\n')));
        const auto rows = csv_numbers(r.out);
        REQUIRE(rows.size() == rows_mm.size());
        const LengthConversion convert(LengthUnit::mm, to);
        std::size_t changed = 0;
        for (std::size_t k = 0; k < rows.size(); ++k) {
            for (std::size_t i = 0; i < columns.size(); ++i) {
                const double expected = is_length(columns[i]) ? convert(rows_mm[k][i]) : rows_mm[k][i];
                CHECK(rows[k][i] == expected);
                changed += rows[k][i] != rows_mm[k][i];
            }
        }
        CHECK(changed > 0);
    }
    // In metres: a thousandth of the millimetres, to within the rounding of v / 1000.
    const auto rows_m = csv_numbers(run_cli(base + " --length-unit m").out);
    CHECK(rows_m[3][1] == doctest::Approx(rows_mm[3][1] / 1000).epsilon(1e-15));
    CHECK(rows_m[3][22] == doctest::Approx(rows_mm[3][22] / 1000).epsilon(1e-15));
    CHECK(rows_m[3][14] == rows_mm[3][14]);  // omega: an angle per second
    // The same conversion in JSON Lines.
    const CommandResult jsonl = run_cli("eval " + quoted(spec) + " --at 0.013 --format jsonl --length-unit m");
    const CommandResult jsonl_mm = run_cli("eval " + quoted(spec) + " --at 0.013 --format jsonl");
    const auto a = nlohmann::json::parse(jsonl.out), b = nlohmann::json::parse(jsonl_mm.out);
    CHECK(a["p"][0].get<double>() == b["p"][0].get<double>() / 1000);
    CHECK(a["t"] == b["t"]);
    CHECK(a["q"] == b["q"]);
}

TEST_CASE("units: a spec in metres with --length-unit m is byte-identical; refused values and formats") {
    const std::string spec = quoted(example("01_simple_constant_speed.yaml"));
    const CommandResult plain = run_cli("eval " + spec + " --samples 5");
    CHECK(run_cli("eval " + spec + " --samples 5 --length-unit m").out == plain.out);
    CHECK(run_cli("eval " + spec + " --samples 5 --length-unit mm").out != plain.out);
    const CommandResult bad = run_cli("eval " + spec + " --samples 5 --length-unit km");
    CHECK(bad.status == 2);
    CHECK(bad.out.empty());
    CHECK(bad.err.find("--length-unit: 'km' is not one of m, cm, mm, in, ft") != std::string::npos);
    const ScratchDir dir("units-gltf");
    const CommandResult gltf = run_cli("eval " + spec + " --samples 5 --length-unit m -o " + quoted(dir / "x.glb"));
    CHECK(gltf.status == 2);
    CHECK(gltf.err.find("--length-unit does not apply to --format glb (glTF is always in metres)") != std::string::npos);
    CHECK(fs::is_empty(dir.path));
}

TEST_CASE("units: info and plot name the spec's length unit") {
    const std::string mm = quoted(example("06_feeder_tray_loop.yaml")), m = quoted(example("02_simple_ease_in_out.yaml"));
    const CommandResult text = run_cli("info " + mm);
    REQUIRE(text.status == 0);
    CHECK(text.out.find("\nlength unit: mm\n") != std::string::npos);
    CHECK(run_cli("info " + m).out.find("\nlength unit: m\n") != std::string::npos);
    const auto json = nlohmann::json::parse(run_cli("info --json " + mm).out);
    CHECK(json["length_unit"] == "mm");
    CHECK(nlohmann::json::parse(run_cli("info --json " + m).out)["length_unit"] == "m");
    const CommandResult plot = run_cli("plot " + mm + " --to 0.02");
    REQUIRE(plot.status == 0);
    CHECK(plot.out.find(">x [mm]</text>") != std::string::npos);
    CHECK(plot.out.find(">|v| [mm/s], |a| [mm/s²]</text>") != std::string::npos);
    CHECK(plot.out.find("[m]") == std::string::npos);
    const CommandResult plot_m = run_cli("plot " + m);
    CHECK(plot_m.out.find(">x [m]</text>") != std::string::npos);
    CHECK(plot_m.out.find(">t [s]</text>") != std::string::npos);
}

TEST_CASE("units: a spec with units is read; a missing length is metres") {
    // kConstantSpeedSpec after its first line "scriptmotion: 1": the units go between.
    const std::string path = std::string(kConstantSpeedSpec).substr(std::string_view("scriptmotion: 1").size());
    CHECK(motion_from_yaml("scriptmotion: 1\nunits: {length: ft}" + path).length_unit() == LengthUnit::ft);
    CHECK(motion_from_yaml("scriptmotion: 1\nunits: {length: 'in'}" + path).length_unit() == LengthUnit::in);
    CHECK(motion_from_yaml("scriptmotion: 1\nunits: {}" + path).length_unit() == LengthUnit::m);
    CHECK(motion_from_yaml("scriptmotion: 1" + path).length_unit() == LengthUnit::m);
    const CommandResult scalar = run_cli("validate -", "scriptmotion: 1\nunits: mm" + path);
    CHECK(scalar.status == 2);
    CHECK(scalar.err == "<stdin>:2:8: error: units: expected a mapping, found 'mm'\n");
    const CommandResult number = run_cli("validate -", "scriptmotion: 1\nunits: {length: 1}" + path);
    CHECK(number.status == 2);
    CHECK(number.err == "<stdin>:2:17: error: units.length: expected a length unit: m, cm, mm, in or ft, found '1'\n");
}
