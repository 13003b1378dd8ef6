#include <scriptmotion/summary/summary_json.hpp>

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/scene/scene.hpp>

#include "base/json_string.hpp"

#include <stdexcept>

namespace scriptmotion {
namespace {

std::string point(const Vec3& p) {
    return "[" + number_text(p.x) + "," + number_text(p.y) + "," + number_text(p.z) + "]";
}

std::string extreme(const Extreme& e) {
    return "{\"value\":" + number_text(e.value) + ",\"t\":" + number_text(e.time) + ",\"position\":" + point(e.position) +
           "}";
}

// The fields after the name, each led by a comma.
std::string summary_fields(const MotionSummary& s) {
    return ",\"t0\":" + number_text(s.start_time) + ",\"t1\":" + number_text(s.end_time) + ",\"length_unit\":\"" +
           std::string(length_unit_name(s.length_unit)) + "\",\"path_length\":" + number_text(s.path_length) +
           ",\"path_spans\":" + std::to_string(s.path_spans) + ",\"timing_spans\":" + std::to_string(s.timing_spans) +
           ",\"repeat\":" + std::to_string(s.repeat) + ",\"min_speed\":" + extreme(s.min_speed) +
           ",\"max_speed\":" + extreme(s.max_speed) + ",\"max_acceleration\":" + extreme(s.max_acceleration) +
           ",\"max_angular_speed\":" + extreme(s.max_angular_speed) +
           ",\"max_angular_acceleration\":" + extreme(s.max_angular_acceleration) +
           ",\"max_curvature\":" + extreme(s.max_curvature) +
           (s.timing ? ",\"limits\":" + timing_report_json(*s.timing) : std::string()) + "}";
}

}  // namespace

std::string summary_json(const std::string& name, const MotionSummary& s) {
    return "{\"name\":" + json_string(name) + summary_fields(s);
}

std::string summary_json(const Scene& scene, std::span<const MotionSummary> bodies) {
    if (bodies.size() != scene.size()) {
        throw std::invalid_argument("summary_json: " + std::to_string(scene.size()) + " bodies but " +
                                    std::to_string(bodies.size()) + " summaries");
    }
    if (!scene.has_bodies()) return summary_json(scene.name(), bodies.front());  // one body's
    std::string out = "{\"scriptmotion\":1,\"name\":" + json_string(scene.name()) +
                      ",\"t0\":" + number_text(scene.start_time()) + ",\"t1\":" + number_text(scene.end_time()) +
                      ",\"length_unit\":\"" + std::string(length_unit_name(scene.length_unit())) + "\",\"bodies\":[";
    for (std::size_t i = 0; i < scene.size(); ++i) {
        const SceneBody& body = scene.body(i);
        out += i ? ",{\"name\":" : "{\"name\":";
        out += json_string(body.name) + ",\"parent\":" + (body.parent ? json_string(scene.body(*body.parent).name) : "null");
        out += ",\"look_at\":";
        if (!body.aim) {
            out += "null";
        } else if (body.aim->body) {
            out += "{\"body\":" + json_string(scene.body(*body.aim->body).name) + "}";
        } else {
            out += "{\"point\":" + point(body.aim->point) + "}";
        }
        out += summary_fields(bodies[i]);
    }
    return out + "]}";
}

}  // namespace scriptmotion
