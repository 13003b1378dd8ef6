// The .usda text of a stage (output/usd.hpp), laid out as Sdf exports a layer: metadata and
// properties in alphabetical order, four spaces of indentation a level, a blank line before
// each child prim, so that a round trip through Sdf changes no line (tests/python/test_usd.py).

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/output/usd.hpp>

#include <charconv>
#include <ostream>
#include <string>

namespace scriptmotion {
namespace {

class UsdaText {
public:
    explicit UsdaText(std::ostream& out) : out_(out) {}

    void number(double v) {
        char buffer[kMaxNumberChars];
        out_.write(buffer, write_number(buffer, v) - buffer);
    }
    // A float32 (vector3f), in the shortest text that reads back to the same float.
    void single(double v) {
        const float f = static_cast<float>(v);
        if (f == 0) {
            out_ << '0';
            return;
        }
        char buffer[kMaxNumberChars];
        out_.write(buffer, std::to_chars(buffer, buffer + kMaxNumberChars, f).ptr - buffer);
    }
    void vec(const Vec3& v, bool single_precision) {
        out_ << '(';
        for (int i = 0; i < 3; ++i) {
            if (i) out_ << ", ";
            const double c = i == 0 ? v.x : i == 1 ? v.y : v.z;
            single_precision ? single(c) : number(c);
        }
        out_ << ')';
    }
    void quat(const Quat& q) {  // USD's (real, i, j, k) is our (w, x, y, z)
        out_ << '(';
        number(q.w), out_ << ", ", number(q.x), out_ << ", ", number(q.y), out_ << ", ", number(q.z);
        out_ << ')';
    }
    void indent(int level) {
        for (int i = 0; i < level; ++i) out_ << "    ";
    }
    template <class Value, class Write>
    void samples(int level, const char* declaration, const UsdBody& body, const std::vector<Value>& values, Write write) {
        indent(level), out_ << declaration << ".timeSamples = {\n";
        for (std::size_t k = 0; k < values.size(); ++k) {
            indent(level + 1), number(body.time_codes[k]), out_ << ": ";
            write(values[k]);
            out_ << ",\n";
        }
        indent(level), out_ << "}\n";
    }

    void cube(int level, const std::string& name, double size) {
        const double h = static_cast<float>(size / 2);
        out_ << '\n';
        indent(level), out_ << "def Cube \"" << name << "\"\n";
        indent(level), out_ << "{\n";
        indent(level + 1), out_ << "float3[] extent = [";
        vec({-h, -h, -h}, true), out_ << ", ", vec({h, h, h}, true), out_ << "]\n";
        indent(level + 1), out_ << "double size = ", number(size), out_ << '\n';
        indent(level + 1), out_ << "float3 xformOp:scale = (1, 0.5, 0.25)\n";
        indent(level + 1), out_ << "uniform token[] xformOpOrder = [\"xformOp:scale\"]\n";
        indent(level), out_ << "}\n";
    }

    // Sdf writes a blank line before a child prim unless it opens its parent's braces.
    void body(const UsdStage& stage, std::size_t b, int level, bool blank_line) {
        const UsdBody& body = stage.bodies[b];
        if (blank_line) out_ << '\n';
        indent(level), out_ << "def Xform \"" << body.prim << "\" (\n";
        indent(level + 1), out_ << "prepend apiSchemas = [\"PhysicsRigidBodyAPI\"]\n";
        indent(level), out_ << ")\n";
        indent(level), out_ << "{\n";
        const int in = level + 1;
        samples(in, "vector3f physics:angularVelocity", body, body.angular_velocity, [&](const Vec3& v) { vec(v, true); });
        indent(in), out_ << "bool physics:kinematicEnabled = 1\n";
        samples(in, "vector3f physics:velocity", body, body.velocity, [&](const Vec3& v) { vec(v, true); });
        samples(in, "quatd xformOp:orient", body, body.orient, [&](const Quat& q) { quat(q); });
        samples(in, "double3 xformOp:translate", body, body.translate, [&](const Vec3& v) { vec(v, false); });
        indent(in), out_ << "uniform token[] xformOpOrder = [\"xformOp:translate\", \"xformOp:orient\"]\n";
        if (stage.cube_size > 0) cube(in, body.cube, stage.cube_size);
        for (std::size_t c = b + 1; c < stage.bodies.size(); ++c)
            if (stage.bodies[c].parent == b) this->body(stage, c, in, true);
        indent(level), out_ << "}\n";
    }

private:
    std::ostream& out_;
};

}  // namespace

void write_usda(std::ostream& out, const UsdStage& stage) {
    UsdaText text(out);
    out << "#usda 1.0\n(\n";
    out << "    defaultPrim = \"" << stage.root << "\"\n";
    out << "    doc = \"" << stage.doc << "\"\n";
    out << "    endTimeCode = ", text.number(stage.end_time_code), out << '\n';
    out << "    framesPerSecond = ", text.number(stage.time_codes_per_second), out << '\n';
    out << "    metersPerUnit = ", text.number(stage.meters_per_unit), out << '\n';
    out << "    startTimeCode = ", text.number(stage.start_time_code), out << '\n';
    out << "    timeCodesPerSecond = ", text.number(stage.time_codes_per_second), out << '\n';
    out << "    upAxis = \"" << (stage.z_up ? 'Z' : 'Y') << "\"\n";
    out << ")\n\n";
    out << "def Xform \"" << stage.root << "\"\n{\n";
    bool first = true;
    for (std::size_t b = 0; b < stage.bodies.size(); ++b) {
        if (stage.bodies[b].parent) continue;
        text.body(stage, b, 1, !first);
        first = false;
    }
    out << "}\n\n";
    out.flush();
}

}  // namespace scriptmotion
