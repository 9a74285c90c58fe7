// kinematics.cpp: Python face of the kinematics module (Sec. 4.2.4): screws, axis fits, the chain.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <string>
#include <vector>

#include "component.hpp"
#include "arrays.hpp"
#include "amb/amb.h"
#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

using Array = DoubleArray;

std::array<double, 3> vec3_in(const Array &a, const char *name) {
    const std::vector<double> v = vector_in(a, 3, name);
    return {v[0], v[1], v[2]};
}

Array vec3_out(const double *v) { return vector_out(v, 3); }

const char *type_name(int32_t type) { return type == AMB_JOINT_PRISMATIC ? "prismatic" : "revolute"; }

int32_t type_from(const std::string &name) {
    if (name == "revolute") return AMB_JOINT_REVOLUTE;
    if (name == "prismatic") return AMB_JOINT_PRISMATIC;
    amb::py::invalid_argument("joint type must be 'revolute' or 'prismatic', not '" + name + "'");
}

const char *kind_name(int32_t kind) {
    switch (kind) {
    case AMB_SCREW_ROTATION: return "rotation";
    case AMB_SCREW_TRANSLATION: return "translation";
    default: return "identity";
    }
}

class PyAxisFit {
public:
    PyAxisFit(int max_poses, double min_rotation_rad, bool angles_from_readings)
        : fit_(amb_axis_fit_config{max_poses, min_rotation_rad, angles_from_readings ? 1 : 0}, amb_axis_fit_check_config,
               amb_axis_fit_bytes_required, amb_axis_fit_init, "axis fit") {}

    void reset() { amb_axis_fit_reset(fit_.handle); }

    void add(const Array &T_cam_hand, double reading) {
        const std::array<double, 16> m = transform_in(T_cam_hand, "T_cam_hand");
        check(amb_axis_fit_add(fit_.handle, m.data(), reading), amb_axis_fit_last_error(fit_.handle));
    }

    int count() const { return amb_axis_fit_count(fit_.handle); }

    amb_axis_estimate solve(::py::object reference_point) {
        amb_axis_estimate e{};
        int status;
        if (reference_point.is_none()) {
            status = amb_axis_fit_solve(fit_.handle, nullptr, &e);
        } else {
            const std::array<double, 3> p = vec3_in(reference_point.cast<Array>(), "reference_point");
            status = amb_axis_fit_solve(fit_.handle, p.data(), &e);
        }
        check(status, amb_axis_fit_last_error(fit_.handle));
        return e;
    }

private:
    OwnedComponent<amb_axis_fit, amb_axis_fit_config> fit_;
};

class PyChain {
public:
    explicit PyChain(int max_joints)
        : chain_(amb_chain_config{max_joints}, amb_chain_check_config, amb_chain_bytes_required, amb_chain_init,
                 "kinematic chain") {}

    void set(const std::vector<amb_joint> &joints, const Array &T_cam_hand_reference) {
        const std::array<double, 16> m = transform_in(T_cam_hand_reference, "T_cam_hand_reference");
        check(amb_chain_set(chain_.handle, joints.data(), static_cast<int32_t>(joints.size()), m.data()),
              amb_chain_last_error(chain_.handle));
    }

    int joint_count() const { return amb_chain_joint_count(chain_.handle); }

    std::vector<amb_joint> joints() const {
        std::vector<amb_joint> out(joint_count());
        for (int32_t i = 0; i < joint_count(); ++i) amb_chain_joint(chain_.handle, i, &out[i]);
        return out;
    }

    Array forward(const Array &readings) {
        const std::vector<double> q = vector_in(readings, joint_count(), "readings");
        double t[16];
        check(amb_chain_forward(chain_.handle, q.data(), t), amb_chain_last_error(chain_.handle));
        return transform_out(t);
    }

    std::vector<amb_joint> axes(const Array &readings) {
        const std::vector<double> q = vector_in(readings, joint_count(), "readings");
        std::vector<amb_joint> out(joint_count());
        check(amb_chain_axes(chain_.handle, q.data(), out.data()), amb_chain_last_error(chain_.handle));
        return out;
    }

    // Returns (readings, converged, result); only a refused request raises.
    ::py::tuple inverse(const Array &target, const Array &lower, const Array &upper, const Array &initial,
                        const amb_ik_options &options) {
        const std::size_t n = joint_count();
        const std::array<double, 16> t = transform_in(target, "T_cam_target");
        const std::vector<double> lo = vector_in(lower, n, "lower"), hi = vector_in(upper, n, "upper");
        std::vector<double> q = vector_in(initial, n, "initial");
        amb_ik_result result{};
        int status;
        {
            ::py::gil_scoped_release release;
            status = amb_chain_inverse(chain_.handle, t.data(), lo.data(), hi.data(), &options, q.data(), &result);
        }
        if (status != AMB_OK && status != AMB_E_NOT_CONVERGED) check(status, amb_chain_last_error(chain_.handle));
        return ::py::make_tuple(vector_out(q.data(), n), status == AMB_OK, result);
    }

    ::py::tuple to_dh() {
        std::vector<amb_dh_row> rows(joint_count());
        double base[16], tool[16];
        check(amb_chain_to_dh(chain_.handle, rows.data(), base, tool), amb_chain_last_error(chain_.handle));
        return ::py::make_tuple(rows, transform_out(base), transform_out(tool));
    }

    void set_dh(const std::vector<amb_dh_row> &rows, const Array &base, const Array &tool) {
        const std::array<double, 16> b = transform_in(base, "base"), t = transform_in(tool, "tool");
        check(amb_chain_set_dh(chain_.handle, rows.data(), static_cast<int32_t>(rows.size()), b.data(), t.data()),
              amb_chain_last_error(chain_.handle));
    }

private:
    amb_chain_config config_;
    OwnedComponent<amb_chain, amb_chain_config> chain_;
};

amb_joint make_joint(const std::string &type, int robot_joint, const Array &direction, const Array &point,
                     double reference_position) {
    amb_joint j{};
    j.type = type_from(type);
    j.robot_joint = robot_joint;
    const std::array<double, 3> d = vec3_in(direction, "direction"), p = vec3_in(point, "point");
    std::copy(d.begin(), d.end(), j.direction);
    std::copy(p.begin(), p.end(), j.point);
    j.reference_position = reference_position;
    return j;
}

}  // namespace

void bind_kinematics(::py::module_ &m) {
    m.def(
        "screw_to_transform",
        [](const Array &direction, const Array &point, double angle_rad, double displacement_m) {
            amb_screw s{};
            const std::array<double, 3> d = vec3_in(direction, "direction"), p = vec3_in(point, "point");
            std::copy(d.begin(), d.end(), s.direction);
            std::copy(p.begin(), p.end(), s.point);
            s.angle_rad = angle_rad;
            s.displacement_m = displacement_m;
            double t[16];
            char why[AMB_ERROR_TEXT_BYTES] = "";
            check(amb_screw_to_transform(&s, t, why, sizeof why), why);
            return transform_out(t);
        },
        "Eq. 4.10: the 4x4 transform of a screw", ::py::arg("direction"), ::py::arg("point"), ::py::arg("angle_rad"),
        ::py::arg("displacement_m"));

    ::py::class_<amb_screw>(m, "Screw", "a rigid motion as a rotation about an axis and a displacement along it")
        .def_property_readonly("kind", [](const amb_screw &s) { return kind_name(s.kind); })
        .def_property_readonly("direction", [](const amb_screw &s) { return vec3_out(s.direction); })
        .def_property_readonly("point", [](const amb_screw &s) { return vec3_out(s.point); })
        .def_readonly("angle_rad", &amb_screw::angle_rad)
        .def_readonly("displacement_m", &amb_screw::displacement_m);

    m.def(
        "screw_from_transform",
        [](const Array &transform, ::py::object reference_point, double min_angle_rad) {
            const std::array<double, 16> t = transform_in(transform, "transform");
            std::array<double, 3> p{0.0, 0.0, 0.0};
            if (!reference_point.is_none()) p = vec3_in(reference_point.cast<Array>(), "reference_point");
            amb_screw s{};
            char why[AMB_ERROR_TEXT_BYTES] = "";
            check(amb_screw_from_transform(t.data(), p.data(), min_angle_rad, &s, why, sizeof why), why);
            return s;
        },
        "Eq. 4.13-4.19: the screw decomposition of a rigid transform", ::py::arg("transform"),
        ::py::arg("reference_point") = ::py::none(), ::py::arg("min_angle_rad") = 0.0);

    ::py::class_<amb_joint>(m, "Joint", "one joint of a zero-reference model, in camera space at the reference pose")
        .def(::py::init(&make_joint), ::py::arg("type"), ::py::arg("robot_joint"), ::py::arg("direction"),
             ::py::arg("point"), ::py::arg("reference_position") = 0.0)
        .def_property_readonly("type", [](const amb_joint &j) { return type_name(j.type); })
        .def_readonly("robot_joint", &amb_joint::robot_joint)
        .def_property_readonly("direction", [](const amb_joint &j) { return vec3_out(j.direction); })
        .def_property_readonly("point", [](const amb_joint &j) { return vec3_out(j.point); })
        .def_readonly("reference_position", &amb_joint::reference_position)
        .def("__repr__", [](const amb_joint &j) {
            return "Joint(" + std::string(type_name(j.type)) + ", robot_joint=" + std::to_string(j.robot_joint) + ")";
        });

    ::py::class_<amb_axis_estimate>(m, "AxisEstimate", "a joint's axis fitted to a sweep, with its uncertainty")
        .def_readonly("joint", &amb_axis_estimate::joint)
        .def_readonly("poses", &amb_axis_estimate::poses)
        .def_readonly("motion_per_reading", &amb_axis_estimate::motion_per_reading)
        .def_readonly("motion_range", &amb_axis_estimate::motion_range)
        .def_readonly("direction_sigma_rad", &amb_axis_estimate::direction_sigma_rad)
        .def_readonly("point_sigma_m", &amb_axis_estimate::point_sigma_m)
        .def_readonly("motion_rms", &amb_axis_estimate::motion_rms)
        .def_readonly("pitch_m_per_rad", &amb_axis_estimate::pitch_m_per_rad);

    ::py::class_<PyAxisFit>(m, "AxisFit", "a joint's axis from every tracked hand pose of a sweep")
        .def(::py::init<int, double, bool>(), ::py::arg("max_poses"), ::py::arg("min_rotation_rad"),
             ::py::arg("angles_from_readings") = false)
        .def("reset", &PyAxisFit::reset)
        .def("add", &PyAxisFit::add, ::py::arg("T_cam_hand"), ::py::arg("reading"))
        .def_property_readonly("count", &PyAxisFit::count)
        .def("solve", &PyAxisFit::solve, ::py::arg("reference_point") = ::py::none());

    ::py::class_<amb_ik_options>(m, "IkOptions", "damped-least-squares inverse kinematics settings")
        .def(::py::init([](double damping, double rotation_weight_m, double position_tolerance_m,
                           double rotation_tolerance_rad, double max_step, int max_iterations) {
                 return amb_ik_options{damping, rotation_weight_m, position_tolerance_m, rotation_tolerance_rad, max_step,
                                       max_iterations};
             }),
             ::py::arg("damping") = 0.01, ::py::arg("rotation_weight_m") = 0.1, ::py::arg("position_tolerance_m") = 1e-4,
             ::py::arg("rotation_tolerance_rad") = 1e-3, ::py::arg("max_step") = 0.2, ::py::arg("max_iterations") = 200)
        .def_readwrite("damping", &amb_ik_options::damping)
        .def_readwrite("rotation_weight_m", &amb_ik_options::rotation_weight_m)
        .def_readwrite("position_tolerance_m", &amb_ik_options::position_tolerance_m)
        .def_readwrite("rotation_tolerance_rad", &amb_ik_options::rotation_tolerance_rad)
        .def_readwrite("max_step", &amb_ik_options::max_step)
        .def_readwrite("max_iterations", &amb_ik_options::max_iterations);

    ::py::class_<amb_ik_result>(m, "IkResult")
        .def_readonly("iterations", &amb_ik_result::iterations)
        .def_readonly("position_error_m", &amb_ik_result::position_error_m)
        .def_readonly("rotation_error_rad", &amb_ik_result::rotation_error_rad);

    ::py::class_<amb_dh_row>(m, "DhRow", "a standard DH row; the reading adds to theta (revolute) or d (prismatic)")
        .def(::py::init([](const std::string &type, int robot_joint, double theta_rad, double d_m, double a_m,
                           double alpha_rad) {
                 return amb_dh_row{type_from(type), robot_joint, theta_rad, d_m, a_m, alpha_rad};
             }),
             ::py::arg("type"), ::py::arg("robot_joint"), ::py::arg("theta_rad"), ::py::arg("d_m"), ::py::arg("a_m"),
             ::py::arg("alpha_rad"))
        .def_property_readonly("type", [](const amb_dh_row &r) { return type_name(r.type); })
        .def_readonly("robot_joint", &amb_dh_row::robot_joint)
        .def_readonly("theta_rad", &amb_dh_row::theta_rad)
        .def_readonly("d_m", &amb_dh_row::d_m)
        .def_readonly("a_m", &amb_dh_row::a_m)
        .def_readonly("alpha_rad", &amb_dh_row::alpha_rad);

    ::py::class_<PyChain>(m, "Chain", "the arm as a zero-reference model in camera space (product of exponentials)")
        .def(::py::init<int>(), ::py::arg("max_joints"))
        .def("set", &PyChain::set, ::py::arg("joints"), ::py::arg("T_cam_hand_reference"))
        .def_property_readonly("joint_count", &PyChain::joint_count)
        .def_property_readonly("joints", &PyChain::joints)
        .def("forward", &PyChain::forward, ::py::arg("readings"))
        .def("axes", &PyChain::axes, ::py::arg("readings"))
        .def("inverse", &PyChain::inverse, ::py::arg("T_cam_target"), ::py::arg("lower"), ::py::arg("upper"),
             ::py::arg("initial"), ::py::arg("options") = amb_ik_options{0.01, 0.1, 1e-4, 1e-3, 0.2, 200},
             "damped least squares; returns (readings, converged, IkResult)")
        .def("to_dh", &PyChain::to_dh, "Mooring's conversion: (rows, base, tool)")
        .def("set_dh", &PyChain::set_dh, ::py::arg("rows"), ::py::arg("base"), ::py::arg("tool"));
}

}  // namespace amb::py
