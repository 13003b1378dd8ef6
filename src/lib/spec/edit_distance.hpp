#pragma once
// "Did you mean" for unknown names (after ninja's src/edit_distance.cc).

#include <optional>
#include <string>
#include <vector>

namespace scriptmotion {

/// Levenshtein distance between a and b.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The candidate closest to name, if it is close enough to be a likely typo.
std::optional<std::string> closest_name(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace scriptmotion
