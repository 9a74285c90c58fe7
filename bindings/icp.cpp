// icp.cpp: Python face of the icp module: the step solvers and projective ICP (Sec. 4.2.3.1, Sec. 5.1.5).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "arrays.hpp"
#include "cloud.hpp"
#include "component.hpp"
#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

using FloatRows = ::py::array_t<float, ::py::array::c_style | ::py::array::forcecast>;

int32_t rows_of_three(const FloatRows &a, const char *name) {
    if (a.ndim() != 2 || a.shape(1) != 3) amb::py::invalid_argument(std::string(name) + " must be an (n, 3) array");
    return static_cast<int32_t>(a.shape(0));
}

int32_t matched_rows(const FloatRows &a, const FloatRows &b, const char *a_name, const char *b_name) {
    const int32_t n = rows_of_three(a, a_name);
    if (rows_of_three(b, b_name) != n)
        amb::py::invalid_argument(std::string(a_name) + " and " + b_name + " must have the same number of rows");
    return n;
}

struct IcpResult {
    DoubleArray T_cam_model;
    double residual_m;
    int inliers, visible, iterations;
    bool converged, lost;
    std::string status;
};

class PyProjectiveIcp {
public:
    explicit PyProjectiveIcp(const amb_icp_config &config)
        : icp_(config, amb_icp_check_config, amb_icp_bytes_required, amb_icp_init, "ICP") {}

    // Lost and not converged are results, not exceptions; bad arguments raise CoreError.
    IcpResult align(const FloatRows &positions, const FloatRows &normals, const PyDepthCloud &frame,
                    const DoubleArray &T_guess) {
        const int32_t n = matched_rows(positions, normals, "positions", "normals");
        const amb_oriented_points model{positions.data(), normals.data(), n};
        const auto guess = transform_in(T_guess, "T_guess");
        amb_icp_result result{};
        int status;
        {
            ::py::gil_scoped_release release;
            status = amb_icp_align(icp_.handle, &model, frame.handle(), guess.data(), &result);
        }
        if (status != AMB_OK && status != AMB_E_LOST && status != AMB_E_NOT_CONVERGED)
            check(status, amb_icp_last_error(icp_.handle));
        return {transform_out(result.T_cam_model), result.residual_m, result.inliers, result.visible,
                result.iterations, result.converged != 0, result.lost != 0, amb_status_name(status)};
    }
    std::size_t memory_bytes() const { return icp_.bytes(); }

private:
    OwnedComponent<amb_icp, amb_icp_config> icp_;
};

DoubleArray point_to_point_step(const FloatRows &source, const FloatRows &target) {
    const int32_t n = matched_rows(source, target, "source", "target");
    double t[16];
    check(amb_icp_point_to_point_step(source.data(), target.data(), n, t),
          "point_to_point_step needs at least 3 pairs that are not collinear");
    return transform_out(t);
}

DoubleArray point_to_plane_step(const FloatRows &source, const FloatRows &target, const FloatRows &normals) {
    const int32_t n = matched_rows(source, target, "source", "target");
    matched_rows(target, normals, "target", "target_normals");
    double t[16];
    check(amb_icp_point_to_plane_step(source.data(), target.data(), normals.data(), n, t),
          "point_to_plane_step needs at least 6 pairs that constrain every motion");
    return transform_out(t);
}

}  // namespace

void bind_icp(::py::module_ &m) {
    m.def("point_to_point_step", &point_to_point_step, ::py::arg("source"), ::py::arg("target"),
          "Eq. 5.2: the rigid T (4x4) minimising sum |T source_i - target_i|^2");
    m.def("point_to_plane_step", &point_to_plane_step, ::py::arg("source"), ::py::arg("target"),
          ::py::arg("target_normals"), "Eq. 4.9, linearised (Low 2004): one step minimising sum ((T s - d) . n)^2");

    ::py::class_<IcpResult>(m, "IcpResult", "the outcome of ProjectiveIcp.align")
        .def_readonly("T_cam_model", &IcpResult::T_cam_model)
        .def_readonly("residual_m", &IcpResult::residual_m)
        .def_readonly("inliers", &IcpResult::inliers)
        .def_readonly("visible", &IcpResult::visible)
        .def_readonly("iterations", &IcpResult::iterations)
        .def_readonly("converged", &IcpResult::converged)
        .def_readonly("lost", &IcpResult::lost)
        .def_readonly("status", &IcpResult::status);

    ::py::class_<PyProjectiveIcp>(m, "ProjectiveIcp", "projective-association point-to-plane ICP (Sec. 4.2.3.1)")
        .def(::py::init([](int max_points, const amb_intrinsics &camera, int max_iterations, double max_distance_m,
                           double max_normal_angle_rad, double converged_rotation_rad, double converged_translation_m,
                           int min_inliers, double min_inlier_fraction, bool subpixel_matching, bool model_normals,
                           int coarse_stride, double fine_max_distance_m) {
                 return new PyProjectiveIcp(amb_icp_config{max_points, camera, max_iterations, max_distance_m,
                                                           max_normal_angle_rad, converged_rotation_rad,
                                                           converged_translation_m, min_inliers, min_inlier_fraction,
                                                           subpixel_matching, model_normals, coarse_stride,
                                                           fine_max_distance_m});
             }),
             ::py::arg("max_points"), ::py::arg("camera"), ::py::arg("max_iterations") = 30,
             ::py::arg("max_distance_m") = 0.02, ::py::arg("max_normal_angle_rad") = 0.7854,
             ::py::arg("converged_rotation_rad") = 1e-4, ::py::arg("converged_translation_m") = 2e-5,
             ::py::arg("min_inliers") = 100, ::py::arg("min_inlier_fraction") = 0.2,
             ::py::arg("subpixel_matching") = true, ::py::arg("model_normals") = true, ::py::arg("coarse_stride") = 4,
             ::py::arg("fine_max_distance_m") = 0.0)
        .def("align", &PyProjectiveIcp::align, ::py::arg("positions"), ::py::arg("normals"), ::py::arg("frame"),
             ::py::arg("T_guess"), "aligns the model (points and normals, model frame) with the frame's cloud")
        .def_property_readonly("memory_bytes", &PyProjectiveIcp::memory_bytes);
}

}  // namespace amb::py
