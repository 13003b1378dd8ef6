// YamlTree -> Spec: the shape and types of scriptmotion-spec(5), every key path's position recorded
// in the SourceMap. Rules about values (counts, monotonicity, ranges) belong to build_motion.

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/spec/spec.hpp>
#include <scriptmotion/version.hpp>

#include "spec/edit_distance.hpp"
#include "spec/numeric_range.hpp"
#include "spec/override_tree.hpp"
#include "spec/yaml_core_schema.hpp"
#include "spec/yaml_tree.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <istream>
#include <iterator>
#include <optional>
#include <sstream>
#include <sys/stat.h>

namespace scriptmotion {
namespace {

using Kind = YamlNode::Kind;

std::string child_path(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
}

std::string item_path(const std::string& parent, std::size_t index) {
    return parent + "[" + std::to_string(index) + "]";
}

bool is_plain(const YamlNode& node) { return node.kind == Kind::scalar && !node.quoted; }

// What a node is, for "expected X, found Y" messages.
std::string describe(const YamlNode& node) {
    switch (node.kind) {
        case Kind::null: return "nothing (null)";
        case Kind::sequence: return "a list";
        case Kind::mapping: return "a mapping";
        case Kind::alias: return "an alias";
        case Kind::scalar: break;
    }
    const std::string tagged = node.tag.empty() || node.tag == "!" ? "" : " (tagged " + node.tag + ")";
    if (node.quoted) return "the string " + quote_text(node.value, '"') + tagged;
    return quote_text(node.value) + tagged;
}

// A number's text in a message, cut short when it is long (1 followed by a million zeros).
std::string number_shown(const std::string& text) { return quote_text(text, 0); }

class SpecReader {
public:
    SpecReader(const YamlTree& tree, SourceMap& source) : tree_(tree), source_(source) {}

    SceneSpec read();

private:
    // A mapping's entries, checked against the keys allowed there.
    struct Entry {
        std::string key;
        std::uint32_t value;
    };
    struct Mapping {
        std::string path;
        std::uint32_t node;
        std::vector<Entry> entries;
        std::optional<std::uint32_t> get(const std::string& key) const {
            for (const Entry& e : entries) {
                if (e.key == key) return e.value;
            }
            return std::nullopt;
        }
        bool has(const std::string& key) const { return get(key).has_value(); }
    };

    const YamlNode& node(std::uint32_t index) const { return tree_.resolve(index); }

    [[noreturn]] void fail(const std::string& path, const std::string& message) const {
        source_.fail(path, message);
    }

    // Records where path stands and returns the node there.
    const YamlNode& at(std::uint32_t index, const std::string& path) {
        source_.locations[source_.full_path(path)] = tree_.nodes[index].where;
        return node(index);
    }

    [[noreturn]] void wrong_type(std::uint32_t index, const std::string& path, const std::string& expected) {
        fail(path, "expected " + expected + ", found " + describe(node(index)));
    }

    Mapping mapping(std::uint32_t index, const std::string& path, std::initializer_list<const char*> allowed);
    double number(std::uint32_t index, const std::string& path);
    int integer(std::uint32_t index, const std::string& path, int min, int max);
    bool boolean(std::uint32_t index, const std::string& path);
    std::string text(std::uint32_t index, const std::string& path);
    std::vector<std::uint32_t> list(std::uint32_t index, const std::string& path, const std::string& of);
    template <std::size_t N>
    std::array<double, N> numbers(std::uint32_t index, const std::string& path, const char* what);
    Vec3 vec3(std::uint32_t index, const std::string& path) {
        const auto v = numbers<3>(index, path, "a point [x, y, z]");
        return {v[0], v[1], v[2]};
    }
    Quat quat(std::uint32_t index, const std::string& path) {
        const auto v = numbers<4>(index, path, "a quaternion [w, x, y, z]");
        return {v[0], v[1], v[2], v[3]};
    }
    std::vector<double> number_list(std::uint32_t index, const std::string& path);
    Parameterization parameterization(std::uint32_t index, const std::string& path);
    std::optional<std::uint32_t> exactly_one(const Mapping& m, std::initializer_list<const char*> forms, bool required);

    PathSpec path(std::uint32_t index);
    TimingSpec timing(std::uint32_t index);
    FastestSpec fastest(std::uint32_t index);
    void bspline_common(const Mapping& m, int& degree, std::vector<double>& knots);
    OrientationSpec orientation(const Mapping& m);
    std::vector<KeySpec> keys(std::uint32_t index);
    RotationSpec rotation(std::uint32_t index);
    LengthUnit units(std::uint32_t index);
    std::vector<BodySpec> bodies(std::uint32_t index, const SceneSpec& scene);
    std::optional<std::string> parent(std::uint32_t index);
    Spec read_motion(const Mapping& top);

    const YamlTree& tree_;
    SourceMap& source_;
};

SpecReader::Mapping SpecReader::mapping(std::uint32_t index, const std::string& path,
                                        std::initializer_list<const char*> allowed) {
    const YamlNode& n = at(index, path);
    if (n.kind != Kind::mapping) wrong_type(index, path, "a mapping");
    Mapping m{path, index, {}};
    for (std::size_t i = 0; i + 1 < n.items.size(); i += 2) {
        const std::uint32_t key_index = n.items[i];
        const YamlNode& key = node(key_index);
        const SourceLocation key_where = tree_.nodes[key_index].where;
        const std::string& name = key.value;
        auto fail_at_key = [&](const std::string& message) {
            // A key an override added is the override's: "--set timing.x=1: unknown key 'x'".
            if (key.kind == Kind::scalar && source_.override_of(child_path(path, name))) source_.fail(child_path(path, name), message);
            throw SpecError(Diagnostic{Severity::error, source_.file, key_where, source_.full_path(path), message});
        };
        if (key.kind != Kind::scalar) fail_at_key("expected a key name, found " + describe(key));
        if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
            std::vector<std::string> candidates(allowed.begin(), allowed.end());
            std::string message = "unknown key " + quote_text(name);
            if (auto suggestion = closest_name(name, candidates)) message += ", did you mean '" + *suggestion + "'?";
            std::string list;
            for (const auto& c : candidates) list += (list.empty() ? "" : ", ") + c;
            fail_at_key(message + " (expected one of: " + list + ")");
        }
        if (m.has(name)) {
            fail_at_key("duplicate key " + quote_text(name) + " (first given at line " +
                        std::to_string(source_.find(child_path(path, name)).line) + ")");
        }
        const std::string value_path = child_path(path, name);
        source_.locations[source_.full_path(value_path)] = tree_.nodes[n.items[i + 1]].where;
        m.entries.push_back({name, n.items[i + 1]});
    }
    return m;
}

double SpecReader::number(std::uint32_t index, const std::string& path) {
    const YamlNode& n = at(index, path);
    if (!is_plain(n)) wrong_type(index, path, "a number");
    const NumberKind kind = classify_number(n.value);
    if (kind == NumberKind::none) wrong_type(index, path, "a number");
    if (kind == NumberKind::not_finite) fail(path, "expected a finite number, found " + describe(n));
    double value = 0;
    const std::string& s = n.value;
    if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'o')) {
        unsigned long long v = 0;
        const auto r = std::from_chars(s.data() + 2, s.data() + s.size(), v, s[1] == 'x' ? 16 : 8);
        if (r.ec != std::errc()) fail(path, "the number " + number_shown(s) + " is out of range");
        value = static_cast<double>(v);
    } else {
        const char* begin = s.data() + (s[0] == '+' ? 1 : 0);
        const auto r = std::from_chars(begin, s.data() + s.size(), value);
        if (r.ec == std::errc::result_out_of_range) {
            // from_chars reports underflow to zero as out of range too; only overflow is an error.
            if (std::strtod(s.c_str(), nullptr) == 0.0 && errno == ERANGE) {
                value = 0;
            } else {
                fail(path, "the number " + number_shown(s) + " does not fit in a double");
            }
        } else if (r.ec != std::errc()) {
            wrong_type(index, path, "a number");
        }
    }
    if (!std::isfinite(value)) fail(path, "the number " + number_shown(s) + " does not fit in a double");
    return value;
}

int SpecReader::integer(std::uint32_t index, const std::string& path, int min, int max) {
    const YamlNode& n = at(index, path);
    // !!float 3 is the real 3.0, not an integer.
    if (!is_plain(n) || classify_number(n.value) != NumberKind::integer || n.tag == "!!float") {
        wrong_type(index, path, "an integer");
    }
    const double value = number(index, path);
    if (value < min || value > max) {
        fail(path, "expected an integer from " + std::to_string(min) + " to " + std::to_string(max) +
                       ", found " + number_shown(n.value));
    }
    return static_cast<int>(value);
}

bool SpecReader::boolean(std::uint32_t index, const std::string& path) {
    const YamlNode& n = at(index, path);
    if (is_plain(n)) {
        if (const auto value = boolean_value(n.value)) return *value;
    }
    wrong_type(index, path, "true or false");
}

std::string SpecReader::text(std::uint32_t index, const std::string& path) {
    const YamlNode& n = at(index, path);
    if (n.kind != Kind::scalar) wrong_type(index, path, "a string");
    return n.value;
}

std::vector<std::uint32_t> SpecReader::list(std::uint32_t index, const std::string& path, const std::string& of) {
    const YamlNode& n = at(index, path);
    if (n.kind != Kind::sequence) wrong_type(index, path, "a list of " + of);
    return n.items;
}

template <std::size_t N>
std::array<double, N> SpecReader::numbers(std::uint32_t index, const std::string& path, const char* what) {
    const YamlNode& n = at(index, path);
    if (n.kind != Kind::sequence) wrong_type(index, path, what);
    if (n.items.size() != N) {
        fail(path, std::string("expected ") + what + " (" + std::to_string(N) + " numbers), found a list of " +
                       std::to_string(n.items.size()));
    }
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = number(n.items[i], item_path(path, i));
    return out;
}

std::vector<double> SpecReader::number_list(std::uint32_t index, const std::string& path) {
    std::vector<double> out;
    const auto items = list(index, path, "numbers");
    out.reserve(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) out.push_back(number(items[i], item_path(path, i)));
    return out;
}

Parameterization SpecReader::parameterization(std::uint32_t index, const std::string& path) {
    const YamlNode& n = at(index, path);
    if (n.kind == Kind::scalar) {
        if (n.value == "uniform") return Parameterization::uniform;
        if (n.value == "chord") return Parameterization::chord;
        if (n.value == "centripetal") return Parameterization::centripetal;
    }
    wrong_type(index, path, "one of uniform, chord, centripetal");
}

std::optional<std::uint32_t> SpecReader::exactly_one(const Mapping& m, std::initializer_list<const char*> forms,
                                                     bool required) {
    std::optional<std::uint32_t> found;
    std::string found_name;
    std::string names;
    for (const char* form : forms) {
        names += (names.empty() ? "'" : ", '") + std::string(form) + "'";
        if (auto v = m.get(form)) {
            if (found) {
                fail(child_path(m.path, form),
                     "'" + found_name + "' and '" + form + "' are alternatives: give only one");
            }
            found = v;
            found_name = form;
        }
    }
    if (!found && required) fail(m.path, "expected one of " + names);
    return found;
}

void SpecReader::bspline_common(const Mapping& m, int& degree, std::vector<double>& knots) {
    if (auto v = m.get("degree")) degree = integer(*v, child_path(m.path, "degree"), -1000, 1000);
    if (auto v = m.get("knots")) knots = number_list(*v, child_path(m.path, "knots"));
}

PathSpec SpecReader::path(std::uint32_t index) {
    const Mapping m = mapping(index, "path", {"bspline", "through", "parameterization", "closed"});
    PathSpec spec;
    exactly_one(m, {"bspline", "through"}, true);
    if (auto b = m.get("bspline")) {
        spec.form = PathSpec::Form::bspline;
        for (const char* key : {"parameterization", "closed"}) {
            if (m.has(key)) {
                fail(child_path("path", key), std::string("'") + key + "' belongs to 'path.through'" +
                                                  (std::string(key) == "closed" ? "; for a closed B-spline write it under 'path.bspline'" : ""));
            }
        }
        const Mapping bm = mapping(*b, "path.bspline", {"degree", "points", "knots", "closed"});
        bspline_common(bm, spec.degree, spec.knots);
        if (auto c = bm.get("closed")) spec.closed = boolean(*c, "path.bspline.closed");
        const auto points = bm.get("points");
        if (!points) fail("path.bspline", "missing key 'points' (the control points)");
        const auto items = list(*points, "path.bspline.points", "points [x, y, z]");
        for (std::size_t i = 0; i < items.size(); ++i) spec.points.push_back(vec3(items[i], item_path("path.bspline.points", i)));
    } else {
        spec.form = PathSpec::Form::through;
        const auto items = list(*m.get("through"), "path.through", "points [x, y, z]");
        for (std::size_t i = 0; i < items.size(); ++i) spec.points.push_back(vec3(items[i], item_path("path.through", i)));
        if (auto p = m.get("parameterization")) spec.parameterization = parameterization(*p, "path.parameterization");
        if (auto c = m.get("closed")) spec.closed = boolean(*c, "path.closed");
    }
    return spec;
}

TimingSpec SpecReader::timing(std::uint32_t index) {
    const Mapping m = mapping(index, "timing", {"bspline", "through", "constant_speed", "ease_in_out", "fastest",
                                                "distance", "start_speed", "end_speed", "repeat"});
    TimingSpec spec;
    exactly_one(m, {"bspline", "through", "constant_speed", "ease_in_out", "fastest"}, true);
    if (auto r = m.get("repeat")) spec.repeat = integer(*r, "timing.repeat", 1, 1000000000);
    const bool whole_path = m.has("constant_speed") || m.has("ease_in_out") || m.has("fastest");
    if (auto d = m.get("distance")) {
        if (m.has("fastest")) fail("timing.distance", "'distance' is not allowed with fastest: it always covers the whole path");
        if (whole_path) fail("timing.distance", "'distance' is not allowed with constant_speed or ease_in_out: they always cover the whole path");
        const YamlNode& n = at(*d, "timing.distance");
        if (n.kind == Kind::scalar && n.value == "fraction") {
            spec.distance_fraction = true;
        } else if (!(n.kind == Kind::scalar && n.value == "length")) {
            wrong_type(*d, "timing.distance", "length or fraction");
        }
    }
    for (const char* key : {"start_speed", "end_speed"}) {
        if (auto v = m.get(key)) {
            if (!m.has("through")) fail(child_path("timing", key), std::string("'") + key + "' is only allowed with 'timing.through'");
            (std::string(key) == "start_speed" ? spec.start_speed : spec.end_speed) = number(*v, child_path("timing", key));
        }
    }
    if (auto b = m.get("bspline")) {
        spec.form = TimingSpec::Form::bspline;
        const Mapping bm = mapping(*b, "timing.bspline", {"degree", "points", "knots"});
        bspline_common(bm, spec.degree, spec.knots);
        const auto points = bm.get("points");
        if (!points) fail("timing.bspline", "missing key 'points' (the (t, s) control points)");
        const auto items = list(*points, "timing.bspline.points", "(t, s) points");
        for (std::size_t i = 0; i < items.size(); ++i) {
            spec.points.push_back(numbers<2>(items[i], item_path("timing.bspline.points", i), "a (t, s) point [t, s]"));
        }
    } else if (auto t = m.get("through")) {
        spec.form = TimingSpec::Form::through;
        const auto items = list(*t, "timing.through", "(t, s) keys");
        for (std::size_t i = 0; i < items.size(); ++i) {
            spec.points.push_back(numbers<2>(items[i], item_path("timing.through", i), "a (t, s) key [t, s]"));
        }
    } else if (auto f = m.get("fastest")) {
        spec.form = TimingSpec::Form::fastest;
        spec.fastest = fastest(*f);
    } else {
        const bool constant = m.has("constant_speed");
        const std::string key = constant ? "timing.constant_speed" : "timing.ease_in_out";
        spec.form = constant ? TimingSpec::Form::constant_speed : TimingSpec::Form::ease_in_out;
        const Mapping fm = mapping(*m.get(constant ? "constant_speed" : "ease_in_out"), key, {"start", "duration"});
        if (auto s = fm.get("start")) spec.start = number(*s, key + ".start");
        const auto duration = fm.get("duration");
        if (!duration) fail(key, "missing key 'duration' (the time the motion takes, > 0)");
        spec.duration = number(*duration, key + ".duration");
    }
    return spec;
}

FastestSpec SpecReader::fastest(std::uint32_t index) {
    const std::string key = "timing.fastest";
    const Mapping m = mapping(index, key, {"start", "max_speed", "max_acceleration", "max_jerk", "axis_speed",
                                           "axis_acceleration", "max_angular_speed", "max_angular_acceleration",
                                           "start_speed", "end_speed"});
    FastestSpec spec;
    const auto value = [&](const char* name) -> std::optional<double> {
        if (auto v = m.get(name)) return number(*v, child_path(key, name));
        return std::nullopt;
    };
    const auto axes = [&](const char* name) -> std::optional<std::array<double, 3>> {
        if (auto v = m.get(name)) return numbers<3>(*v, child_path(key, name), "one limit per world axis [x, y, z]");
        return std::nullopt;
    };
    spec.start = value("start").value_or(0);
    spec.max_speed = value("max_speed");
    spec.max_acceleration = value("max_acceleration");
    spec.max_jerk = value("max_jerk");
    spec.axis_speed = axes("axis_speed");
    spec.axis_acceleration = axes("axis_acceleration");
    spec.max_angular_speed = value("max_angular_speed");
    spec.max_angular_acceleration = value("max_angular_acceleration");
    spec.start_speed = value("start_speed").value_or(0);
    spec.end_speed = value("end_speed").value_or(0);
    return spec;
}

OrientationSpec SpecReader::orientation(const Mapping& m) {
    OrientationSpec o;
    if (auto q = m.get("q")) {
        if (m.has("axis") || m.has("angle_deg")) {
            fail(child_path(m.path, m.has("axis") ? "axis" : "angle_deg"), "give either 'q' or 'axis' + 'angle_deg', not both");
        }
        o.q = quat(*q, child_path(m.path, "q"));
    } else if (m.has("axis") || m.has("angle_deg")) {
        const auto axis = m.get("axis");
        const auto angle = m.get("angle_deg");
        if (!axis) fail(m.path, "missing key 'axis' (angle_deg needs an axis)");
        if (!angle) fail(m.path, "missing key 'angle_deg' (axis needs an angle in degrees)");
        o.axis = vec3(*axis, child_path(m.path, "axis"));
        o.angle_deg = number(*angle, child_path(m.path, "angle_deg"));
    }
    return o;
}

std::vector<KeySpec> SpecReader::keys(std::uint32_t index) {
    std::vector<KeySpec> out;
    const auto items = list(index, "keys", "keys {t: T, p: [x, y, z]}");
    for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string path = item_path("keys", i);
        const Mapping m = mapping(items[i], path, {"t", "p", "q", "axis", "angle_deg"});
        KeySpec key;
        const auto t = m.get("t");
        if (!t) fail(path, "missing key 't' (the key time)");
        const auto p = m.get("p");
        if (!p) fail(path, "missing key 'p' (the key position)");
        key.t = number(*t, path + ".t");
        key.p = vec3(*p, path + ".p");
        if (m.has("q") || m.has("axis") || m.has("angle_deg")) key.orientation = orientation(m);
        out.push_back(std::move(key));
    }
    return out;
}

RotationSpec SpecReader::rotation(std::uint32_t index) {
    const Mapping m = mapping(index, "rotation", {"fixed", "through", "follow_path", "look_at", "start_angular_velocity",
                                                  "end_angular_velocity"});
    RotationSpec spec;
    exactly_one(m, {"fixed", "through", "follow_path", "look_at"}, true);
    for (const char* key : {"start_angular_velocity", "end_angular_velocity"}) {
        if (auto v = m.get(key)) {
            if (!m.has("through")) fail(child_path("rotation", key), std::string("'") + key + "' is only allowed with 'rotation.through'");
            (std::string(key) == "start_angular_velocity" ? spec.start_angular_velocity : spec.end_angular_velocity) =
                vec3(*v, child_path("rotation", key));
        }
    }
    if (auto f = m.get("fixed")) {
        spec.form = RotationSpec::Form::fixed;
        spec.fixed = quat(*f, "rotation.fixed");
    } else if (auto t = m.get("through")) {
        spec.form = RotationSpec::Form::through;
        const auto items = list(*t, "rotation.through", "keys {t: T, q: [w, x, y, z]}");
        for (std::size_t i = 0; i < items.size(); ++i) {
            const std::string path = item_path("rotation.through", i);
            const Mapping km = mapping(items[i], path, {"t", "q", "axis", "angle_deg"});
            RotationKeySpec key;
            const auto time = km.get("t");
            if (!time) fail(path, "missing key 't' (the key time)");
            key.t = number(*time, path + ".t");
            key.orientation = orientation(km);
            if (!key.orientation.q && !key.orientation.axis) fail(path, "missing key 'q' (or 'axis' + 'angle_deg')");
            spec.keys.push_back(std::move(key));
        }
    } else if (auto l = m.get("look_at")) {
        spec.form = RotationSpec::Form::look_at;
        const Mapping lm = mapping(*l, "rotation.look_at", {"point", "body", "forward", "up", "body_up"});
        exactly_one(lm, {"point", "body"}, true);
        if (auto v = lm.get("point")) {
            spec.look_at_point = vec3(*v, "rotation.look_at.point");
            const Vec3& p = *spec.look_at_point;
            if (!(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) <= kLargestCoordinate)) {
                fail("rotation.look_at.point", "the point is farther than 1e150 length units from the origin, beyond what "
                                               "the aim's rates hold in a double (they square the distance to the "
                                               "target); choose larger units");
            }
        }
        if (auto v = lm.get("body")) {
            spec.look_at_body = text(*v, "rotation.look_at.body");
            if (spec.look_at_body.empty()) fail("rotation.look_at.body", "expected the name of a body, found an empty name");
        }
        if (auto v = lm.get("forward")) spec.forward = vec3(*v, "rotation.look_at.forward");
        if (auto v = lm.get("up")) spec.up = vec3(*v, "rotation.look_at.up");
        if (auto v = lm.get("body_up")) spec.body_up = vec3(*v, "rotation.look_at.body_up");
    } else {
        spec.form = RotationSpec::Form::follow_path;
        const std::uint32_t follow = *m.get("follow_path");
        if (at(follow, "rotation.follow_path").kind != Kind::null) {
            const Mapping fm = mapping(follow, "rotation.follow_path", {"forward", "up"});
            if (auto v = fm.get("forward")) spec.forward = vec3(*v, "rotation.follow_path.forward");
            if (auto v = fm.get("up")) spec.up = vec3(*v, "rotation.follow_path.up");
        }
    }
    return spec;
}

// `units: {length: U}`; time is always in seconds, so length is the only key.
LengthUnit SpecReader::units(std::uint32_t index) {
    const YamlNode& n = at(index, "units");
    for (std::size_t i = 0; n.kind == Kind::mapping && i + 1 < n.items.size(); i += 2) {
        const YamlNode& key = node(n.items[i]);
        if (key.kind == Kind::scalar && key.value == "time") {
            throw SpecError(Diagnostic{Severity::error, source_.file, tree_.nodes[n.items[i]].where, source_.full_path("units"),
                                       "time is always in seconds: 'units' takes only 'length'"});
        }
    }
    const Mapping m = mapping(index, "units", {"length"});
    const auto length = m.get("length");
    if (!length) return LengthUnit::m;
    const YamlNode& value = at(*length, "units.length");
    if (value.kind == Kind::scalar) {  // quoted or not, as the other names (parameterization)
        if (const auto unit = find_length_unit(value.value)) return *unit;
    }
    wrong_type(*length, "units.length", "a length unit: " + length_unit_names(", ", " or "));
}

SceneSpec SpecReader::read() {
    SceneSpec scene;
    const Mapping top = mapping(tree_.root, "", {"scriptmotion", "name", "units", "path", "timing", "keys", "rotation",
                                                 "parameterization", "start_speed", "end_speed", "bodies"});
    const auto version = top.get("scriptmotion");
    const std::string format_version = std::to_string(kSpecFormatVersion);
    if (!version) fail("", "missing key 'scriptmotion' (the format version: write 'scriptmotion: " + format_version + "' first)");
    {
        const YamlNode& n = at(*version, "scriptmotion");
        if (!(is_plain(n) && classify_number(n.value) == NumberKind::integer && n.tag != "!!float" &&
              number(*version, "scriptmotion") == kSpecFormatVersion)) {
            fail("scriptmotion", "expected the format version, the integer " + format_version + ", found " + describe(n));
        }
    }
    if (auto n = top.get("name")) scene.name = text(*n, "name");
    if (auto u = top.get("units")) scene.length_unit = units(*u);
    if (auto b = top.get("bodies")) {
        for (const char* key : {"path", "timing", "keys", "rotation", "parameterization", "start_speed", "end_speed"}) {
            if (top.has(key)) {
                fail(key, std::string("'") + key + "' and 'bodies' are alternative forms: in a scene each body carries "
                                                   "its own motion (write it under bodies.NAME)");
            }
        }
        scene.scene = true;
        scene.bodies = bodies(*b, scene);
        return scene;
    }
    BodySpec body;
    body.name = scene.name;
    body.motion = read_motion(top);
    body.motion.name = scene.name;
    body.motion.length_unit = scene.length_unit;
    scene.bodies.push_back(std::move(body));
    return scene;
}

// A body's name: it is a column value in eval's outputs and a glTF node's name.
bool valid_body_name(const std::string& name) {
    if (name.empty() || name.size() > 64) return false;
    return std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
    });
}

std::vector<BodySpec> SpecReader::bodies(std::uint32_t index, const SceneSpec& scene) {
    const YamlNode& n = at(index, "bodies");
    if (n.kind != Kind::mapping) wrong_type(index, "bodies", "a mapping of body names to bodies");
    if (n.items.empty()) fail("bodies", "expected at least one body");
    std::vector<BodySpec> out;
    for (std::size_t i = 0; i + 1 < n.items.size(); i += 2) {
        const YamlNode& key = node(n.items[i]);
        const SourceLocation key_where = tree_.nodes[n.items[i]].where;
        auto fail_at_key = [&](const std::string& message) {
            throw SpecError(Diagnostic{Severity::error, source_.file, key_where, "bodies", message});
        };
        if (key.kind != Kind::scalar) fail_at_key("expected a body name, found " + describe(key));
        const std::string& name = key.value;
        if (!valid_body_name(name)) {
            fail_at_key("the body name " + quote_text(name) + " is not a valid name: use 1 to 64 letters, digits, "
                        "'_', '-' or '.' (it is a column value in eval's outputs)");
        }
        for (const BodySpec& b : out) {
            if (b.name == name) {
                fail_at_key("duplicate body " + quote_text(name) + " (first given at line " +
                            std::to_string(source_.find("bodies." + name).line) + ")");
            }
        }
        const std::string path = "bodies." + name;
        BodySpec body;
        body.name = name;
        SourceMap body_source;
        body_source.file = source_.file;
        body_source.prefix = path;
        body_source.overrides = source_.overrides;
        SpecReader reader(tree_, body_source);
        const std::uint32_t value = n.items[i + 1];
        if (auto parent = reader.parent(value)) body.parent = *parent;
        body.motion = reader.read_motion(reader.mapping(value, "", {"parent", "path", "timing", "keys", "rotation",
                                                                     "parameterization", "start_speed", "end_speed"}));
        body.motion.name = name;
        body.motion.length_unit = scene.length_unit;
        body.motion.source = std::move(body_source);
        source_.locations[path] = tree_.nodes[value].where;
        for (const auto& [key_path, where] : body.motion.source.locations) {
            if (key_path == path + ".parent") source_.locations[key_path] = where;
        }
        out.push_back(std::move(body));
    }
    return out;
}

// bodies.NAME.parent: a body's name (checked against the scene by build_scene).
std::optional<std::string> SpecReader::parent(std::uint32_t index) {
    const YamlNode& n = node(index);
    if (n.kind != Kind::mapping) return std::nullopt;  // mapping() says what is wrong
    for (std::size_t i = 0; i + 1 < n.items.size(); i += 2) {
        const YamlNode& key = node(n.items[i]);
        if (key.kind == Kind::scalar && key.value == "parent") {
            std::string name = text(n.items[i + 1], "parent");
            if (name.empty()) fail("parent", "expected the name of a body, found an empty name");
            return name;
        }
    }
    return std::nullopt;
}

// The motion of one body: path + timing or keys, and rotation, from the mapping `top`.
Spec SpecReader::read_motion(const Mapping& top) {
    Spec spec;
    const bool has_keys = top.has("keys");
    if (has_keys && (top.has("path") || top.has("timing"))) {
        fail(top.has("path") ? "path" : "timing", "'keys' and 'path' + 'timing' are alternative forms: give only one");
    }
    if (has_keys) {
        spec.keys = keys(*top.get("keys"));
        if (auto p = top.get("parameterization")) spec.keys_parameterization = parameterization(*p, "parameterization");
        if (auto v = top.get("start_speed")) spec.keys_start_speed = number(*v, "start_speed");
        if (auto v = top.get("end_speed")) spec.keys_end_speed = number(*v, "end_speed");
    } else {
        for (const char* key : {"parameterization", "start_speed", "end_speed"}) {
            if (top.has(key)) fail(key, std::string("'") + key + "' is an option of the 'keys' form (for 'path' + 'timing', put it under path or timing)");
        }
        if (!top.has("path") && !top.has("timing")) fail("", "expected the motion: 'path' + 'timing', or 'keys'");
        if (!top.has("timing")) fail("", "missing key 'timing' (the path needs a timing: how far along it the body is at each time)");
        if (!top.has("path")) fail("", "missing key 'path' (the timing needs a path to move along)");
        spec.path = path(*top.get("path"));
        spec.timing = timing(*top.get("timing"));
    }
    if (auto r = top.get("rotation")) spec.rotation = rotation(*r);
    return spec;
}

}  // namespace

SceneSpec parse_scene(const std::string& yaml_text, const std::string& file_name, const SpecOverrides& overrides) {
    YamlTree tree = parse_yaml(yaml_text, file_name);
    apply_overrides(tree, overrides);
    SourceMap source;
    source.file = file_name;
    source.overrides = overrides;
    SceneSpec scene = SpecReader(tree, source).read();
    if (scene.scene) {
        scene.source = std::move(source);
    } else {
        scene.source.file = file_name;
        scene.source.overrides = overrides;
        scene.bodies.front().motion.source = std::move(source);
    }
    return scene;
}

Spec parse_spec(const std::string& yaml_text, const std::string& file_name, const SpecOverrides& overrides) {
    SceneSpec scene = parse_scene(yaml_text, file_name, overrides);
    if (scene.scene) {
        const std::size_t n = scene.bodies.size();
        scene.source.fail("bodies", "this spec is a scene of " + std::to_string(n) + (n == 1 ? " body" : " bodies") +
                                        ": read it as a scene (load_scene, build_scene)");
    }
    return std::move(scene.bodies.front().motion);
}

namespace {

// The whole of `in`, in blocks, stopping one byte past the limit: an oversized file is refused
// without reading it all, and memory grows with the file, not with the limit.
std::string read_all(std::istream& in, const std::string& name) {
    std::string text;
    char block[1 << 16];
    while (text.size() <= kMaxSpecBytes && in.read(block, sizeof block).gcount() > 0) {
        text.append(block, static_cast<std::size_t>(in.gcount()));
    }
    if (in.bad()) throw InputError(name + ": cannot read: " + std::strerror(errno));
    return text;
}

}  // namespace

Spec read_spec(std::istream& in, const std::string& name, const SpecOverrides& overrides) {
    return parse_spec(read_all(in, name), name, overrides);
}

SceneSpec read_scene(std::istream& in, const std::string& name, const SpecOverrides& overrides) {
    return parse_scene(read_all(in, name), name, overrides);
}

namespace {

// The file at path, opened for reading: a file only, not a folder.
std::ifstream open_spec_file(const std::string& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) throw InputError(path + ": cannot open: " + std::strerror(errno));
    if (S_ISDIR(info.st_mode)) throw InputError(path + ": cannot read: is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open: " + std::strerror(errno));
    return in;
}

}  // namespace

Spec load_spec(const std::string& path, const SpecOverrides& overrides) {
    std::ifstream in = open_spec_file(path);
    return read_spec(in, path, overrides);
}

SceneSpec load_scene(const std::string& path, const SpecOverrides& overrides) {
    std::ifstream in = open_spec_file(path);
    return read_scene(in, path, overrides);
}

}  // namespace scriptmotion
