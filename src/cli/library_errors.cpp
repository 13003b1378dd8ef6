#include "library_errors.hpp"

#include "exit_codes.hpp"
#include "option_checks.hpp"

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/compare/output_table.hpp>

#include <array>
#include <new>
#include <ostream>
#include <utility>

namespace scriptmotion::cli {
namespace {

int print(std::ostream& err, const std::string& message, int status) {
    err << message << '\n';
    return status;
}

}  // namespace

std::string flag_of(std::string_view parameter) {
    for (const auto& [name, flag] : kParameterFlags)
        if (name == parameter) return std::string(flag);
    return std::string(parameter);
}

int report_failure(std::ostream& err) {
    const std::string prefix = "scriptmotion: error: ";
    try {
        throw;
    } catch (const SpecError& e) {
        return print(err, e.what(), kExitBadInput);  // FILE:LINE:COL: error: ... already
    } catch (const InputError& e) {
        return print(err, prefix + e.what(), kExitIo);
    } catch (const IoFailure& e) {
        return print(err, prefix + e.what(), kExitIo);
    } catch (const UsageError& e) {
        return print(err, prefix + e.what(), kExitBadInput);
    } catch (const ArgumentError& e) {
        return print(err, prefix + e.message(flag_of), kExitBadInput);
    } catch (const std::invalid_argument& e) {
        // Not scriptmotion's own (its refusals are ArgumentErrors): the text as it is.
        return print(err, prefix + e.what(), kExitBadInput);
    } catch (const OutputTableError& e) {
        return print(err, prefix + e.what(), kExitBadInput);
    } catch (const NotComparableError& e) {
        return print(err, prefix + e.what(), kExitBadInput);
    } catch (const std::bad_alloc&) {
        return print(err, prefix + "out of memory", kExitBadInput);
    }
}

}  // namespace scriptmotion::cli
