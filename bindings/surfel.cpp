// surfel.cpp: Python face of the surfel model (Sec. 4.2.3.2).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <string>

#include "arrays.hpp"
#include "cloud.hpp"
#include "component.hpp"
#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

std::map<std::string, int> stats_out(const amb_surfel_merge_stats &s) {
    return {{"added", s.added}, {"replaced", s.replaced}, {"averaged", s.averaged}, {"ignored", s.ignored},
            {"removed", s.removed}};
}

class PySurfelModel {
public:
    explicit PySurfelModel(const amb_surfel_model_config &config)
        : model_(config, amb_surfel_model_check_config, amb_surfel_model_bytes_required, amb_surfel_model_init, "surfel model") {}

    std::map<std::string, int> start(const PyDepthCloud &cloud, const DoubleArray &T_cam_model) {
        return run(amb_surfel_model_start, cloud, T_cam_model);
    }
    std::map<std::string, int> merge(const PyDepthCloud &cloud, const DoubleArray &T_cam_model) {
        return run(amb_surfel_model_merge, cloud, T_cam_model);
    }

    void set(const ::py::array_t<float, ::py::array::c_style | ::py::array::forcecast> &positions,
             const ::py::array_t<float, ::py::array::c_style | ::py::array::forcecast> &normals,
             const ::py::array_t<float, ::py::array::c_style | ::py::array::forcecast> &radii, const ::py::object &colours,
             const ::py::object &confirmations) {
        const ::py::ssize_t n = positions.ndim() == 2 ? positions.shape(0) : -1;
        if (n < 0 || positions.shape(1) != 3 || normals.ndim() != 2 || normals.shape(0) != n || normals.shape(1) != 3)
            amb::py::invalid_argument("positions and normals must be (n, 3) arrays of the same n");
        if (radii.ndim() != 1 || radii.shape(0) != n) amb::py::invalid_argument("radii must have n elements");
        ::py::array_t<uint8_t, ::py::array::c_style | ::py::array::forcecast> c;
        ::py::array_t<int32_t, ::py::array::c_style | ::py::array::forcecast> k;
        if (!colours.is_none()) {
            c = colours.cast<decltype(c)>();
            if (c.ndim() != 2 || c.shape(0) != n || c.shape(1) != 3) amb::py::invalid_argument("colours must be (n, 3) uint8");
        }
        if (!confirmations.is_none()) {
            k = confirmations.cast<decltype(k)>();
            if (k.ndim() != 1 || k.shape(0) != n) amb::py::invalid_argument("confirmations must have n elements");
        }
        check(amb_surfel_model_set(model_.handle, static_cast<int32_t>(n), positions.data(), normals.data(), radii.data(),
                                   colours.is_none() ? nullptr : c.data(), confirmations.is_none() ? nullptr : k.data()),
              amb_surfel_model_last_error(model_.handle));
    }

    const amb_surfel_model *handle() const { return model_.handle; }
    std::size_t memory_bytes() const { return model_.bytes(); }

private:
    using Step = int (*)(amb_surfel_model *, const amb_cloud *, const double *, amb_surfel_merge_stats *);
    std::map<std::string, int> run(Step step, const PyDepthCloud &cloud, const DoubleArray &T_cam_model) {
        const auto t = transform_in(T_cam_model, "T_cam_model");
        amb_surfel_merge_stats stats{};
        int status;
        {
            ::py::gil_scoped_release release;
            status = step(model_.handle, cloud.handle(), t.data(), &stats);
        }
        check(status, amb_surfel_model_last_error(model_.handle));
        return stats_out(stats);
    }
    OwnedComponent<amb_surfel_model, amb_surfel_model_config> model_;
};

}  // namespace

void bind_surfel(::py::module_ &m) {
    ::py::class_<PySurfelModel>(m, "SurfelModel", "the fixed-capacity surfel model of the hand (Sec. 4.2.3.2)")
        .def(::py::init([](int capacity, int max_points, const amb_intrinsics &camera, double d_max_m, int confirm_count,
                           int confirm_merges, double max_normal_angle_rad) {
                 return new PySurfelModel(amb_surfel_model_config{capacity, max_points, camera, d_max_m, confirm_count,
                                                                  confirm_merges, max_normal_angle_rad});
             }),
             ::py::arg("capacity"), ::py::arg("max_points"), ::py::arg("camera"), ::py::arg("d_max_m") = 0.01,
             ::py::arg("confirm_count") = 0, ::py::arg("confirm_merges") = 0, ::py::arg("max_normal_angle_rad") = 0.0)
        .def("start", &PySurfelModel::start, ::py::arg("cloud"), ::py::arg("T_cam_model"),
             "empties the model and makes a surfel of every point (Eq. 4.8); returns the merge statistics")
        .def("merge", &PySurfelModel::merge, ::py::arg("cloud"), ::py::arg("T_cam_model"),
             "merges an aligned cloud by the d_max rules; returns the merge statistics")
        .def("set", &PySurfelModel::set, ::py::arg("positions"), ::py::arg("normals"), ::py::arg("radii"),
             ::py::arg("colours") = ::py::none(), ::py::arg("confirmations") = ::py::none())
        .def_property_readonly("count", [](const PySurfelModel &s) { return amb_surfel_model_count(s.handle()); })
        .def_property_readonly("positions", [](::py::object self) {
            const amb_surfel_model *s = self.cast<const PySurfelModel &>().handle();
            return rows_view(amb_surfel_model_positions(s), amb_surfel_model_count(s), 3, self);
        })
        .def_property_readonly("normals", [](::py::object self) {
            const amb_surfel_model *s = self.cast<const PySurfelModel &>().handle();
            return rows_view(amb_surfel_model_normals(s), amb_surfel_model_count(s), 3, self);
        })
        .def_property_readonly("radii", [](::py::object self) {
            const amb_surfel_model *s = self.cast<const PySurfelModel &>().handle();
            return rows_view(amb_surfel_model_radii(s), amb_surfel_model_count(s), 1, self);
        })
        .def_property_readonly("colours", [](::py::object self) {
            const amb_surfel_model *s = self.cast<const PySurfelModel &>().handle();
            return rows_view(amb_surfel_model_colours(s), amb_surfel_model_count(s), 3, self);
        })
        .def_property_readonly("confirmations", [](::py::object self) {
            const amb_surfel_model *s = self.cast<const PySurfelModel &>().handle();
            return rows_view(amb_surfel_model_confirmations(s), amb_surfel_model_count(s), 1, self);
        })
        .def_property_readonly("memory_bytes", &PySurfelModel::memory_bytes);
}

}  // namespace amb::py
