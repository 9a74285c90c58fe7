// component_memory.hpp: libcore components in aligned heap memory for tests, with the configurations the
// hand-model tests share (the Kinect, d_max = 10 mm, ...).
#pragma once

#include <cstdlib>
#include <memory>

#include "amb/amb.h"
#include "synthetic_depth.hpp"

namespace amb::test {

struct FreeMemory {
    void operator()(void *p) const { std::free(p); }
};

// A component of handle type H created from config C: check_config, bytes_required and init in one go.
template <class H>
struct Component {
    std::unique_ptr<void, FreeMemory> memory;
    std::size_t bytes = 0;
    H *handle = nullptr;
    int status = AMB_E_STATE;
    H *operator->() const { return handle; }
    operator H *() const { return handle; }
};

template <class H, class C>
Component<H> create(const C &config, std::size_t (*bytes_required)(const C *), int (*init)(void *, std::size_t, const C *, H **)) {
    Component<H> c;
    c.bytes = bytes_required(&config);
    c.memory.reset(std::aligned_alloc(AMB_ALIGNMENT, (c.bytes + AMB_ALIGNMENT - 1) / AMB_ALIGNMENT * AMB_ALIGNMENT + AMB_ALIGNMENT));
    c.status = init(c.memory.get(), c.bytes, &config, &c.handle);
    return c;
}

inline amb_cloud_config hand_cloud_config() {
    amb_cloud_config c{};
    c.max_points = 640 * 480;
    c.camera = kinect_camera();
    c.min_depth_m = 0.4;
    c.max_depth_m = 4.0;
    c.max_depth_step_m = 0.02;
    c.erosion_radius_px = 2;
    c.normal_smoothing_px = 2;
    return c;
}

inline amb_icp_config hand_icp_config() {
    amb_icp_config c{};
    c.max_points = 640 * 480;
    c.camera = kinect_camera();
    c.max_iterations = 30;
    c.max_distance_m = 0.02;
    c.max_normal_angle_rad = 45.0 * M_PI / 180.0;
    c.converged_rotation_rad = 1e-4;
    c.converged_translation_m = 2e-5;
    c.min_inliers = 100;
    c.min_inlier_fraction = 0.2;
    c.subpixel_matching = 1;
    c.model_normals = 1;
    c.coarse_stride = 4;
    return c;
}

inline amb_surfel_model_config hand_surfel_config(int capacity) {
    amb_surfel_model_config c{};
    c.capacity = capacity;
    c.max_points = 640 * 480;
    c.camera = kinect_camera();
    c.d_max_m = 0.01;
    return c;
}

inline Component<amb_cloud> make_cloud(const amb_cloud_config &c = hand_cloud_config()) {
    return create<amb_cloud>(c, amb_cloud_bytes_required, amb_cloud_init);
}
inline Component<amb_icp> make_icp(const amb_icp_config &c = hand_icp_config()) {
    return create<amb_icp>(c, amb_icp_bytes_required, amb_icp_init);
}
inline Component<amb_surfel_model> make_surfel_model(const amb_surfel_model_config &c) {
    return create<amb_surfel_model>(c, amb_surfel_model_bytes_required, amb_surfel_model_init);
}

// Row-major 4x4 as the C ABI carries transforms.
struct RowMajor {
    explicit RowMajor(const Eigen::Isometry3d &t) {
        Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> view(m);
        view = t.matrix();
    }
    explicit RowMajor(const double *from) { for (int i = 0; i < 16; ++i) m[i] = from[i]; }
    Eigen::Isometry3d isometry() const {
        return Eigen::Isometry3d(Eigen::Matrix4d(Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(m)));
    }
    double m[16];
};

inline double rotation_error_deg(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b) {
    return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180.0 / M_PI;
}
inline double translation_error_m(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b) {
    return (a.translation() - b.translation()).norm();
}

}  // namespace amb::test
