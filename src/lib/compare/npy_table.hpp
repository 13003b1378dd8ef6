#pragma once
// eval's .npy output read back (numpy.lib.format, version 1.0 to 3.0): a one-dimensional
// structured array whose fields are columns, each '<f8', and for a scene a field 'body', '<Un'.

#include <scriptmotion/output/columns.hpp>

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace scriptmotion {

/// Whether `bytes` start with the .npy magic string.
bool is_npy(std::string_view bytes);

/// The columns of an .npy file and its values, row after row.
struct NpyColumns {
    std::vector<Column> columns;
    std::vector<double> values;
    bool body_column = false;
    std::vector<std::string> bodies;  ///< each row's body, with body_column
};

/// What is wrong with an .npy file that is not one of eval's (what() says it).
class NpyFormatError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Reads an .npy file; throws NpyFormatError for anything but one-dimensional '<f8' columns
/// (and one ASCII '<Un' body field).
NpyColumns read_npy(std::string_view bytes);

}  // namespace scriptmotion
