// cloud.hpp: the Python DepthCloud, shared by the bindings of the modules that read clouds (icp, surfel).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include "amb/amb.h"
#include "component.hpp"

namespace amb::py {

class PyDepthCloud {
public:
    explicit PyDepthCloud(const amb_cloud_config &config);

    // depth: uint16 (height, width) millimetres; rgb: None or uint8 (height, width, 3); box: None or a
    // CloudBox. Returns the number of points.
    int from_frame(const ::pybind11::array_t<uint16_t, ::pybind11::array::c_style> &depth, const ::pybind11::object &rgb,
                   const ::pybind11::object &box);
    double depth_quantile(const ::pybind11::array_t<uint16_t, ::pybind11::array::c_style> &depth,
                          const amb_pixel_rect &rect, double fraction);

    const amb_cloud *handle() const { return cloud_.handle; }
    const amb_cloud_config &config() const { return cloud_.config; }
    std::size_t memory_bytes() const { return cloud_.bytes(); }

private:
    OwnedComponent<amb_cloud, amb_cloud_config> cloud_;
};

// A read-only view of n rows of `columns` values of T owned by `owner` (no copy).
template <class T>
::pybind11::array rows_view(const T *data, int32_t n, int columns, const ::pybind11::object &owner) {
    std::vector<::pybind11::ssize_t> shape{static_cast<::pybind11::ssize_t>(n)};
    if (columns > 1) shape.push_back(columns);
    return ::pybind11::array_t<T>(shape, data, owner);
}

}  // namespace amb::py
