#include "option_checks.hpp"

#include "spec_input.hpp"

#include <scriptmotion/base/text_quote.hpp>

#include <cmath>

namespace scriptmotion::cli {

double checked_number(const std::string& option, const std::string& text, const NumberRule& rule) {
    const std::optional<double> value = parse_time(text);  // finite numbers only
    const bool allowed = value && (rule.min_excluded ? *value > rule.min : *value >= rule.min) && *value <= rule.max &&
                         (!rule.integer || std::floor(*value) == *value);
    if (!allowed) throw CLI::ValidationError(option + " " + quote_text(text) + ": expected " + rule.expected);
    return *value;
}

CLI::Validator one_of(std::vector<std::string> choices) {
    std::string list, braces;
    for (const std::string& c : choices) {
        list += (list.empty() ? "" : ", ") + c;
        braces += (braces.empty() ? "{" : ",") + c;
    }
    return CLI::Validator(
        [choices, list](std::string& value) {
            for (const std::string& c : choices)
                if (value == c) return std::string();
            return quote_text(value) + " is not one of " + list;
        },
        braces + "}");
}

CLI::Validator non_empty_name() {
    return CLI::Validator([](std::string& value) { return value.empty() ? std::string("an empty name names no body") : std::string(); },
                          "NAME");
}

CLI::Option* add_number_option(CLI::App& app, const std::string& name, const NumberRule& rule,
                               std::function<void(double)> store, const std::string& description) {
    CLI::Option* option = app.add_option_function<std::string>(
        name, [name, rule, store](const std::string& text) { store(checked_number(name, text, rule)); }, description);
    option->type_name(rule.integer ? "INT" : "FLOAT");
    return option;
}

}  // namespace scriptmotion::cli
