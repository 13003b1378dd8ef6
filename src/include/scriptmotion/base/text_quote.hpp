#pragma once
// User text in messages (a bad --times line, a diff cell, an unknown key): escaped, so that it
// cannot garble a terminal or a log, and cut short, so that a 10 MB line does not become a
// 10 MB message. Every message that quotes text it was given goes through quote_text.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace scriptmotion {

/// How many characters of user text a message shows.
inline constexpr std::size_t kQuoteLimit = 80;

/// text with its backslashes, `quote` characters, control characters and bytes that are not
/// UTF-8 escaped: \\ \' \t \n \r, \xNN for other C0 controls (NUL is \x00), DEL and each byte
/// that is not part of valid UTF-8, \uNNNN for C1 controls and the invisible characters that
/// change line or direction (U+2028, U+202E, ...). Other UTF-8 text is kept as it is. Stops
/// before the escaped text would pass `limit` characters and then ends with "...".
/// quote = 0: no quote character is escaped.
std::string escape_text(std::string_view text, std::size_t limit = kQuoteLimit, char quote = '\'');

/// text escaped and between `quote` characters (none when quote = 0); when it had to be cut,
/// followed by its full length: 'abc...' (10485760 bytes).
std::string quote_text(std::string_view text, char quote = '\'', std::size_t limit = kQuoteLimit);

/// How many names a list in a message shows before it says how many more there are.
inline constexpr std::size_t kListLimit = 10;

/// "'a', 'b', 'c'": each name through quote_text, the first `shown` of them, then
/// "... and 990 more" for the rest.
std::string quote_list(const std::vector<std::string>& names, std::size_t shown = kListLimit);

}  // namespace scriptmotion
