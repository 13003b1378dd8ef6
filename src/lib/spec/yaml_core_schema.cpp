#include "spec/yaml_core_schema.hpp"

#include <cctype>

namespace scriptmotion {

bool is_hex_or_octal(const std::string& s) { return s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'o'); }

NumberKind classify_number(const std::string& s) {
    static const char* const kSpecial[] = {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF",
                                           "-.inf", "-.Inf", "-.INF", ".nan", ".NaN", ".NAN"};
    for (const char* special : kSpecial) {
        if (s == special) return NumberKind::not_finite;
    }
    if (is_hex_or_octal(s)) {
        const bool hex = s[1] == 'x';
        for (std::size_t i = 2; i < s.size(); ++i) {
            const char c = s[i];
            const bool ok = hex ? std::isxdigit(static_cast<unsigned char>(c)) != 0 : (c >= '0' && c <= '7');
            if (!ok) return NumberKind::none;
        }
        return NumberKind::integer;
    }
    std::size_t i = 0;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t digits = 0, fraction_digits = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
    bool real = false;
    if (i < s.size() && s[i] == '.') {
        real = true;
        ++i;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++fraction_digits;
    }
    if (digits == 0 && fraction_digits == 0) return NumberKind::none;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        real = true;
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        std::size_t exponent_digits = 0;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++exponent_digits;
        if (exponent_digits == 0) return NumberKind::none;
    }
    if (i != s.size()) return NumberKind::none;
    return real ? NumberKind::real : NumberKind::integer;
}

bool is_null_text(const std::string& s) { return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL"; }

std::optional<bool> boolean_value(const std::string& s) {
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
    return std::nullopt;
}

}  // namespace scriptmotion
