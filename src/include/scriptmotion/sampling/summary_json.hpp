#pragma once
// A motion's summary as one JSON object (what `scriptmotion info --json` prints).

#include <scriptmotion/sampling/summary.hpp>

#include <string>

namespace scriptmotion {

/// {"name":..,"t0":..,"t1":..,"length_unit":"m","path_length":..,"path_spans":..,"timing_spans":..,"repeat":..,
/// "min_speed":E,"max_speed":E,"max_acceleration":E,"max_angular_speed":E,
/// "max_angular_acceleration":E,"max_curvature":E} on one line, without a final newline; each E
/// is {"value":..,"t":..,"position":[x,y,z]}. The name is quoted as the JSON writers quote it;
/// numbers are shortest round trip (number_format.hpp).
std::string summary_json(const std::string& name, const MotionSummary& summary);

}  // namespace scriptmotion
