#include "spec/spec_encoding.hpp"

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/text_quote.hpp>

#include "base/utf8.hpp"

#include <string_view>

namespace scriptmotion {
namespace {

struct ByteOrderMark {
    std::string_view bytes;
    const char* encoding;  ///< as iconv names it
    const char* family;    ///< what iconv -f takes, reading the mark itself
};

// Longest first: the UTF-32LE mark starts with the UTF-16LE one.
constexpr ByteOrderMark kForeignMarks[] = {
    {{"\xFF\xFE\x00\x00", 4}, "UTF-32LE", "UTF-32"},
    {{"\x00\x00\xFE\xFF", 4}, "UTF-32BE", "UTF-32"},
    {"\xFF\xFE", "UTF-16LE", "UTF-16"},
    {"\xFE\xFF", "UTF-16BE", "UTF-16"},
};

constexpr std::string_view kUtf8Mark = "\xEF\xBB\xBF";

// YAML 1.2 c-printable: tab, LF, CR, U+0020..U+007E, NEL, U+00A0..U+D7FF, U+E000..U+FFFD and
// U+10000..U+10FFFF (surrogates and values above U+10FFFF are not UTF-8 at all).
bool printable(char32_t c) {
    if (c < 0x20) return c == '\t' || c == '\n' || c == '\r';
    if (c < 0x7F) return true;
    if (c < 0xA0) return c == 0x85;
    return c != 0xFFFE && c != 0xFFFF;
}

// The bytes of a bad sequence, escaped: \xc0\xaf.
std::string bytes_text(std::string_view text, std::size_t at, std::size_t length) {
    return escape_text(text.substr(at, length), 4 * length, 0);
}

std::string utf8_problem(std::string_view text, std::size_t at, const Utf8Char& c) {
    const std::string bytes = bytes_text(text, at, c.length);
    switch (c.problem) {
        case Utf8Char::Problem::stray_continuation:
            return "byte " + bytes + " is a UTF-8 continuation byte with no lead byte before it";
        case Utf8Char::Problem::invalid_byte: return "byte " + bytes + " never appears in UTF-8";
        case Utf8Char::Problem::truncated:
            return bytes + " is the start of a UTF-8 sequence cut short";
        case Utf8Char::Problem::overlong:
            return bytes + " is an overlong encoding of " + code_point_name(c.code) + ", not allowed in UTF-8";
        case Utf8Char::Problem::surrogate:
            return bytes + " encodes " + code_point_name(c.code) + ", a UTF-16 surrogate, not allowed in UTF-8";
        case Utf8Char::Problem::too_large:
            return bytes + " encodes " + code_point_name(c.code) + ", above U+10FFFF, the last Unicode character";
        case Utf8Char::Problem::none: break;
    }
    return bytes;
}

}  // namespace

std::string checked_spec_text(const std::string& text, const std::string& file) {
    const auto fail = [&](int line, int column, const std::string& message) {
        throw SpecError(Diagnostic{Severity::error, file, {line, column}, "", message});
    };
    for (const ByteOrderMark& mark : kForeignMarks) {
        if (std::string_view(text).substr(0, mark.bytes.size()) == mark.bytes) {
            fail(1, 1, std::string("the spec is ") + mark.encoding + " text (it starts with the " + mark.encoding +
                           " byte order mark), but a spec must be UTF-8: convert it, e.g. with iconv -f " + mark.family +
                           " -t UTF-8");
        }
    }
    const std::size_t start = std::string_view(text).substr(0, 3) == kUtf8Mark ? 3 : 0;
    std::string out;
    out.reserve(text.size() - start);
    int line = 1, column = 1;
    for (std::size_t at = start; at < text.size();) {
        // A run of printable ASCII (most of a spec) is copied whole.
        std::size_t run = at;
        while (run < text.size() && ((text[run] >= 0x20 && text[run] < 0x7F) || text[run] == '\t')) ++run;
        if (run > at) {
            out.append(text, at, run - at);
            column += static_cast<int>(run - at);
            at = run;
            continue;
        }
        const Utf8Char c = decode_utf8(text, at);
        if (c.problem != Utf8Char::Problem::none) {
            fail(line, column, "the spec is not valid UTF-8: " + utf8_problem(text, at, c) + " (save the file as UTF-8)");
        }
        if (c.code == 0) {
            fail(line, column, "a NUL byte (\\x00): the spec is not UTF-8 text (a UTF-16 or UTF-32 file, or a binary one?)");
        }
        if (!printable(c.code)) {
            const std::string shown = escape_text(std::string_view(text).substr(at, c.length), 8, 0);
            fail(line, column, "a control character (" + shown + "), which YAML does not allow in a file; " +
                                   "to put it in a string, write it as the escape \"" + shown + "\" in double quotes");
        }
        if (c.code == '\n' || (c.code == '\r' && (at + 1 == text.size() || text[at + 1] != '\n'))) {
            out += '\n';  // LF, CR LF (its LF) and a lone CR each end a line
            ++line;
            column = 1;
        } else {
            out.append(text, at, c.length);
            column += static_cast<int>(c.length);
        }
        at += c.length;
    }
    return out;
}

}  // namespace scriptmotion
