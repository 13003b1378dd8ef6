#pragma once
// One key of a USD body prim (output/usd.hpp) from a state, shared by the stage builder and
// the writer of one body's states.

#include <scriptmotion/base/units.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/output/usd.hpp>

namespace scriptmotion::usd {

/// Appends the key of `state` (in the frame of the prim's xform) at time t [s] to `body`:
/// time code t * time_codes_per_second (the nearest integer when within 1e-9 of it), lengths converted by to_stage, the quaternion's sign
/// the one nearest the previous key's (USD's slerp takes the short way), omega in degrees.
/// Throws ArgumentError when a velocity component exceeds float32 (the schema's type).
void append_key(UsdBody& body, double time_codes_per_second, const LengthConversion& to_stage, double t,
                const State& state);

/// Stage metadata common to every stage: doc, metersPerUnit of `unit`, up axis, timeCodesPerSecond
/// (checked positive and finite); start and end time codes from the bodies' keys.
UsdStage stage_metadata(LengthUnit unit, bool z_up, double time_codes_per_second);
void set_time_range(UsdStage& stage);

}  // namespace scriptmotion::usd
