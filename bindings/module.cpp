// module.cpp: the amb_core Python module. Kernels release the GIL while they run.
#include <pybind11/pybind11.h>

#include "amb/core.h"
#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
void bind_errors(::py::module_ &m);
void bind_cloud(::py::module_ &m);
void bind_icp(::py::module_ &m);
void bind_surfel(::py::module_ &m);
void bind_registration(::py::module_ &m);
void bind_hand_tracker(::py::module_ &m);
void bind_kinematics(::py::module_ &m);
void bind_identify_kinematics(::py::module_ &m);
void bind_flow(::py::module_ &m);
void bind_host(::py::module_ &m);
void bind_chain(::py::module_ &m);
void bind_epos(::py::module_ &m);
void bind_optim(::py::module_ &m);
void bind_box(::py::module_ &m);
void bind_box_exploration(::py::module_ &m);
#ifdef AMB_BINDINGS_WITH_OPENNI2
void bind_openni2(::py::module_ &m);
#endif
}

PYBIND11_MODULE(amb_core, m) {
    m.doc() = "libcore, the fixed-memory core of amb, for Python (numpy in and out)";
    m.def("version", &amb_version_string, "libcore's version, major.minor.patch");
    m.def("status_name", &amb_status_name, "the name of a libcore status code");
    m.attr("ALIGNMENT") = AMB_ALIGNMENT;

    amb::py::bind_errors(m);

    amb::py::bind_cloud(m);
    amb::py::bind_icp(m);
    amb::py::bind_surfel(m);
    amb::py::bind_registration(m);
    amb::py::bind_hand_tracker(m);
    amb::py::bind_kinematics(m);
    amb::py::bind_identify_kinematics(m);
    amb::py::bind_flow(m);
    amb::py::bind_host(m);
    amb::py::bind_chain(m);
    amb::py::bind_epos(m);
    amb::py::bind_optim(m);
    amb::py::bind_box(m);
    amb::py::bind_box_exploration(m);
#ifdef AMB_BINDINGS_WITH_OPENNI2
    amb::py::bind_openni2(m);
#endif
}
