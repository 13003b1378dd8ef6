#pragma once
// A motion's summary, or a scene's, as one JSON object (what `scriptmotion info --json` prints).

#include <scriptmotion/summary/summary.hpp>

#include <span>
#include <string>

namespace scriptmotion {

class Scene;

/// {"name":..,"t0":..,"t1":..,"length_unit":"m","path_length":..,"path_spans":..,"timing_spans":..,"repeat":..,
/// "min_speed":E,"max_speed":E,"max_acceleration":E,"max_angular_speed":E,
/// "max_angular_acceleration":E,"max_curvature":E} on one line, without a final newline, and,
/// for a fastest timing, "limits":timing_report_json(its report) after max_curvature; each E
/// is {"value":..,"t":..,"position":[x,y,z]}. The name is quoted as the JSON writers quote it;
/// numbers are shortest round trip (number_format.hpp).
std::string summary_json(const std::string& name, const MotionSummary& summary);

/// A scene's summary: for a single-body spec, summary_json(its name, bodies[0]); else
/// {"scriptmotion":1,"name":..,"t0":..,"t1":..,"length_unit":"m","bodies":[B,..]} on one line,
/// the bodies in the file's order; B is summary_json(body name, bodies[i]) with, after the name,
/// "parent":null|"NAME" and "look_at":null|{"body":"NAME"}|{"point":[x,y,z]}. Throws
/// std::invalid_argument unless bodies.size() == scene.size().
std::string summary_json(const Scene& scene, std::span<const MotionSummary> bodies);

}  // namespace scriptmotion
