#pragma once
// The whole public API of scriptmotion: load a spec, build its motion, sample Y(t).
//
//   const scriptmotion::Motion motion = scriptmotion::build_motion(scriptmotion::load_spec("tray.yaml"));
//   scriptmotion::SampleHint hint;                  // warm start for in-order sampling
//   const scriptmotion::State y = motion.at(t, hint);  // position, velocity, ..., never throws

#include <scriptmotion/error.hpp>
#include <scriptmotion/motion.hpp>
#include <scriptmotion/plot.hpp>
#include <scriptmotion/sampling.hpp>
#include <scriptmotion/spec.hpp>
#include <scriptmotion/summary.hpp>
#include <scriptmotion/version.hpp>
#include <scriptmotion/writers.hpp>
