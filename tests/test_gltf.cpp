// glTF and GLB output (scriptmotion(1) "glTF options"): files written by the command line are
// read back (nlohmann for the JSON, a base64 decoder and a GLB chunk reader of our own), the
// viewer's curve is evaluated with an independent implementation of the glTF 2.0 formulas
// (Appendix C: cubic Hermite with tangents scaled by the key interval, then normalised for
// rotation; lerp and slerp for LINEAR), and compared with Motion::at.

#include "test_support.hpp"

#include "output/gltf/key_planner.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/base/units.hpp>
#include <scriptmotion/output/gltf.hpp>
#include <scriptmotion/rotation/rotation.hpp>
#include <scriptmotion/sampling/sampling.hpp>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>

using namespace scriptmotion;
using namespace scriptmotion::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

fs::path example_path(const std::string& name) { return fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "examples" / name; }

std::vector<fs::path> examples() {
    std::vector<fs::path> out;
    for (const auto& entry : fs::directory_iterator(fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "examples"))
        if (entry.path().extension() == ".yaml") out.push_back(entry.path());
    std::sort(out.begin(), out.end());
    return out;
}

Motion motion_of(const fs::path& spec) { return motion_from_yaml(read_file(spec), spec.string()); }

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// Runs eval and expects success.
void eval_to(const fs::path& spec, const std::string& options, const fs::path& out) {
    const CommandResult r = run_cli("eval " + quoted(spec) + " " + options + " -o " + quoted(out));
    INFO(options);
    INFO(r.err);
    REQUIRE(r.status == 0);
}

std::string base64_decode(const std::string& text) {
    std::string out;
    std::uint32_t bits = 0;
    int count = 0;
    for (char c : text) {
        int v;
        if (c >= 'A' && c <= 'Z') v = c - 'A';
        else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
        else if (c >= '0' && c <= '9') v = c - '0' + 52;
        else if (c == '+') v = 62;
        else if (c == '/') v = 63;
        else break;  // '=' padding
        bits = bits << 6 | static_cast<std::uint32_t>(v);
        count += 6;
        if (count >= 8) {
            count -= 8;
            out.push_back(static_cast<char>((bits >> count) & 0xff));
        }
    }
    return out;
}

std::uint32_t u32_at(const std::string& bytes, std::size_t offset) {
    REQUIRE(offset + 4 <= bytes.size());
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = v << 8 | static_cast<unsigned char>(bytes[offset + static_cast<std::size_t>(k)]);
    return v;
}

// A glTF asset read back: its JSON and its one buffer.
struct Asset {
    json doc;
    std::string bin;
};

Asset read_gltf(const fs::path& file) {
    Asset a;
    a.doc = json::parse(read_file(file));
    const std::string uri = a.doc["buffers"][0]["uri"];
    const std::string prefix = "data:application/octet-stream;base64,";
    REQUIRE(uri.rfind(prefix, 0) == 0);
    a.bin = base64_decode(uri.substr(prefix.size()));
    CHECK(a.bin.size() == a.doc["buffers"][0]["byteLength"].get<std::size_t>());
    return a;
}

// GLB 2.0: header (magic "glTF", version 2, total length), a JSON chunk then a BIN chunk, each
// 4-byte aligned; JSON padded with spaces, BIN with zeros.
Asset read_glb(const fs::path& file) {
    const std::string bytes = read_file(file);
    REQUIRE(bytes.size() >= 20);
    CHECK(bytes.substr(0, 4) == "glTF");
    CHECK(u32_at(bytes, 4) == 2);
    CHECK(u32_at(bytes, 8) == bytes.size());
    const std::uint32_t json_length = u32_at(bytes, 12);
    CHECK(u32_at(bytes, 16) == 0x4E4F534Au);
    CHECK(json_length % 4 == 0);
    const std::string text = bytes.substr(20, json_length);
    const std::size_t end = text.find_last_of('}');
    REQUIRE(end != std::string::npos);
    CHECK(text.find_first_not_of(' ', end + 1) == std::string::npos);
    Asset a;
    a.doc = json::parse(text);
    const std::size_t bin_at = 20 + json_length;
    const std::uint32_t bin_length = u32_at(bytes, bin_at);
    CHECK(u32_at(bytes, bin_at + 4) == 0x004E4942u);
    CHECK(bin_length % 4 == 0);
    CHECK(bin_at + 8 + bin_length == bytes.size());
    a.bin = bytes.substr(bin_at + 8, bin_length);
    CHECK(!a.doc["buffers"][0].contains("uri"));
    const auto byte_length = a.doc["buffers"][0]["byteLength"].get<std::size_t>();
    CHECK(byte_length <= bin_length);
    CHECK(bin_length - byte_length < 4);
    for (std::size_t i = byte_length; i < a.bin.size(); ++i) CHECK(a.bin[i] == 0);
    return a;
}


int components(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC3") return 3;
    if (type == "VEC4") return 4;
    FAIL("unexpected accessor type " << type);
    return 0;
}

std::vector<float> floats(const Asset& a, int index) {
    const json& accessor = a.doc["accessors"][index];
    REQUIRE(accessor["componentType"] == 5126);
    const json& view = a.doc["bufferViews"][accessor["bufferView"].get<int>()];
    const std::size_t offset = view.value("byteOffset", 0u) + accessor.value("byteOffset", 0u);
    const std::size_t n = accessor["count"].get<std::size_t>() * static_cast<std::size_t>(components(accessor["type"]));
    REQUIRE(offset % 4 == 0);
    REQUIRE(offset + 4 * n <= a.bin.size());
    REQUIRE(4 * n <= view["byteLength"].get<std::size_t>());
    std::vector<float> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t bits = 0;  // little-endian, whatever the host
        for (int k = 3; k >= 0; --k) bits = bits << 8 | static_cast<unsigned char>(a.bin[offset + 4 * i + static_cast<std::size_t>(k)]);
        std::memcpy(&out[i], &bits, 4);
    }
    return out;
}

// The animation of node 0 as a viewer sees it (glTF 2.0 "Animation sampler interpolation").
struct Track {
    std::vector<double> times;
    bool cubic = true;
    std::vector<float> translation, rotation;  // raw sampler outputs

    // Element i (of width n) of key k: for CUBICSPLINE part 0 is the in-tangent, 1 the value,
    // 2 the out-tangent; for LINEAR only the value.
    double at(const std::vector<float>& data, int n, std::size_t k, int part, int i) const {
        return cubic ? data[(3 * k + static_cast<std::size_t>(part)) * n + i] : data[k * n + i];
    }
    std::size_t interval(double t) const {
        const auto it = std::upper_bound(times.begin(), times.end(), t);
        return std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - times.begin(), 1)) - 1,
                                     times.size() - 2);
    }
    // Appendix C: v_t = (2s^3 - 3s^2 + 1) v_k + t_d (s^3 - 2s^2 + s) b_k + (-2s^3 + 3s^2) v_k+1
    // + t_d (s^3 - s^2) a_k+1, with t_d the key interval and s = (t - t_k) / t_d.
    std::array<double, 4> curve(const std::vector<float>& data, int n, double t) const {
        const std::size_t k = interval(t);
        const double td = times[k + 1] - times[k], s = (t - times[k]) / td;
        std::array<double, 4> r{};
        for (int i = 0; i < n; ++i) {
            if (cubic) {
                r[i] = (2 * s * s * s - 3 * s * s + 1) * at(data, n, k, 1, i) +
                       td * (s * s * s - 2 * s * s + s) * at(data, n, k, 2, i) +
                       (-2 * s * s * s + 3 * s * s) * at(data, n, k + 1, 1, i) +
                       td * (s * s * s - s * s) * at(data, n, k + 1, 0, i);
            } else {
                r[i] = (1 - s) * at(data, n, k, 1, i) + s * at(data, n, k + 1, 1, i);
            }
        }
        return r;
    }
    Vec3 position(double t) const {
        const auto r = curve(translation, 3, t);
        return {r[0], r[1], r[2]};
    }
    Quat orientation(double t) const {  // w x y z, normalised
        if (cubic) {
            const auto r = curve(rotation, 4, t);
            return normalized(Quat{r[3], r[0], r[1], r[2]});
        }
        // Appendix C "Spherical Linear Interpolation", the short way.
        const std::size_t k = interval(t);
        const double s = (t - times[k]) / (times[k + 1] - times[k]);
        double d = 0;
        for (int i = 0; i < 4; ++i) d += at(rotation, 4, k, 1, i) * at(rotation, 4, k + 1, 1, i);
        const double a = std::acos(std::min(1.0, std::abs(d))), sign = d < 0 ? -1 : 1;
        const double w0 = a > 1e-9 ? std::sin(a * (1 - s)) / std::sin(a) : 1 - s;
        const double w1 = a > 1e-9 ? std::sin(a * s) / std::sin(a) : s;
        double r[4];
        for (int i = 0; i < 4; ++i) r[i] = w0 * at(rotation, 4, k, 1, i) + sign * w1 * at(rotation, 4, k + 1, 1, i);
        return normalized(Quat{r[3], r[0], r[1], r[2]});
    }
};

Track track_of(const Asset& a) {
    const json& animation = a.doc["animations"][0];
    REQUIRE(animation["channels"].size() == 2);
    Track track;
    int input = -1;
    for (const json& channel : animation["channels"]) {
        REQUIRE(channel["target"]["node"] == 0);
        const json& sampler = animation["samplers"][channel["sampler"].get<int>()];
        if (input >= 0) CHECK(sampler["input"] == input);
        input = sampler["input"];
        track.cubic = sampler["interpolation"] == "CUBICSPLINE";
        const std::vector<float> out = floats(a, sampler["output"]);
        if (channel["target"]["path"] == "translation") track.translation = out;
        else if (channel["target"]["path"] == "rotation") track.rotation = out;
        else FAIL("unexpected channel");
    }
    for (float t : floats(a, input)) track.times.push_back(t);
    const std::size_t per_key = track.cubic ? 3 : 1;
    REQUIRE(track.translation.size() == 3 * per_key * track.times.size());
    REQUIRE(track.rotation.size() == 4 * per_key * track.times.size());
    return track;
}

// The state's position in metres, glTF's unit: the spec's units.length converted.
Vec3 metres(const Motion& motion, const Vec3& p) {
    const LengthConversion c(motion.length_unit(), LengthUnit::m);
    return {c(p.x), c(p.y), c(p.z)};
}

struct Errors {
    double position = 0, rotation = 0;
};

// Largest viewer errors at `per_interval` - 1 interior points of every key interval
// (per_interval = 2: the midpoints).
Errors errors(const Track& track, const Motion& motion, int per_interval, double time_offset = 0) {
    Errors e;
    for (std::size_t k = 0; k + 1 < track.times.size(); ++k) {
        for (int i = 1; i < per_interval; ++i) {
            const double t = track.times[k] + (track.times[k + 1] - track.times[k]) * i / per_interval;
            const State s = motion.at(t + time_offset);
            e.position = std::max(e.position, norm(metres(motion, s.position) - track.position(t)));
            e.rotation = std::max(e.rotation, rotation_angle(s.orientation, track.orientation(t)));
        }
    }
    return e;
}

double key_dot(const Track& track, std::size_t k) {
    double d = 0;
    for (int i = 0; i < 4; ++i) d += track.at(track.rotation, 4, k, 1, i) * track.at(track.rotation, 4, k + 1, 1, i);
    return d;
}

// A motion with no breakpoint inside its time range: a single cubic path piece, a single
// timing piece, a rotation through two keys (one KKS span) that starts already turning.
const char* const kSmooth = R"(scriptmotion: 1
name: smooth
path:
  bspline:
    points: [[0, 0, 0], [2, 3, 1], [5, -1, 2], [6, 2, 0]]
timing:
  ease_in_out: {start: 0, duration: 2}
rotation:
  through:
    - {t: 0, q: [1, 0, 0, 0]}
    - {t: 2, axis: [1, 2, 3], angle_deg: 150}
  start_angular_velocity: [1, 0, 2]
  end_angular_velocity: [0, -1, 0]
)";

}  // namespace

TEST_CASE("gltf: keys are the sample times in float32, values the exact motion, tangents v and dq/dt") {
    const ScratchDir dir("gltf-keys");
    const fs::path spec = example_path("11_rotation_through_keys.yaml");
    const Motion motion = motion_of(spec);
    eval_to(spec, "--dt 0.05", dir / "out.gltf");
    const Asset a = read_gltf(dir / "out.gltf");
    CHECK(a.doc["asset"]["version"] == "2.0");
    CHECK(a.doc["scene"] == 0);
    CHECK(a.doc["scenes"][0]["nodes"] == json::array({0}));
    CHECK(a.doc["nodes"][0]["name"] == "tumbling_through_keys");
    CHECK(a.doc["animations"][0]["name"] == "tumbling_through_keys");
    const Track track = track_of(a);
    CHECK(track.cubic);

    const SampleTimes expected = SampleTimes::every(motion.start_time(), motion.end_time(), 0.05);
    REQUIRE(track.times.size() == expected.size());
    const json& input = a.doc["accessors"][a.doc["animations"][0]["samplers"][0]["input"].get<int>()];
    CHECK(input["min"][0].get<double>() == track.times.front());
    CHECK(input["max"][0].get<double>() == track.times.back());
    const std::size_t n = track.times.size();
    for (std::size_t k = 0; k < n; ++k) {
        INFO("key " << k);
        CHECK(track.times[k] == static_cast<double>(static_cast<float>(expected[k])));
        const State s = motion.at(track.times[k]);
        const double p[3] = {s.position.x, s.position.y, s.position.z};
        const double v[3] = {s.velocity.x, s.velocity.y, s.velocity.z};
        for (int i = 0; i < 3; ++i) {
            CHECK(track.at(track.translation, 3, k, 1, i) == static_cast<float>(p[i]));
            CHECK(track.at(track.translation, 3, k, 0, i) == (k == 0 ? 0.0f : static_cast<float>(v[i])));
            CHECK(track.at(track.translation, 3, k, 2, i) == (k + 1 == n ? 0.0f : static_cast<float>(v[i])));
        }
        // The stored quaternion is +-q; its tangent is dq/dt of the same sign:
        // d/dt (w, u) = (-omega.u / 2, (w omega + omega x u) / 2).
        const Quat stored{track.at(track.rotation, 4, k, 1, 3), track.at(track.rotation, 4, k, 1, 0),
                          track.at(track.rotation, 4, k, 1, 1), track.at(track.rotation, 4, k, 1, 2)};
        const Quat q = dot(stored, s.orientation) < 0 ? -s.orientation : s.orientation;
        const double qs[4] = {q.x, q.y, q.z, q.w};
        const Vec3 w = s.angular_velocity, u = q.vec();
        const Vec3 du = (w * q.w + cross(w, u)) * 0.5;
        const double dq[4] = {du.x, du.y, du.z, -dot(w, u) / 2};
        for (int i = 0; i < 4; ++i) {
            CHECK(track.at(track.rotation, 4, k, 1, i) == static_cast<float>(qs[i]));
            if (k > 0) CHECK(track.at(track.rotation, 4, k, 0, i) == doctest::Approx(dq[i]).epsilon(1e-6).scale(1));
            if (k + 1 < n) CHECK(track.at(track.rotation, 4, k, 2, i) == doctest::Approx(dq[i]).epsilon(1e-6).scale(1));
        }
        if (k + 1 < n) CHECK(key_dot(track, k) > 0);
    }
    CHECK(track.at(track.rotation, 4, 0, 0, 3) == 0.0f);
    CHECK(track.at(track.rotation, 4, n - 1, 2, 3) == 0.0f);
    // At the keys the viewer's curve is the stored value.
    for (std::size_t k = 0; k < n; k += 10) CHECK(rotation_angle(motion.at(track.times[k]).orientation, track.orientation(track.times[k])) < 1e-6);
}

TEST_CASE("gltf: the viewer's cubic Hermite is within h^4/384 max|Y''''| of the motion, falling 16x per halving") {
    const ScratchDir dir("gltf-hermite");
    write_file(dir / "smooth.yaml", kSmooth);
    const Motion motion = motion_from_yaml(kSmooth, "smooth.yaml");
    Errors previous;
    for (int keys : {11, 21, 41, 81}) {
        INFO(keys << " keys");
        const fs::path out = dir / ("smooth" + std::to_string(keys) + ".gltf");
        eval_to(dir / "smooth.yaml", "--samples " + std::to_string(keys), out);
        const Track track = track_of(read_gltf(out));
        const double h = 2.0 / (keys - 1);
        // The bound per component, max|r_i''''| from fourth differences of the exact motion;
        // |angle| <= 2 |q - H| to first order, with the same bound on each quaternion component.
        double m4[7] = {0, 0, 0, 0, 0, 0, 0};
        const double d = 0.005;
        for (double t = 2 * d; t <= 2 - 2 * d; t += d) {
            State s[5];
            for (int j = 0; j < 5; ++j) s[j] = motion.at(t + (j - 2) * d);
            for (int j = 1; j < 5; ++j)
                if (dot(s[j].orientation, s[j - 1].orientation) < 0) s[j].orientation = -s[j].orientation;
            const auto fourth = [&](auto get) {
                return std::abs(get(s[0]) - 4 * get(s[1]) + 6 * get(s[2]) - 4 * get(s[3]) + get(s[4])) / (d * d * d * d);
            };
            m4[0] = std::max(m4[0], fourth([](const State& x) { return x.position.x; }));
            m4[1] = std::max(m4[1], fourth([](const State& x) { return x.position.y; }));
            m4[2] = std::max(m4[2], fourth([](const State& x) { return x.position.z; }));
            m4[3] = std::max(m4[3], fourth([](const State& x) { return x.orientation.w; }));
            m4[4] = std::max(m4[4], fourth([](const State& x) { return x.orientation.x; }));
            m4[5] = std::max(m4[5], fourth([](const State& x) { return x.orientation.y; }));
            m4[6] = std::max(m4[6], fourth([](const State& x) { return x.orientation.z; }));
        }
        const double scale = std::pow(h, 4) / 384;
        const double position_bound = scale * std::sqrt(m4[0] * m4[0] + m4[1] * m4[1] + m4[2] * m4[2]);
        const double rotation_bound = 2 * scale * std::sqrt(m4[3] * m4[3] + m4[4] * m4[4] + m4[5] * m4[5] + m4[6] * m4[6]);
        const Errors mid = errors(track, motion, 2);
        const Errors dense = errors(track, motion, 16);
        MESSAGE(keys << " keys: midpoint error " << mid.position << " (bound " << position_bound << "), rotation "
                     << mid.rotation << " rad (bound " << rotation_bound << ")");
        // 1e-6: float32 rounding of the stored values (|r| <= 7).
        CHECK(dense.position <= 1.05 * position_bound + 1e-6);
        CHECK(dense.rotation <= 1.05 * rotation_bound + 1e-6);
        CHECK(dense.position <= 1.01 * mid.position + 1e-6);
        // ~16 (h^4), not 8 (h^3) or 4 (h^2), while the errors are well above float32 rounding.
        if (previous.position > 0 && mid.position > 1e-5) {
            CHECK(previous.position / mid.position > 11);
            CHECK(previous.position / mid.position < 22);
        }
        if (previous.rotation > 0 && mid.rotation > 1e-6) {
            CHECK(previous.rotation / mid.rotation > 11);
            CHECK(previous.rotation / mid.rotation < 22);
        }
        previous = mid;
    }
}

TEST_CASE("gltf: every example at --dt 0.05 stays within the Hermite bound on intervals without a breakpoint") {
    const ScratchDir dir("gltf-examples");
    for (const fs::path& spec : examples()) {
        INFO(spec.filename().string());
        const Motion motion = motion_of(spec);
        eval_to(spec, "--dt 0.05", dir / "out.glb");
        const Track track = track_of(read_glb(dir / "out.glb"));
        const std::vector<double> breaks = gltf::breakpoints(motion, motion.start_time(), motion.end_time(), 100000);
        double worst = 0;  // error / bound, position, where the bound is above float32 rounding
        int checked = 0;
        for (std::size_t k = 0; k + 1 < track.times.size(); ++k) {
            const double a = track.times[k], b = track.times[k + 1], h = b - a;
            const auto inside = std::lower_bound(breaks.begin(), breaks.end(), a);
            if (inside != breaks.end() && *inside <= b) continue;
            // max|r''''| on [a, b] from fourth differences, the stencil kept inside the interval.
            const double d = h / 16;
            double m4[3] = {0, 0, 0};
            for (double t = a + 2 * d; t <= b - 2 * d + 1e-12; t += d) {
                State s[5];
                for (int j = 0; j < 5; ++j) s[j] = motion.at(t + (j - 2) * d);
                for (State& state : s) state.position = metres(motion, state.position);
                const double p[5][3] = {{s[0].position.x, s[0].position.y, s[0].position.z},
                                        {s[1].position.x, s[1].position.y, s[1].position.z},
                                        {s[2].position.x, s[2].position.y, s[2].position.z},
                                        {s[3].position.x, s[3].position.y, s[3].position.z},
                                        {s[4].position.x, s[4].position.y, s[4].position.z}};
                for (int i = 0; i < 3; ++i)
                    m4[i] = std::max(m4[i], std::abs(p[0][i] - 4 * p[1][i] + 6 * p[2][i] - 4 * p[3][i] + p[4][i]) / std::pow(d, 4));
            }
            const double bound = std::pow(h, 4) / 384 * std::sqrt(m4[0] * m4[0] + m4[1] * m4[1] + m4[2] * m4[2]);
            for (int i = 1; i < 8; ++i) {
                const double t = a + h * i / 8;
                const Vec3 exact = metres(motion, motion.at(t).position);
                const double e = norm(exact - track.position(t));
                const double floor = 4e-7 * std::max(1.0, norm(exact));  // float32 values
                CHECK(e <= 1.25 * bound + floor);
                if (bound > floor) {
                    worst = std::max(worst, e / bound);
                    checked += i == 1;
                }
            }
        }
        if (checked > 0) MESSAGE(spec.filename().string() << ": largest error / bound " << worst << " over " << checked << " intervals");
    }
}

TEST_CASE("gltf: LINEAR samplers store one value per key, lerp and slerp within h^2/8 max|a|") {
    const ScratchDir dir("gltf-linear");
    const fs::path spec = example_path("11_rotation_through_keys.yaml");
    const Motion motion = motion_of(spec);
    eval_to(spec, "--dt 0.05 --interpolation linear", dir / "out.gltf");
    const Asset a = read_gltf(dir / "out.gltf");
    for (const json& sampler : a.doc["animations"][0]["samplers"]) CHECK(sampler["interpolation"] == "LINEAR");
    const Track track = track_of(a);
    CHECK(!track.cubic);
    double max_acceleration = 0;
    for (double t = 0; t <= 6; t += 0.001) max_acceleration = std::max(max_acceleration, norm(motion.at(t).acceleration));
    for (std::size_t k = 0; k < track.times.size(); ++k) {
        const State s = motion.at(track.times[k]);
        CHECK(track.at(track.translation, 3, k, 1, 0) == static_cast<float>(s.position.x));
        CHECK(track.at(track.translation, 3, k, 1, 2) == static_cast<float>(s.position.z));
        if (k + 1 < track.times.size()) CHECK(key_dot(track, k) > 0);
    }
    const Errors e = errors(track, motion, 8);
    CHECK(e.position <= 0.05 * 0.05 / 8 * max_acceleration + 1e-6);
    CHECK(e.rotation < 1e-2);
    CHECK(e.position > errors(track_of(read_gltf([&] {
                                  eval_to(spec, "--dt 0.05", dir / "cubic.gltf");
                                  return dir / "cubic.gltf";
                              }())),
                              motion, 8)
                           .position *
                           10);
}

TEST_CASE("gltf: GLB holds the same JSON and buffer as the .gltf, in an aligned container") {
    const ScratchDir dir("gltf-glb");
    const fs::path spec = example_path("10_follow_path_helix.yaml");
    eval_to(spec, "--dt 0.05 --path-line", dir / "out.gltf");
    eval_to(spec, "--dt 0.05 --path-line", dir / "out.glb");
    eval_to(spec, "--dt 0.05 --path-line --format glb", dir / "again");
    const Asset text = read_gltf(dir / "out.gltf");
    const Asset binary = read_glb(dir / "out.glb");
    CHECK(read_file(dir / "again") == read_file(dir / "out.glb"));  // --format, and byte-identical runs
    CHECK(binary.bin == text.bin);
    json a = text.doc, b = binary.doc;
    a["buffers"][0].erase("uri");
    CHECK(a == b);
    for (const json& view : b["bufferViews"]) CHECK(view["byteOffset"].get<std::size_t>() % 4 == 0);
}

TEST_CASE("gltf: --tolerance keys keep the viewer within TOL, breakpoints included") {
    const ScratchDir dir("gltf-tolerance");
    for (const fs::path& spec : examples()) {
        const Motion motion = motion_of(spec);
        const std::vector<double> breaks = gltf::breakpoints(motion, motion.start_time(), motion.end_time(), 100000);
        struct Case {
            std::string tolerance, options;
        };
        std::size_t keys[3] = {0, 0, 0};
        std::size_t i = 0;
        for (const Case& c : {Case{"1e-3", ""}, Case{"1e-5", ""}, Case{"1e-3", " --interpolation linear"}}) {
            const double tol = std::stod(c.tolerance);
            const std::string options = "--tolerance " + c.tolerance + c.options;
            INFO(spec.filename().string() << " " << options);
            const fs::path out = dir / "out.glb";
            const CommandResult r = run_cli("eval " + quoted(spec) + " " + options + " --verbose -o " + quoted(out));
            REQUIRE(r.status == 0);
            CHECK(r.err.find("warning") == std::string::npos);
            const Track track = track_of(read_glb(out));
            // A motion starting after 0 gets a hold key at 0, named apart in the report.
            const bool hold = motion.start_time() > 0;
            CHECK(r.err.find(std::to_string(track.times.size() - hold) + " keys" +
                             (hold ? " and a hold key at t = 0;" : ";")) != std::string::npos);
            CHECK(track.times.front() == 0);
            CHECK(track.times[hold] == static_cast<double>(static_cast<float>(motion.start_time())));
            CHECK(track.times.back() == static_cast<double>(static_cast<float>(motion.end_time())));
            for (double t : breaks) {
                CHECK(std::binary_search(track.times.begin(), track.times.end(), static_cast<double>(static_cast<float>(t))));
            }
            const Errors e = errors(track, motion, 32);  // 31 points inside every key interval
            MESSAGE(spec.filename().string() << " " << options << ": " << track.times.size() << " keys, error "
                                             << e.position << ", " << e.rotation << " rad");
            CHECK(e.position <= LengthConversion(motion.length_unit(), LengthUnit::m)(tol));  // TOL in the spec's unit
            CHECK(e.rotation <= tol);
            keys[i++] = track.times.size();
        }
        CHECK(keys[1] > keys[0]);
        CHECK(keys[2] > keys[0]);
    }
}

TEST_CASE("gltf: keys planned for a tolerance are the keys the sample sink builds at their times") {
    // The CLI's --tolerance path writes the planner's keys (write_gltf); the given-times path
    // (make_gltf_writer, a sample sink) builds its keys again from the times. Both must give
    // the same file, and the planner's keys must hold the motion's values at their times.
    const char* const early = R"(scriptmotion: 1
name: early
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  ease_in_out: {start: -1.3, duration: 2}
rotation:
  through:
    - {t: -1.3, q: [1, 0, 0, 0]}
    - {t: 0.7, axis: [1, 2, 3], angle_deg: 250}
)";
    std::vector<std::pair<std::string, Motion>> motions;
    for (const fs::path& spec : examples()) motions.emplace_back(spec.filename().string(), motion_of(spec));
    motions.emplace_back("early (time_offset -1.3)", motion_from_yaml(early, "early.yaml"));
    std::size_t files = 0;
    for (const auto& [name, motion] : motions) {
        DocumentInfo info;
        info.name = motion.name();
        info.t0 = motion.start_time();
        info.t1 = motion.end_time();
        for (const GltfInterpolation interpolation : {GltfInterpolation::cubic, GltfInterpolation::linear}) {
            const GltfKeys planned = gltf_keys_within(motion, info.t0, info.t1, 1e-4, interpolation, kMaxGltfKeys);
            INFO(name << (interpolation == GltfInterpolation::linear ? " linear" : " cubic") << ", "
                      << planned.keys.size() << " keys");
            REQUIRE(planned.keys.size() >= 2);
            CHECK(planned.report.keys == planned.keys.size());
            CHECK(planned.report.time_offset == (info.t0 < 0 ? info.t0 : 0));
            std::vector<double> times;
            for (const GltfKey& key : planned.keys) {
                const double t = planned.report.time_offset + key.time;
                const State s = motion.at(t);
                CHECK(key.translation[0] == static_cast<float>(metres(motion, s.position).x));
                CHECK(key.translation_rate[2] == static_cast<float>(metres(motion, s.velocity).z));
                CHECK(std::abs(key.rotation[3]) == std::abs(static_cast<float>(s.orientation.w)));
                times.push_back(t);
            }
            for (const bool binary : {false, true}) {
                GltfOptions options;
                options.interpolation = interpolation;
                options.binary = binary;
                std::ostringstream direct, sunk;
                write_gltf(direct, motion, planned, options, info);
                const auto writer = make_gltf_writer(sunk, motion, options, info);
                Sampler(motion).run(SampleTimes::listed(times), *writer);
                writer->finish();
                CHECK(direct.str() == sunk.str());
                const GltfReport& r = writer->report();
                CHECK(r.keys == planned.report.keys);
                CHECK(r.position_error == planned.report.position_error);
                CHECK(r.position_error_time == planned.report.position_error_time);
                CHECK(r.rotation_error == planned.report.rotation_error);
                CHECK(r.rotation_error_time == planned.report.rotation_error_time);
                CHECK(r.time_offset == planned.report.time_offset);
                files += !direct.str().empty();
            }
        }
    }
    CHECK(files == 4 * motions.size());
}

TEST_CASE("gltf: write_gltf refuses fewer than two keys and writes nothing") {
    const Motion motion = motion_from_yaml(kSmooth, "smooth.yaml");
    GltfKeys keys = gltf_keys_within(motion, 0, 2, 1e-3, GltfInterpolation::cubic, kMaxGltfKeys);
    keys.keys.resize(1);
    std::ostringstream out;
    CHECK_THROWS_WITH_AS(write_gltf(out, motion, keys, GltfOptions{}, DocumentInfo{}),
                         "glTF animation needs at least two sample times", std::invalid_argument);
    CHECK(out.str().empty());
}

TEST_CASE("gltf: node layout with --no-mesh, --path-line, --mesh-size and --up z") {
    const ScratchDir dir("gltf-nodes");
    const fs::path spec = example_path("03_advanced_constant_speed.yaml");
    const Motion motion = motion_of(spec);

    eval_to(spec, "--samples 5", dir / "plain.gltf");
    const Asset plain = read_gltf(dir / "plain.gltf");
    REQUIRE(plain.doc["nodes"].size() == 1);
    REQUIRE(plain.doc["meshes"].size() == 1);
    CHECK(plain.doc["nodes"][0]["mesh"] == 0);
    // Default box: 5% of the path's bounding-box diagonal along body x, half that along y, a quarter along z.
    const json& box = plain.doc["accessors"][plain.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>()];
    const double edge = 2 * box["max"][0].get<double>();
    CHECK(edge > 0.5);
    CHECK(edge < 2);
    CHECK(box["max"][1].get<double>() == doctest::Approx(edge / 4));
    CHECK(box["max"][2].get<double>() == doctest::Approx(edge / 8));

    eval_to(spec, "--samples 5 --mesh-size 2", dir / "sized.gltf");
    const Asset sized = read_gltf(dir / "sized.gltf");
    const json& sized_box = sized.doc["accessors"][sized.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>()];
    CHECK(sized_box["max"] == json::array({1.0, 0.5, 0.25}));
    CHECK(sized_box["min"] == json::array({-1.0, -0.5, -0.25}));

    eval_to(spec, "--samples 5 --no-mesh", dir / "bare.gltf");
    const Asset bare = read_gltf(dir / "bare.gltf");
    CHECK(!bare.doc.contains("meshes"));
    CHECK(!bare.doc["nodes"][0].contains("mesh"));
    CHECK(track_of(bare).translation == track_of(plain).translation);

    eval_to(spec, "--samples 5 --no-mesh --path-line", dir / "line.gltf");
    const Asset line = read_gltf(dir / "line.gltf");
    REQUIRE(line.doc["nodes"].size() == 2);
    CHECK(line.doc["scenes"][0]["nodes"] == json::array({0, 1}));
    const json& primitive = line.doc["meshes"][line.doc["nodes"][1]["mesh"].get<int>()]["primitives"][0];
    CHECK(primitive["mode"] == 3);
    const std::vector<float> points = floats(line, primitive["attributes"]["POSITION"]);
    const auto pieces = motion.arc_length().path().pieces.size();
    CHECK(points.size() == 3 * (32 * pieces + 1));
    CHECK(points[0] == 0.0f);
    CHECK(points[points.size() - 3] == 13.0f);  // the path's end control point
    CHECK(points[points.size() - 1] == 2.0f);

    eval_to(spec, "--samples 5 --path-line --up z", dir / "zup.gltf");
    const Asset zup = read_gltf(dir / "zup.gltf");
    REQUIRE(zup.doc["nodes"].size() == 3);
    CHECK(zup.doc["scenes"][0]["nodes"] == json::array({2}));
    const json& root = zup.doc["nodes"][2];
    CHECK(root["children"] == json::array({0, 1}));
    CHECK(root["rotation"][0].get<double>() == doctest::Approx(-std::sqrt(0.5)));
    CHECK(root["rotation"][3].get<double>() == doctest::Approx(std::sqrt(0.5)));
    CHECK(track_of(zup).translation == track_of(plain).translation);  // the animated node's own values
    CHECK(track_of(zup).rotation == track_of(plain).rotation);
}

TEST_CASE("gltf: a spin of more than 180 degrees between keys is followed the right way round") {
    // About 160 degrees per second; keys every 1.25 s are 200 degrees apart, so the nearest
    // sign of the next key would send the viewer back the short way.
    const char* const spin = R"(scriptmotion: 1
name: spin
path:
  bspline:
    points: [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]
timing:
  constant_speed: {start: 0, duration: 5}
rotation:
  through:
    - {t: 0, axis: [0, 0, 1], angle_deg: 0}
    - {t: 1, axis: [0, 0, 1], angle_deg: 160}
    - {t: 2, axis: [0, 0, 1], angle_deg: 320}
    - {t: 3, axis: [0, 0, 1], angle_deg: 480}
    - {t: 4, axis: [0, 0, 1], angle_deg: 640}
    - {t: 5, axis: [0, 0, 1], angle_deg: 800}
  start_angular_velocity: [0, 0, 2.79]
  end_angular_velocity: [0, 0, 2.79]
)";
    const ScratchDir dir("gltf-spin");
    write_file(dir / "spin.yaml", spin);
    const Motion motion = motion_from_yaml(spin, "spin.yaml");
    eval_to(dir / "spin.yaml", "--dt 1.25", dir / "spin.gltf");
    const Track track = track_of(read_gltf(dir / "spin.gltf"));
    bool any_negative = false;
    for (std::size_t k = 0; k + 1 < track.times.size(); ++k) any_negative = any_negative || key_dot(track, k) < 0;
    CHECK(any_negative);
    const Errors e = errors(track, motion, 8);
    MESSAGE("spin, keys 200 degrees apart: max rotation error " << e.rotation << " rad");
    CHECK(e.rotation < 0.1);
}

TEST_CASE("gltf: a motion starting before t = 0 is shifted to start at 0") {
    const char* const early = R"(scriptmotion: 1
name: early
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {start: -1, duration: 2}
)";
    const ScratchDir dir("gltf-early");
    write_file(dir / "early.yaml", early);
    const Motion motion = motion_from_yaml(early, "early.yaml");
    eval_to(dir / "early.yaml", "--dt 0.5", dir / "early.gltf");
    const Asset a = read_gltf(dir / "early.gltf");
    CHECK(a.doc["animations"][0]["extras"]["time_offset"] == -1.0);
    const Track track = track_of(a);
    CHECK(track.times == std::vector<double>{0, 0.5, 1, 1.5, 2});
    CHECK(track.at(track.translation, 3, 1, 1, 0) == static_cast<float>(motion.at(-0.5).position.x));
    CHECK(errors(track, motion, 4, -1).position < 1e-2);  // h = 0.5; a wrong offset would be off by O(1)
    eval_to(dir / "early.yaml", "--tolerance 1e-4", dir / "tol.gltf");
    const Track tol = track_of(read_gltf(dir / "tol.gltf"));
    CHECK(tol.times.front() == 0);
    CHECK(errors(tol, motion, 16, -1).position <= 1e-4);
}

TEST_CASE("gltf: a first key after t = 0 gets a hold key at 0, the node still until it, the rest unchanged") {
    const ScratchDir dir("gltf-hold");
    const fs::path late = example_path("03_advanced_constant_speed.yaml");  // starts at 1
    const fs::path early = example_path("01_simple_constant_speed.yaml");   // starts at 0
    struct Case {
        fs::path spec;
        std::string options, file;
    };
    const Case cases[] = {{late, "--dt 0.25", "cubic.gltf"},
                          {late, "--dt 0.25 --interpolation linear", "linear.glb"},
                          {late, "--tolerance 1e-3", "tolerance.glb"},
                          {early, "--from 0.7 --dt 0.1", "from.gltf"},
                          {early, "--from 0.7 --tolerance 1e-3 --interpolation linear", "from_linear.gltf"}};
    for (const Case& c : cases) {
        INFO(c.spec.filename().string() << " " << c.options);
        const Motion motion = motion_of(c.spec);
        const fs::path out = dir / c.file;
        const CommandResult r = run_cli("eval " + quoted(c.spec) + " " + c.options + " --verbose -o " + quoted(out));
        REQUIRE(r.status == 0);
        const Asset a = out.extension() == ".glb" ? read_glb(out) : read_gltf(out);
        const Track track = track_of(a);
        const std::size_t n = track.times.size();
        REQUIRE(n >= 3);
        CHECK(r.err.find(std::to_string(n - 1) + " keys and a hold key at t = 0;") != std::string::npos);
        // The hold key: time 0, the first key's pose, zero tangents; the first key's in-tangent zero.
        const double first = track.times[1];
        CHECK(track.times[0] == 0);
        CHECK(first == static_cast<double>(static_cast<float>(c.options.find("--from") != std::string::npos ? 0.7 : 1.0)));
        const State s0 = motion.at(first);
        for (int i = 0; i < 3; ++i) {
            CHECK(track.at(track.translation, 3, 0, 1, i) == track.at(track.translation, 3, 1, 1, i));
            if (track.cubic) {
                CHECK(track.at(track.translation, 3, 0, 0, i) == 0);
                CHECK(track.at(track.translation, 3, 0, 2, i) == 0);
                CHECK(track.at(track.translation, 3, 1, 0, i) == 0);
            }
        }
        for (int i = 0; i < 4; ++i) {
            CHECK(track.at(track.rotation, 4, 0, 1, i) == track.at(track.rotation, 4, 1, 1, i));
            if (track.cubic) {
                CHECK(track.at(track.rotation, 4, 0, 0, i) == 0);
                CHECK(track.at(track.rotation, 4, 0, 2, i) == 0);
                CHECK(track.at(track.rotation, 4, 1, 0, i) == 0);
            }
        }
        if (track.cubic) CHECK(track.at(track.translation, 3, 1, 2, 0) == static_cast<float>(s0.velocity.x));
        // The viewer's curve on [0, first] (the glTF Hermite, or lerp and slerp) is the first pose.
        const Vec3 p0{track.at(track.translation, 3, 1, 1, 0), track.at(track.translation, 3, 1, 1, 1),
                      track.at(track.translation, 3, 1, 1, 2)};
        double moved = 0, turned = 0;
        for (int i = 0; i <= 64; ++i) {
            const double t = first * i / 64;
            moved = std::max(moved, norm(track.position(t) - p0));
            turned = std::max(turned, rotation_angle(track.orientation(t), s0.orientation));
        }
        CHECK(moved <= 1e-14 * std::max(1.0, norm(p0)));
        CHECK(turned <= 1e-6);  // float32 quaternion of q(first)
        CHECK(norm(p0 - s0.position) <= 1e-6 * std::max(1.0, norm(s0.position)));
        // From the first key on, the keys are the planner's, as without a hold key.
        std::vector<double> times(track.times.begin() + 1, track.times.end());
        const GltfKeys planned = gltf::keys_at(motion, times, 0, track.cubic ? GltfInterpolation::cubic : GltfInterpolation::linear);
        CHECK(planned.report.hold_key);
        REQUIRE(planned.keys.size() == n - 1);
        for (std::size_t k = 1; k < n; ++k) {
            const GltfKey& key = planned.keys[k - 1];
            for (int i = 0; i < 3; ++i) {
                CHECK(track.at(track.translation, 3, k, 1, i) == key.translation[i]);
                if (track.cubic && k > 1) CHECK(track.at(track.translation, 3, k, 0, i) == key.translation_rate[i]);
                if (track.cubic && k + 1 < n) CHECK(track.at(track.translation, 3, k, 2, i) == key.translation_rate[i]);
            }
            for (int i = 0; i < 4; ++i) {
                CHECK(track.at(track.rotation, 4, k, 1, i) == key.rotation[i]);
                if (track.cubic && k > 1) CHECK(track.at(track.rotation, 4, k, 0, i) == key.rotation_rate[i]);
                if (track.cubic && k + 1 < n) CHECK(track.at(track.rotation, 4, k, 2, i) == key.rotation_rate[i]);
            }
        }
        const json& input = a.doc["accessors"][a.doc["animations"][0]["samplers"][0]["input"].get<int>()];
        CHECK(input["min"][0] == 0.0);
        CHECK(a.doc["nodes"][0]["translation"][0].get<double>() == track.at(track.translation, 3, 1, 1, 0));
    }
}

TEST_CASE("gltf: a first time that rounds to 0 in float32 is the key at 0, a later one gets a hold key") {
    const Motion motion = motion_of(example_path("01_simple_constant_speed.yaml"));  // [0, 4]
    for (const double from : {0.0, 1e-50, 1e-40, 1e-3}) {
        INFO("from " << from);
        const GltfKeys keys = gltf_keys_within(motion, from, motion.end_time(), 1e-3, GltfInterpolation::cubic, kMaxGltfKeys);
        const bool hold = static_cast<float>(from) > 0;  // 1e-50 rounds to 0; 1e-40 is a float32 subnormal
        CHECK(hold == (from >= 1e-40));
        CHECK(keys.report.hold_key == hold);
        CHECK(keys.report.keys == keys.keys.size());
        std::ostringstream out;
        write_gltf(out, motion, keys, GltfOptions{}, DocumentInfo{motion.name(), from, motion.end_time()});
        const json doc = json::parse(out.str());
        const json& input = doc["accessors"][doc["animations"][0]["samplers"][0]["input"].get<int>()];
        CHECK(input["count"] == keys.keys.size() + hold);
        CHECK(input["min"][0] == 0.0);
    }
}

TEST_CASE("gltf: a spec in millimetres is written in metres: keys, tangents, box and path line") {
    const ScratchDir dir("gltf-units");
    const fs::path spec = example_path("06_feeder_tray_loop.yaml");  // units: {length: mm}
    const Motion motion = motion_of(spec);
    REQUIRE(motion.length_unit() == LengthUnit::mm);
    eval_to(spec, "--samples 33 --to 0.04 --path-line", dir / "mm.gltf");
    const Asset a = read_gltf(dir / "mm.gltf");
    const Track track = track_of(a);
    REQUIRE(track.times.size() == 33);
    // The positions eval writes in metres, at the key times, rounded to float32, are the keys.
    std::string at;
    for (double t : track.times) at += (at.empty() ? "" : ",") + number_text(t);
    const CommandResult r = run_cli("eval " + quoted(spec) + " --at " + at + " --columns t,px,py,pz,vx,vy,vz --length-unit m");
    REQUIRE(r.status == 0);
    const auto rows = csv_numbers(r.out);
    REQUIRE(rows.size() == track.times.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
        for (int i = 0; i < 3; ++i) {
            CHECK(track.at(track.translation, 3, k, 1, i) == static_cast<float>(rows[k][1 + i]));
            if (k > 0) CHECK(track.at(track.translation, 3, k, 0, i) == static_cast<float>(rows[k][4 + i]));
        }
    }
    CHECK(std::abs(rows[0][1] - 0.00094) < 1e-12);  // 0.94 mm
    CHECK(a.doc["nodes"][0]["translation"][0].get<double>() == static_cast<double>(static_cast<float>(rows[0][1])));
    // The viewer's curve, in metres, follows the motion converted to metres (h = 1.25 ms on a 20 ms lap).
    double worst = 0;
    for (std::size_t k = 0; k + 1 < track.times.size(); ++k) {
        const double t = (track.times[k] + track.times[k + 1]) / 2;
        worst = std::max(worst, norm(motion.at(t).position * 1e-3 - track.position(t)));
    }
    CHECK(worst < 3e-5);    // metres: about 1% of the 2 mm loop (C2 joins of the through path)
    CHECK(worst > 1e-9);    // and not a curve in millimetres read as metres (off by ~1e-3)
    // The box is 5% of the path's diagonal in metres; the path line is in metres.
    const json& mesh = a.doc["meshes"][0]["primitives"][0]["attributes"];
    const double half_edge = a.doc["accessors"][mesh["POSITION"].get<int>()]["max"][0].get<double>();
    CHECK(half_edge > 2e-5);
    CHECK(half_edge < 1e-4);
    const json& line = a.doc["meshes"][1]["primitives"][0]["attributes"];
    const double line_max_x = a.doc["accessors"][line["POSITION"].get<int>()]["max"][0].get<double>();
    CHECK(line_max_x == doctest::Approx(0.00094).epsilon(0.01));
    // --mesh-size and --tolerance are in the spec's unit (mm): the box's edge is 0.5 mm, and the
    // viewer within 1e-3 mm = 1e-6 m; --verbose reports millimetres.
    const CommandResult tol = run_cli("eval " + quoted(spec) + " --to 0.02 --tolerance 1e-3 --mesh-size 0.5 --verbose -o " +
                                      quoted(dir / "tol.glb"));
    REQUIRE(tol.status == 0);
    const Asset b = read_glb(dir / "tol.glb");
    const json& box = b.doc["meshes"][0]["primitives"][0]["attributes"];
    CHECK(b.doc["accessors"][box["POSITION"].get<int>()]["max"][0].get<double>() == static_cast<double>(static_cast<float>(0.00025)));
    const Track fine = track_of(b);
    double error = 0;
    for (std::size_t k = 0; k + 1 < fine.times.size(); ++k)
        for (int i = 1; i < 8; ++i) {
            const double t = fine.times[k] + (fine.times[k + 1] - fine.times[k]) * i / 8;
            error = std::max(error, norm(motion.at(t).position * 1e-3 - fine.position(t)));
        }
    CHECK(error <= 1e-6);
    CHECK(error > 1e-9);
    const GltfKeys planned = gltf_keys_within(motion, 0, 0.02, 1e-3, GltfInterpolation::cubic, kMaxGltfKeys);
    CHECK(planned.report.position_error <= 1e-3);
    CHECK(planned.report.position_error > 1e-6);  // millimetres, not metres
    CHECK(planned.keys.size() == fine.times.size());
}

TEST_CASE("gltf: refused requests exit 2 and leave no file") {
    const ScratchDir dir("gltf-refused");
    const std::string spec = quoted(example_path("01_simple_constant_speed.yaml"));
    struct Case {
        std::string options, message;
    };
    const Case cases[] = {
        {"--tolerance 1e-3 -o out.csv", "apply to --format gltf and glb only"},
        {"--dt 0.1 --path-line", "apply to --format gltf and glb only"},
        {"--dt 0.1 --columns t,px -o out.gltf", "do not apply to --format gltf"},
        {"--dt 0.1 --format glb --precision 3", "do not apply to --format glb"},
        {"--tolerance 0 -o out.gltf", "--tolerance '0': expected a positive finite number"},
        {"--tolerance 1e-3 --dt 0.1 -o out.gltf", "--dt excludes --tolerance"},
        {"--at 1 -o out.gltf", "at least two sample times"},
        {"--dt 1e-8 --from 1 --to 1.000001 -o out.glb", "float32"},
        {"--dt 0.1 --mesh-size -1 -o out.gltf", "--mesh-size '-1': expected a positive finite number"},
        {"--dt 0.1 --interpolation quadratic -o out.gltf", "--interpolation"},
        {"--dt 0.1 --up x -o out.gltf", "--up"},
    };
    for (const Case& c : cases) {
        INFO(c.options);
        const CommandResult r = run_cli_in(dir.path, "eval " + spec + " " + c.options);
        CHECK(r.status == 2);
        CHECK(r.err.find(c.message) != std::string::npos);
        CHECK(r.err.find("scriptmotion: error: ") == 0);
        CHECK(fs::is_empty(dir.path));
    }
}
