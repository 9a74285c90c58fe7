// optim.cpp: Python face of the optim module: DIRECT-L over a Python function (for tests and the bench
// against NLopt; libcore's own users call it from C++).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "amb/amb.h"
#include "arrays.hpp"
#include "component.hpp"
#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

const char *stop_name(int32_t stopped_by) {
    switch (stopped_by) {
    case AMB_DIRECT_STOPPED_EVALUATIONS: return "evaluations";
    case AMB_DIRECT_STOPPED_VALUE: return "value";
    case AMB_DIRECT_STOPPED_SIDE: return "side";
    default: return "capacity";
    }
}

// The Python callable and the first exception it raised (the search stops there).
struct PythonObjective {
    ::py::function function;
    ::py::array_t<double> x;
    std::optional<::py::error_already_set> error;

    static double call(const double *point, int32_t n, void *user) {
        auto *self = static_cast<PythonObjective *>(user);
        if (self->error) return NAN;
        std::copy(point, point + n, self->x.mutable_data());
        try {
            return self->function(self->x).cast<double>();
        } catch (::py::error_already_set &e) {
            self->error = std::move(e);
            return NAN;
        }
    }
};

class PyDirectL {
public:
    PyDirectL(int max_dimensions, int max_rectangles)
        : direct_(amb_direct_config{max_dimensions, max_rectangles}, amb_direct_check_config, amb_direct_bytes_required,
                  amb_direct_init, "DIRECT-L") {}

    // {"x", "value", "evaluations", "iterations", "rectangles", "stopped_by"}; running out of rectangles is a
    // result ("capacity"), not an error.
    ::py::dict minimise(const ::py::function &f, const DoubleArray &lower, const DoubleArray &upper, int max_evaluations,
                        double stop_value, double min_side, double epsilon) {
        if (lower.ndim() != 1 || upper.ndim() != 1 || lower.shape(0) != upper.shape(0))
            amb::py::invalid_argument("lower and upper must be 1-D arrays of the same length");
        const int32_t n = static_cast<int32_t>(lower.shape(0));
        PythonObjective objective{f, ::py::array_t<double>(std::vector<::py::ssize_t>{n}), std::nullopt};
        const amb_direct_options options{max_evaluations, stop_value, min_side, epsilon};
        DoubleArray x(std::vector<::py::ssize_t>{n});
        amb_direct_result result{};
        const int status = amb_direct_minimise(direct_.handle, PythonObjective::call, &objective, n, lower.data(),
                                               upper.data(), &options, x.mutable_data(), &result);
        if (objective.error) throw std::move(*objective.error);
        if (status != AMB_OK && status != AMB_E_CAPACITY) check(status, amb_direct_last_error(direct_.handle));
        ::py::dict d;
        d["x"] = x;
        d["value"] = result.best_value;
        d["evaluations"] = result.evaluations;
        d["iterations"] = result.iterations;
        d["rectangles"] = result.rectangles;
        d["stopped_by"] = stop_name(result.stopped_by);
        return d;
    }
    std::size_t memory_bytes() const { return direct_.bytes(); }

private:
    OwnedComponent<amb_direct, amb_direct_config> direct_;
};

}  // namespace

void bind_optim(::py::module_ &m) {
    ::py::class_<PyDirectL>(m, "DirectL", "DIRECT-L (Gablonsky and Kelley 2001) in fixed memory")
        .def(::py::init<int, int>(), ::py::arg("max_dimensions"), ::py::arg("max_rectangles"))
        .def("minimise", &PyDirectL::minimise, ::py::arg("f"), ::py::arg("lower"), ::py::arg("upper"),
             ::py::arg("max_evaluations"), ::py::arg("stop_value") = -INFINITY, ::py::arg("min_side") = 0.0,
             ::py::arg("epsilon") = 0.0,
             "minimises f(x: ndarray) -> float over lower <= x <= upper; returns x, value, evaluations, iterations, "
             "rectangles and stopped_by (evaluations, value, side or capacity)")
        .def_property_readonly("memory_bytes", &PyDirectL::memory_bytes);
}

}  // namespace amb::py
