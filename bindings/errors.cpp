// errors.cpp: amb_core's exception classes (status.hpp lists them) and the translator that raises them.
#include <pybind11/pybind11.h>

#include <array>

#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

struct ErrorClass {
    ErrorKind kind;
    const char *name;
    const char *code;     // .code of a raised error (a CoreError's is its libcore status name)
    PyObject *builtin;    // the built-in class it also is
};

const std::array<ErrorClass, 8> &error_classes() {
    static const std::array<ErrorClass, 8> classes{{
        {ErrorKind::invalid_argument, "InvalidArgument", "invalid_argument", PyExc_ValueError},
        {ErrorKind::out_of_limits, "OutOfLimits", "out_of_limits", PyExc_ValueError},
        {ErrorKind::io_error, "IoError", "io_error", PyExc_OSError},
        {ErrorKind::not_found, "NotFound", "not_found", PyExc_RuntimeError},
        {ErrorKind::timeout, "Timeout", "timeout", PyExc_RuntimeError},
        {ErrorKind::device_error, "DeviceError", "device_error", PyExc_RuntimeError},
        {ErrorKind::fault, "Fault", "fault", PyExc_RuntimeError},
        {ErrorKind::core, "CoreError", "", PyExc_RuntimeError},
    }};
    return classes;
}

}  // namespace

void bind_errors(::py::module_ &m) {
    ::py::object base = ::py::reinterpret_steal<::py::object>(PyErr_NewExceptionWithDoc(
        "amb_core.Error", "Every failure of amb_core; .code names it (a host status, or a libcore status name).",
        PyExc_Exception, nullptr));
    m.attr("Error") = base;
    for (const ErrorClass &c : error_classes()) {
        const ::py::tuple bases = ::py::make_tuple(base, ::py::handle(c.builtin));
        m.attr(c.name) = ::py::reinterpret_steal<::py::object>(
            PyErr_NewException((std::string("amb_core.") + c.name).c_str(), bases.ptr(), nullptr));
    }
    ::py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const BindingError &e) {
            for (const ErrorClass &c : error_classes()) {
                if (c.kind != e.kind) continue;
                ::py::object type = ::py::module_::import("amb_core").attr(c.name);
                ::py::object error = type(e.what());
                error.attr("code") = ::py::str(e.kind == ErrorKind::core ? amb_status_name(e.core_status) : c.code);
                if (e.kind == ErrorKind::core) error.attr("status") = error.attr("code");
                PyErr_SetObject(type.ptr(), error.ptr());
                return;
            }
        }
    });
}

}  // namespace amb::py
