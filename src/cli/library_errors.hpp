#pragma once
// Where the CLI turns what the commands throw into a message and an exit status (scriptmotion(1)
// EXIT STATUS), and
// names the library's parameters as its own flags.

#include <iosfwd>
#include <string>
#include <string_view>

namespace scriptmotion::cli {

/// The flag of a library parameter: "from" -> "--from", "scale_velocity" -> "--scale-v"; a
/// name the table does not have, as given (a co-process line passes "FILE:LINE:COL: t").
std::string flag_of(std::string_view parameter);

/// Call from a catch handler: prints the message of the exception being handled to err and
/// returns its exit status, 2 for bad input (usage, a spec, a library argument, an eval output
/// that cannot be read or compared) and 3 for a file that cannot be read or written. Anything
/// else is thrown on.
int report_failure(std::ostream& err);

}  // namespace scriptmotion::cli
