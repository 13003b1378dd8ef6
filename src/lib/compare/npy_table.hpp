#pragma once
// eval's .npy output read back (numpy.lib.format, version 1.0 to 3.0): a one-dimensional
// structured array whose fields are columns, each '<f8'.

#include <scriptmotion/compare/output_table.hpp>

#include <string_view>

namespace scriptmotion {

/// Whether `text` starts with the .npy magic string.
bool is_npy(std::string_view text);

/// Reads the columns and rows of an .npy file into `table` (format npy); throws
/// OutputTableError, naming table.source, for anything else.
void parse_npy(std::string_view text, OutputTable& table);

}  // namespace scriptmotion
