#pragma once
// The numeric options of every command, read from their text and checked in one place (the
// rules scriptmotion(1) states per option). NaN, infinities and values outside an option's
// meaning are usage errors (exit 2) naming the option and the value as typed:
//   --samples '-5': expected an integer from 2 to 1e15
// Reading the text here rather than letting CLI11 convert matters: CLI11 reads -5 into an
// unsigned option as 18446744073709551611.

#include <CLI/CLI.hpp>

#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace scriptmotion::cli {

/// Library parameter -> the option that gives it, for the library's messages (flag_of in
/// library_errors.hpp). Parameters are named as the library's functions and options name them.
inline constexpr std::array<std::pair<std::string_view, std::string_view>, 14> kParameterFlags = {{
    {"body", "--body"},
    {"velocity", "--velocity"},
    {"from", "--from"},
    {"to", "--to"},
    {"at", "--at"},
    {"dt", "--dt"},
    {"step", "--step"},
    {"tolerance", "--tolerance"},
    {"max_keys", "--max-samples"},
    {"columns", "--columns"},
    {"scale_velocity", "--scale-v"},
    {"scale_acceleration", "--scale-a"},
    {"max_speed", "--max-speed"},
    {"max_acceleration", "--max-accel"},
}};

/// The values an option takes: a finite number within [min, max] (min itself excluded when
/// min_excluded), integer-valued when `integer`. `expected` completes "expected ..." in messages.
struct NumberRule {
    const char* expected;
    double min = -std::numeric_limits<double>::max();
    bool min_excluded = false;
    double max = std::numeric_limits<double>::max();
    bool integer = false;
};

/// The largest count an option takes (a sample count of 1e15 would take years to write).
inline constexpr double kMaxCount = 1e15;

inline constexpr NumberRule kAnyTime{"a finite time"};
inline constexpr NumberRule kPositiveSeconds{"a positive number of seconds", 0, true};
inline constexpr NumberRule kPositiveLength{"a positive finite number", 0, true};
inline constexpr NumberRule kNotNegative{"a finite number >= 0", 0};
/// 1/HZ must be finite too, hence the floor.
inline constexpr NumberRule kRate{"a positive number of samples per second (at least 1e-308, so that 1/HZ is finite)",
                                  1e-308};
inline constexpr NumberRule kSampleCount{"an integer from 2 to 1e15", 2, false, kMaxCount, true};
inline constexpr NumberRule kSampleLimit{"an integer from 1 to 1e15", 1, false, kMaxCount, true};
inline constexpr NumberRule kPrecision{"an integer from 1 to 17", 1, false, 17, true};

/// A CLI11 check that a value is one of `choices`; the message quotes the value (quote_text):
/// --view: 'x\ty' is not one of auto, xy, xz, yz, iso.
CLI::Validator one_of(std::vector<std::string> choices);

/// A CLI11 check that a name (--body) is not empty: an empty name names no body.
CLI::Validator non_empty_name();

/// text as a value of `option` (surrounding spaces and a leading '+' allowed). Throws
/// CLI::ValidationError "OPTION 'TEXT': expected ..." unless it is a number the rule allows.
double checked_number(const std::string& option, const std::string& text, const NumberRule& rule);

/// Adds `name` to app as a numeric option read by checked_number; store receives the value.
CLI::Option* add_number_option(CLI::App& app, const std::string& name, const NumberRule& rule,
                               std::function<void(double)> store, const std::string& description);

/// add_number_option storing into target (an arithmetic type, or an optional of one).
template <class T>
CLI::Option* add_number_option(CLI::App& app, const std::string& name, T& target, const NumberRule& rule,
                               const std::string& description) {
    return add_number_option(
        app, name, rule, [&target](double value) { target = static_cast<T>(value); }, description);
}
template <class T>
CLI::Option* add_number_option(CLI::App& app, const std::string& name, std::optional<T>& target,
                               const NumberRule& rule, const std::string& description) {
    return add_number_option(
        app, name, rule, [&target](double value) { target = static_cast<T>(value); }, description);
}

}  // namespace scriptmotion::cli
