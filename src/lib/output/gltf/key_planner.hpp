#pragma once
// Choosing glTF keys (the public half is gltf_keys_within in output/gltf.hpp): the chain of keys
// a viewer interpolates, at given times or bisected until the viewer's curve stays within a
// tolerance of the motion, each key evaluated once.

#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/output/gltf.hpp>

#include <cstddef>
#include <vector>

namespace scriptmotion::gltf {

/// The keys at `key_times`: float32 times, increasing, that are motion times less time_offset.
GltfKeys keys_at(const Motion& motion, const std::vector<double>& key_times, double time_offset,
                 GltfInterpolation interpolation);

/// Motion::breakpoints(t0, t1, max_count), each one a key: throws ArgumentError past
/// max_count (naming --max-samples).
std::vector<double> breakpoints(const Motion& motion, double t0, double t1, std::size_t max_count);

}  // namespace scriptmotion::gltf
