// Prim names from body names (output/usd.hpp): USD's identifiers are [A-Za-z_][A-Za-z0-9_]*.

#include <scriptmotion/output/usd.hpp>

#include <algorithm>
#include <set>

namespace scriptmotion {

std::string usd_prim_name(std::string_view name) {
    std::string out;
    for (const char c : name) {
        const unsigned char u = static_cast<unsigned char>(c);
        if ((u & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte: its sequence is one `_`
        const bool word = (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || (u >= '0' && u <= '9') || u == '_';
        out.push_back(word ? c : '_');
    }
    if (out.empty() || (out[0] >= '0' && out[0] <= '9')) out.insert(out.begin(), '_');
    return out;
}

std::vector<std::string> usd_prim_names(std::span<const std::string> names, std::span<const std::string> reserved) {
    std::set<std::string> taken(reserved.begin(), reserved.end());
    std::vector<std::string> out;
    for (const std::string& name : names) {
        const std::string base = usd_prim_name(name);
        std::string candidate = base;
        for (std::size_t k = 2; taken.count(candidate); ++k) candidate = base + "_" + std::to_string(k);
        taken.insert(candidate);
        out.push_back(candidate);
    }
    return out;
}

}  // namespace scriptmotion
