#include "base/utf8.hpp"

namespace scriptmotion {

Utf8Char decode_utf8(std::string_view text, std::size_t at) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    const unsigned char lead = byte(at);
    Utf8Char c;
    if (lead < 0x80) {
        c.code = lead;
        return c;
    }
    if (lead < 0xC0) {
        c.problem = Utf8Char::Problem::stray_continuation;
        return c;
    }
    if (lead > 0xF4) {
        c.problem = Utf8Char::Problem::invalid_byte;
        return c;
    }
    const std::size_t length = lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4;
    char32_t code = lead & (0x7F >> length);
    std::size_t taken = 1;
    while (taken < length && at + taken < text.size() && (byte(at + taken) & 0xC0) == 0x80) {
        code = code << 6 | (byte(at + taken) & 0x3F);
        ++taken;
    }
    c.length = taken;
    if (taken < length) {
        c.problem = Utf8Char::Problem::truncated;
        return c;
    }
    c.code = code;
    static constexpr char32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < kSmallest[length]) {
        c.problem = Utf8Char::Problem::overlong;
    } else if (code >= 0xD800 && code <= 0xDFFF) {
        c.problem = Utf8Char::Problem::surrogate;
    } else if (code > 0x10FFFF) {
        c.problem = Utf8Char::Problem::too_large;
    }
    return c;
}

std::string code_point_name(char32_t code) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string digits;
    for (int shift = 20; shift >= 0; shift -= 4) {
        if (shift < 16 || (code >> shift) != 0) digits += kHex[(code >> shift) & 15];
    }
    return "U+" + digits;
}

}  // namespace scriptmotion
