// registration.cpp: Python face of firmware_host's registration: kd-tree ICP for unorganised clouds
// (Sec. 5.1.5) and point clouds and surfel models as PLY files.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <tuple>

#include "arrays.hpp"
#include "kdtree_icp.hpp"
#include "point_cloud_ply.hpp"
#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

using FloatArray = ::py::array_t<float, ::py::array::c_style | ::py::array::forcecast>;

std::vector<float> rows_in(const FloatArray &a, int columns, const char *name) {
    if (a.ndim() != 2 || a.shape(1) != columns)
        amb::py::invalid_argument(std::string(name) + " must be an (n, " + std::to_string(columns) + ") array");
    return std::vector<float>(a.data(), a.data() + a.size());
}

template <class T>
::py::array rows_out(const std::vector<T> &values, int columns) {
    std::vector<::py::ssize_t> shape{static_cast<::py::ssize_t>(values.size() / columns)};
    if (columns > 1) shape.push_back(columns);
    ::py::array_t<T> out(shape);
    std::copy(values.begin(), values.end(), out.mutable_data());
    return out;
}

host::PointCloud cloud_in(const FloatArray &points, const ::py::object &normals, const char *name) {
    host::PointCloud cloud;
    cloud.points = rows_in(points, 3, name);
    if (!normals.is_none()) cloud.normals = rows_in(normals.cast<FloatArray>(), 3, "normals");
    return cloud;
}

::py::dict register_clouds(const FloatArray &source, const FloatArray &target, const DoubleArray &T_init,
                           const std::string &method, const std::string &loss, const ::py::object &max_distance_m,
                           const ::py::object &min_distance_m, int max_iterations, const ::py::object &target_normals) {
    host::KdTreeIcpOptions options;
    if (method == "point-to-plane") options.method = host::IcpMethod::point_to_plane;
    else if (method == "point-to-point") options.method = host::IcpMethod::point_to_point;
    else amb::py::invalid_argument("method must be 'point-to-plane' or 'point-to-point', not '" + method + "'");
    if (loss == "tukey") options.loss = host::RobustLoss::tukey;
    else if (loss == "none") options.loss = host::RobustLoss::none;
    else amb::py::invalid_argument("loss must be 'tukey' or 'none', not '" + loss + "'");
    for (const auto &[value, gate, name] : {std::tuple{&max_distance_m, &options.max_distance_m, "max_distance_m"},
                                            std::tuple{&min_distance_m, &options.min_distance_m, "min_distance_m"}}) {
        if (value->is_none()) continue;
        *gate = value->cast<double>();
        if (!(*gate > 0) || !std::isfinite(*gate)) amb::py::invalid_argument(std::string(name) + " must be a positive number of metres or None");
    }
    options.max_iterations = max_iterations;
    const auto init = transform_in(T_init, "T_init");
    host::KdTreeIcp icp(options);
    const host::PointCloud source_cloud = cloud_in(source, ::py::none(), "source"), target_cloud = cloud_in(target, target_normals, "target");
    host::RegistrationResult result;
    {
        ::py::gil_scoped_release release;
        raise(icp.set_target(target_cloud));
        raise(icp.align(source_cloud, Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(init.data()), result));
    }
    double transform[16];
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> row_major(transform);
    row_major = result.T_target_source;
    ::py::dict out;
    out["transform"] = transform_out(transform);
    out["residual"] = result.residual_m;
    out["inlier_fraction"] = result.inlier_fraction;
    out["iterations"] = result.iterations;
    out["converged"] = result.converged;
    out["point_spacing_m"] = result.point_spacing_m;
    out["gates_m"] = result.gates_m;
    out["source_points_invalid"] = result.source_points_invalid;
    out["target_points_invalid"] = icp.target_points_invalid();
    return out;
}

}  // namespace

void bind_registration(::py::module_ &m) {
    m.def("register_clouds", &register_clouds, ::py::arg("source"), ::py::arg("target"), ::py::arg("T_init"),
          ::py::arg("method") = "point-to-plane", ::py::arg("loss") = "tukey", ::py::arg("max_distance_m") = ::py::none(),
          ::py::arg("min_distance_m") = ::py::none(), ::py::arg("max_iterations") = 30, ::py::arg("target_normals") = ::py::none(),
          "kd-tree ICP (Eq. 5.2 or point-to-plane) over gates halving from max_distance_m to min_distance_m (None: 32 and 2 "
          "times the target's point spacing), Tukey-weighted unless loss='none': the transform mapping source points into "
          "the target's frame");
    m.def("read_point_cloud_ply", [](const std::string &path) {
        host::PointCloud cloud;
        raise(host::read_point_cloud_ply(path, cloud));
        return ::py::make_tuple(rows_out(cloud.points, 3),
                                cloud.normals.empty() ? ::py::object(::py::none()) : ::py::object(rows_out(cloud.normals, 3)));
    }, ::py::arg("path"), "(points, normals or None) of a PLY file's vertices");
    m.def("write_surfel_ply", [](const std::string &path, const FloatArray &positions, const FloatArray &normals,
                                 const FloatArray &radii, const ::py::array_t<uint8_t, ::py::array::c_style | ::py::array::forcecast> &colours,
                                 const ::py::array_t<int32_t, ::py::array::c_style | ::py::array::forcecast> &confirmations) {
        host::SurfelModelData model;
        model.positions = rows_in(positions, 3, "positions");
        model.normals = rows_in(normals, 3, "normals");
        model.radii.assign(radii.data(), radii.data() + radii.size());
        model.colours.assign(colours.data(), colours.data() + colours.size());
        model.confirmations.assign(confirmations.data(), confirmations.data() + confirmations.size());
        raise(host::write_surfel_ply(path, model));
    }, ::py::arg("path"), ::py::arg("positions"), ::py::arg("normals"), ::py::arg("radii"), ::py::arg("colours"),
       ::py::arg("confirmations"), "writes a surfel model as binary PLY, atomically");
    m.def("read_surfel_ply", [](const std::string &path) {
        host::SurfelModelData model;
        raise(host::read_surfel_ply(path, model));
        ::py::dict out;
        out["positions"] = rows_out(model.positions, 3);
        out["normals"] = rows_out(model.normals, 3);
        out["radii"] = rows_out(model.radii, 1);
        out["colours"] = rows_out(model.colours, 3);
        out["confirmations"] = rows_out(model.confirmations, 1);
        return out;
    }, ::py::arg("path"), "a surfel model PLY as arrays (positions, normals, radii, colours, confirmations)");
}

}  // namespace amb::py
