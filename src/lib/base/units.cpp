#include <scriptmotion/base/units.hpp>

#include <cstdint>
#include <numeric>

namespace scriptmotion {
namespace {

// The unit in tenths of a millimetre, exactly.
std::int64_t tenth_millimetres(LengthUnit unit) {
    switch (unit) {
        case LengthUnit::m: return 10000;
        case LengthUnit::cm: return 100;
        case LengthUnit::mm: return 10;
        case LengthUnit::in: return 254;
        case LengthUnit::ft: return 3048;
    }
    return 10000;
}

}  // namespace

std::string_view length_unit_name(LengthUnit unit) {
    switch (unit) {
        case LengthUnit::m: return "m";
        case LengthUnit::cm: return "cm";
        case LengthUnit::mm: return "mm";
        case LengthUnit::in: return "in";
        case LengthUnit::ft: return "ft";
    }
    return "m";
}

std::optional<LengthUnit> find_length_unit(std::string_view name) {
    for (LengthUnit unit : kLengthUnits)
        if (length_unit_name(unit) == name) return unit;
    return std::nullopt;
}

std::string length_unit_names(std::string_view separator, std::string_view last) {
    std::string names;
    for (std::size_t i = 0; i < kLengthUnits.size(); ++i) {
        if (i > 0) names.append(i + 1 == kLengthUnits.size() ? last : separator);
        names.append(length_unit_name(kLengthUnits[i]));
    }
    return names;
}

LengthConversion::LengthConversion(LengthUnit from, LengthUnit to) : from_(from), to_(to) {
    if (from == to) return;
    const std::int64_t a0 = tenth_millimetres(from), b0 = tenth_millimetres(to), g = std::gcd(a0, b0);
    const std::int64_t a = a0 / g, b = b0 / g;
    if (b == 1) {
        operation_ = Operation::multiply;
        factor_ = static_cast<double>(a);
    } else if (a == 1) {
        operation_ = Operation::divide;
        factor_ = static_cast<double>(b);
    } else {
        operation_ = Operation::multiply;
        factor_ = static_cast<double>(a) / static_cast<double>(b);  // the double nearest a / b
    }
}

}  // namespace scriptmotion
