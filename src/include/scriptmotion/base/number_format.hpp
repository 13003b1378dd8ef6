#pragma once
// Numbers as text: the shortest form that reads back to the same double (std::to_chars),
// so output is exact and identical from run to run. -0 is written as 0.

#include <charconv>
#include <string>

namespace scriptmotion {

/// Room enough for any number written by write_number.
inline constexpr int kMaxNumberChars = 32;

/// Writes value at out (shortest round trip, or `precision` significant digits when > 0)
/// and returns the end. out must have kMaxNumberChars of room.
inline char* write_number(char* out, double value, int precision = 0) {
    if (value == 0) {  // -0 too; what to_chars writes for +0 in any format, without the call
        *out = '0';
        return out + 1;
    }
    const auto result = precision > 0
                            ? std::to_chars(out, out + kMaxNumberChars, value, std::chars_format::general, precision)
                            : std::to_chars(out, out + kMaxNumberChars, value);
    return result.ptr;
}

/// The shortest round-trip text of a number, for messages.
inline std::string number_text(double value) {
    char buffer[kMaxNumberChars];
    return std::string(buffer, write_number(buffer, value));
}

}  // namespace scriptmotion
