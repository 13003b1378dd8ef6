#pragma once
// The whole public API of scriptmotion: load a spec, build its motion, sample Y(t).
//
//   const scriptmotion::Motion motion = scriptmotion::build_motion(scriptmotion::load_spec("tray.yaml"));
//   scriptmotion::SampleHint hint;                  // warm start for in-order sampling
//   const scriptmotion::State y = motion.at(t, hint);  // position, velocity, ..., never throws

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/compare/output_table.hpp>
#include <scriptmotion/motion/build_motion.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/output/columns.hpp>
#include <scriptmotion/output/gltf.hpp>
#include <scriptmotion/output/svg_plot.hpp>
#include <scriptmotion/output/writers.hpp>
#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/sampling/state_columns.hpp>
#include <scriptmotion/scene/scene_sampling.hpp>
#include <scriptmotion/summary/summary.hpp>
#include <scriptmotion/summary/summary_json.hpp>
#include <scriptmotion/scene/composition.hpp>
#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/spec/source_map.hpp>
#include <scriptmotion/spec/spec.hpp>
#include <scriptmotion/spec/spec_override.hpp>
#include <scriptmotion/version.hpp>
