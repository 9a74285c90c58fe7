// arrays.hpp: numpy arrays to and from the C ABI's fixed arrays (vectors, 4x4 row-major transforms), with
// errors that name the argument.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>
#include "status.hpp"

namespace amb::py {

using DoubleArray = ::pybind11::array_t<double, ::pybind11::array::c_style | ::pybind11::array::forcecast>;

// A new 1-D array holding a copy of n doubles.
inline DoubleArray vector_out(const double *v, std::size_t n) {
    DoubleArray a(std::vector<::pybind11::ssize_t>{static_cast<::pybind11::ssize_t>(n)});
    auto out = a.mutable_unchecked<1>();
    for (std::size_t i = 0; i < n; ++i) out(static_cast<::pybind11::ssize_t>(i)) = v[i];
    return a;
}

inline DoubleArray transform_out(const double *m) {
    DoubleArray a(std::vector<::pybind11::ssize_t>{4, 4});
    auto out = a.mutable_unchecked<2>();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out(r, c) = m[4 * r + c];
    return a;
}

inline std::array<double, 16> transform_in(const DoubleArray &a, const char *name) {
    if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
        amb::py::invalid_argument(std::string(name) + " must be a 4x4 array");
    std::array<double, 16> m;
    std::copy(a.data(), a.data() + 16, m.begin());
    return m;
}

inline std::vector<double> vector_in(const DoubleArray &a, std::size_t n, const char *name) {
    if (a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != n)
        amb::py::invalid_argument(std::string(name) + " must have " + std::to_string(n) + " elements");
    return std::vector<double>(a.data(), a.data() + n);
}

}  // namespace amb::py
