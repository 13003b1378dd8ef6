#pragma once
// Length units (scriptmotion-spec(5) "units"): the spec's own, eval's --length-unit, and glTF's
// metres. Time is always in seconds. Each unit is an exact whole number of tenths of a
// millimetre (m 10000, cm 100, mm 10, in 254, ft 3048: the inch is 0.0254 m and the foot
// 0.3048 m exactly), so that every conversion factor is an exact fraction a / b.

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace scriptmotion {

/// A length unit of the spec key `units.length`.
enum class LengthUnit { m, cm, mm, in, ft };

/// Every unit, metres (the default) first.
inline constexpr std::array<LengthUnit, 5> kLengthUnits = {LengthUnit::m, LengthUnit::cm, LengthUnit::mm, LengthUnit::in,
                                                           LengthUnit::ft};

/// The unit's name in specs, on the command line and in output: "m", "cm", "mm", "in", "ft".
std::string_view length_unit_name(LengthUnit unit);
/// The unit named `name`, if there is one.
std::optional<LengthUnit> find_length_unit(std::string_view name);
/// The names in order, joined by `separator` and the last by `last`: "m, cm, mm, in or ft".
std::string length_unit_names(std::string_view separator, std::string_view last);

/// Converts lengths (and velocities, accelerations: the time unit is the same) from one unit
/// to another by the exact factor a / b in lowest terms (a = from's tenths of a millimetre,
/// b = to's, divided by their gcd), in one floating-point operation:
/// - none at all when the units are equal: the value itself, bit for bit;
/// - v * a when b = 1 (m to cm or mm, cm to mm, ft to in) and v / b when a = 1 (the reverse):
///   one correctly rounded operation by an exact integer, within half an ulp of v a / b;
/// - otherwise (a unit of in or ft against a metric one) v * f, f the double nearest a / b:
///   within 1.5 ulp of v a / b (f's own rounding, below 2^-53 relative, then the product's
///   half ulp); tests/test_units.cpp measures it.
/// Overflow gives infinity, as the product would.
class LengthConversion {
public:
    /// The identity.
    LengthConversion() = default;
    LengthConversion(LengthUnit from, LengthUnit to);

    double operator()(double v) const {
        switch (operation_) {
            case Operation::none: return v;
            case Operation::multiply: return v * factor_;
            case Operation::divide: return v / factor_;
        }
        return v;
    }
    /// True when the units are equal: values pass unchanged.
    bool identity() const { return operation_ == Operation::none; }
    LengthUnit from() const { return from_; }
    LengthUnit to() const { return to_; }

private:
    enum class Operation { none, multiply, divide };
    LengthUnit from_ = LengthUnit::m, to_ = LengthUnit::m;
    Operation operation_ = Operation::none;
    double factor_ = 1;
};

}  // namespace scriptmotion
