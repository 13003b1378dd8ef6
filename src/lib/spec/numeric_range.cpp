// The numeric range of a spec (scriptmotion-spec(5), NUMERIC RANGE): the helpers the builders share.

#include "spec/numeric_range.hpp"

#include <scriptmotion/base/number_format.hpp>

#include <cmath>

namespace scriptmotion {

std::string magnitude_text(long double value) {
    if (!std::isfinite(value)) return "beyond the range of a double";
    if (value == 0) return "0";
    // Two significant digits, m x 10^e with m in [1, 10).
    long exponent = std::lround(std::floor(std::log10(std::abs(value))));
    long tenths = std::lround(std::abs(value) / std::pow(10.0L, exponent) * 10);
    if (tenths >= 100) {
        tenths = std::lround(static_cast<long double>(tenths) / 10);
        ++exponent;
    }
    const std::string mantissa = std::to_string(tenths / 10) + (tenths % 10 ? "." + std::to_string(tenths % 10) : "");
    return "about " + std::string(value < 0 ? "-" : "") + mantissa + "e" + (exponent < 0 ? "-" : "+") +
           std::to_string(std::abs(exponent));
}

void check_point_range(const Vec3& p, const std::string& key, const SourceMap& source) {
    for (const double c : {p.x, p.y, p.z}) {
        if (!(std::abs(c) <= kLargestCoordinate)) {
            source.fail(key, "the point [" + number_text(p.x) + ", " + number_text(p.y) + ", " + number_text(p.z) +
                                 "] lies more than 1e150 length units from the origin, beyond what the path's "
                                 "computations hold in a double (they square its derivatives); choose larger units");
        }
    }
}

}  // namespace scriptmotion
