#include <scriptmotion/base/text_quote.hpp>

#include "base/utf8.hpp"

namespace scriptmotion {
namespace {

constexpr char kHex[] = "0123456789abcdef";

// Characters that print nothing yet move the cursor or reverse the text after them, and the
// two noncharacters.
bool invisible_control(char32_t c) {
    return (c >= 0x80 && c <= 0x9F) || c == 0x200E || c == 0x200F || c == 0x2028 || c == 0x2029 ||
           (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069) || c == 0xFEFF || c == 0xFFFE ||
           c == 0xFFFF;
}

std::string byte_escape(unsigned char b) { return {'\\', 'x', kHex[b >> 4], kHex[b & 15]}; }

// The escaped form of the character or byte at text[at]; taken: how many bytes it stands for,
// width: how many characters it shows.
std::string piece(std::string_view text, std::size_t at, char quote, std::size_t& taken, std::size_t& width) {
    const Utf8Char c = decode_utf8(text, at);
    taken = 1;
    width = 4;
    if (c.problem != Utf8Char::Problem::none) {
        return byte_escape(static_cast<unsigned char>(text[at]));  // each byte of a bad sequence on its own
    }
    taken = c.length;
    width = 2;
    switch (c.code) {
        case '\\': return "\\\\";
        case '\t': return "\\t";
        case '\n': return "\\n";
        case '\r': return "\\r";
        default: break;
    }
    if (quote != 0 && c.code == static_cast<unsigned char>(quote)) return std::string{'\\', quote};
    width = 4;
    if (c.code < 0x20 || c.code == 0x7F) return byte_escape(static_cast<unsigned char>(c.code));
    if (invisible_control(c.code)) {
        width = 6;
        return {'\\', 'u', kHex[(c.code >> 12) & 15], kHex[(c.code >> 8) & 15], kHex[(c.code >> 4) & 15], kHex[c.code & 15]};
    }
    width = 1;
    return std::string(text.substr(at, c.length));
}

// escape_text, telling whether the text was cut.
std::string escape(std::string_view text, std::size_t limit, char quote, bool& cut) {
    std::string out;
    std::size_t shown = 0;
    cut = false;
    for (std::size_t at = 0; at < text.size();) {
        std::size_t taken = 0, width = 0;
        const std::string p = piece(text, at, quote, taken, width);
        if (shown + width > limit) {
            cut = true;
            return out + "...";
        }
        out += p;
        shown += width;
        at += taken;
    }
    return out;
}

}  // namespace

std::string escape_text(std::string_view text, std::size_t limit, char quote) {
    bool cut = false;
    return escape(text, limit, quote, cut);
}

std::string quote_text(std::string_view text, char quote, std::size_t limit) {
    bool cut = false;
    const std::string q = quote == 0 ? std::string() : std::string(1, quote);
    std::string out = q + escape(text, limit, quote, cut) + q;
    if (cut) out += " (" + std::to_string(text.size()) + " bytes)";
    return out;
}

std::string quote_list(const std::vector<std::string>& names, std::size_t shown) {
    std::string out;
    for (std::size_t i = 0; i < names.size() && i < shown; ++i) out += (i == 0 ? "" : ", ") + quote_text(names[i]);
    if (names.size() > shown) out += ", ... and " + std::to_string(names.size() - shown) + " more";
    return out;
}

}  // namespace scriptmotion
