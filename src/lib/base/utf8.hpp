#pragma once
// UTF-8 decoding by the rules of RFC 3629 (Unicode table 3-7): shortest form only, no UTF-16
// surrogates, nothing above U+10FFFF. Used to check specs and to escape text in messages.

#include <cstddef>
#include <string>
#include <string_view>

namespace scriptmotion {

/// One character decoded from UTF-8, or why the bytes there are not UTF-8.
struct Utf8Char {
    enum class Problem {
        none,
        stray_continuation,  ///< a byte 0x80..0xBF with no lead byte before it
        invalid_byte,        ///< 0xF5..0xFF, which never appear in UTF-8
        truncated,           ///< a lead byte without all its continuation bytes
        overlong,            ///< a longer encoding than the character needs (0xC0 0xAF for '/')
        surrogate,           ///< U+D800..U+DFFF, which exist only in UTF-16
        too_large,           ///< above U+10FFFF
    };
    char32_t code = 0;          ///< the character (also for overlong, surrogate, too_large)
    std::size_t length = 1;     ///< bytes taken: the character's, or the bad sequence's (>= 1)
    Problem problem = Problem::none;
};

/// Decodes the character that starts at text[at]; at < text.size().
Utf8Char decode_utf8(std::string_view text, std::size_t at);

/// "U+00E9": the usual name of a code point (4 to 6 hex digits).
std::string code_point_name(char32_t code);

}  // namespace scriptmotion
