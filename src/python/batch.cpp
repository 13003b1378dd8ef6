#include "batch.hpp"

#include <scriptmotion/sampling/state_columns.hpp>

#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace nb = nanobind;
using namespace nb::literals;

namespace scriptmotion::python {
namespace {

using Times = nb::ndarray<const double, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
using Column = nb::ndarray<double, nb::c_contig, nb::device::cpu>;

// The names of Samples' arrays in StateColumns' order, with the width of a row.
constexpr std::array<std::pair<const char*, std::size_t>, 9> kColumns = {{{"t", 1}, {"position", 3}, {"velocity", 3},
    {"acceleration", 3}, {"orientation", 4}, {"angular_velocity", 3}, {"angular_acceleration", 3}, {"distance", 1},
    {"path_parameter", 1}}};

Times as_times(nb::handle times) {
    const nb::object array = nb::module_::import_("numpy").attr("ascontiguousarray")(times, "dtype"_a = "float64");
    if (nb::cast<int>(array.attr("ndim")) != 1) throw std::invalid_argument("times must be a 1-D array of times");
    return nb::cast<Times>(array);
}

StateColumns columns(const std::array<double*, 9>& p) { return {p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8]}; }

}  // namespace

nb::object sample_into_samples(const Motion& motion, nb::handle times, bool body_frame, std::optional<double> step,
                               nb::handle out) {
    const Times t = as_times(times);
    const std::size_t n = t.shape(0);
    if (nb::cast<bool>(out.attr("body_frame")) != body_frame) {
        throw std::invalid_argument("out: its body_frame differs from the body_frame asked for");
    }
    std::array<double*, 9> pointers{};
    for (std::size_t i = 0; i < kColumns.size(); ++i) {
        const auto [name, width] = kColumns[i];
        const nb::object array = out.attr(name);
        if (!nb::cast<bool>(array.attr("flags").attr("writeable")) || !nb::cast<bool>(array.attr("flags").attr("c_contiguous")) ||
            nb::cast<std::string>(array.attr("dtype").attr("str")) != "<f8") {
            throw std::invalid_argument(std::string("out.") + name + " must be a writable, C-contiguous float64 array");
        }
        // NumPy's own view of the array (flags, dtype and shape checked here, its address from
        // __array_interface__), whatever made it: a Samples', an unpickled one, numpy.empty's.
        const nb::tuple shape = nb::cast<nb::tuple>(array.attr("shape"));
        const bool shape_fits = width == 1 ? shape.size() == 1 && nb::cast<std::size_t>(shape[0]) == n
                                           : shape.size() == 2 && nb::cast<std::size_t>(shape[0]) == n &&
                                                 nb::cast<std::size_t>(shape[1]) == width;
        if (!shape_fits) {
            throw std::invalid_argument(std::string("out.") + name + " must have " + std::to_string(n) +
                                        " rows (one per time)" + (width == 1 ? "" : " of " + std::to_string(width)));
        }
        const nb::object data = array.attr("__array_interface__")["data"];
        pointers[i] = reinterpret_cast<double*>(nb::cast<std::uintptr_t>(nb::cast<nb::tuple>(data)[0]));
    }
    {
        nb::gil_scoped_release released;
        sample_into(motion, {t.data(), n}, step, body_frame, columns(pointers));
    }
    return nb::borrow(out);
}

nb::dict sample_many(const std::vector<const Motion*>& motions, nb::handle times, bool body_frame,
                     std::optional<double> step, unsigned threads) {
    const Times t = as_times(times);
    const std::size_t n = t.shape(0);
    const nb::object empty = nb::module_::import_("numpy").attr("empty");
    nb::dict result;
    std::array<double*, 9> pointers{};
    for (std::size_t i = 0; i < kColumns.size(); ++i) {
        const auto [name, width] = kColumns[i];
        const nb::object shape = width == 1 ? nb::make_tuple(motions.size(), n) : nb::make_tuple(motions.size(), n, width);
        const nb::object array = empty(shape, "dtype"_a = "float64");
        pointers[i] = nb::cast<Column>(array).data();
        result[name] = array;
    }
    {
        nb::gil_scoped_release released;
        sample_many_into(motions, {t.data(), n}, step, body_frame, columns(pointers), threads);
    }
    // Every motion's rows have the same times: one row of them is "t".
    result["t"] = nb::module_::import_("numpy").attr("array")(times, "dtype"_a = "float64");
    return result;
}

}  // namespace scriptmotion::python
