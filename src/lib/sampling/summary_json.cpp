#include <scriptmotion/sampling/summary_json.hpp>

#include <scriptmotion/base/number_format.hpp>

#include "base/json_string.hpp"

namespace scriptmotion {
namespace {

std::string extreme(const Extreme& e) {
    return "{\"value\":" + number_text(e.value) + ",\"t\":" + number_text(e.time) + ",\"position\":[" +
           number_text(e.position.x) + "," + number_text(e.position.y) + "," + number_text(e.position.z) + "]}";
}

}  // namespace

std::string summary_json(const std::string& name, const MotionSummary& s) {
    return "{\"name\":" + json_string(name) + ",\"t0\":" + number_text(s.start_time) +
           ",\"t1\":" + number_text(s.end_time) + ",\"length_unit\":\"" + std::string(length_unit_name(s.length_unit)) +
           "\",\"path_length\":" + number_text(s.path_length) +
           ",\"path_spans\":" + std::to_string(s.path_spans) + ",\"timing_spans\":" + std::to_string(s.timing_spans) +
           ",\"repeat\":" + std::to_string(s.repeat) + ",\"min_speed\":" + extreme(s.min_speed) +
           ",\"max_speed\":" + extreme(s.max_speed) + ",\"max_acceleration\":" + extreme(s.max_acceleration) +
           ",\"max_angular_speed\":" + extreme(s.max_angular_speed) +
           ",\"max_angular_acceleration\":" + extreme(s.max_angular_acceleration) +
           ",\"max_curvature\":" + extreme(s.max_curvature) + "}";
}

}  // namespace scriptmotion
