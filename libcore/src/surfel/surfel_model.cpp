// surfel_model.cpp: the surfel model's memory, loading and Eq. 4.8.
#include "amb/surfel/surfel_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace amb {

float surfel_radius(float depth_m, float normal_dot_axis, float focal_px) {
    // Eq. 4.8: surfel radius covers one pixel where it is seen.
    return depth_m / (std::sqrt(2.0f) * focal_px * std::max(normal_dot_axis, 0.25f));
}

int SurfelModel::check_config(const Config &c, ErrorText &why) {
    if (c.capacity <= 0) return why.fail(AMB_E_INVALID_ARGUMENT, "capacity %d must be > 0", c.capacity);
    if (c.max_points <= 0) return why.fail(AMB_E_INVALID_ARGUMENT, "max_points %d must be > 0", c.max_points);
    if (c.camera.width <= 0 || c.camera.height <= 0 || !(c.camera.fx > 0) || !(c.camera.fy > 0) ||
        !std::isfinite(c.camera.cx) || !std::isfinite(c.camera.cy))
        return why.fail(AMB_E_INVALID_ARGUMENT, "camera %dx%d fx=%g fy=%g is not a usable pinhole camera",
                        c.camera.width, c.camera.height, c.camera.fx, c.camera.fy);
    if (!(c.d_max_m > 0) || !std::isfinite(c.d_max_m))
        return why.fail(AMB_E_INVALID_ARGUMENT, "d_max_m %g must be > 0", c.d_max_m);
    if (!(c.max_normal_angle_rad >= 0) || !(c.max_normal_angle_rad <= 3.14159265358979323846))
        return why.fail(AMB_E_INVALID_ARGUMENT, "max_normal_angle_rad %g must be in [0, pi]", c.max_normal_angle_rad);
    if (c.confirm_count < 0) return why.fail(AMB_E_INVALID_ARGUMENT, "confirm_count %d must be >= 0", c.confirm_count);
    if (c.confirm_count > 0 && c.confirm_merges < 1)
        return why.fail(AMB_E_INVALID_ARGUMENT, "confirm_merges %d must be >= 1 when confirm_count is set",
                        c.confirm_merges);
    return AMB_OK;
}

void SurfelModel::lay_out(MemoryLayout &layout, const Config &c, SurfelModel *self) {
    const std::size_t m = static_cast<std::size_t>(c.capacity), n = static_cast<std::size_t>(c.max_points);
    float *positions = layout.take<float>(3 * m);
    float *normals = layout.take<float>(3 * m);
    float *radii = layout.take<float>(m);
    std::uint8_t *colours = layout.take<std::uint8_t>(3 * m);
    std::int32_t *confirmations = layout.take<std::int32_t>(m);
    std::int32_t *created_at = layout.take<std::int32_t>(m);
    float *colour_view = layout.take<float>(m);
    float *place_positions = layout.take<float>(3 * m);
    float *place_normals = layout.take<float>(3 * m);
    std::int32_t *stayed_votes = layout.take<std::int32_t>(m);
    std::int32_t *followed_votes = layout.take<std::int32_t>(m);
    float *nearest_depth = layout.take<float>(n);
    std::int32_t *surfel_of_point = layout.take<std::int32_t>(n);
    if (!self) return;
    self->positions_ = positions;
    self->normals_ = normals;
    self->radii_ = radii;
    self->colours_ = colours;
    self->confirmations_ = confirmations;
    self->created_at_ = created_at;
    self->colour_view_ = colour_view;
    self->place_positions_ = place_positions;
    self->place_normals_ = place_normals;
    self->stayed_votes_ = stayed_votes;
    self->followed_votes_ = followed_votes;
    self->nearest_depth_ = nearest_depth;
    self->surfel_of_point_ = surfel_of_point;
}

int SurfelModel::set(std::int32_t count, const float *positions, const float *normals, const float *radii,
                     const std::uint8_t *colours, const std::int32_t *confirmations) {
    if (count < 0 || count > config_.capacity)
        return error_.fail(count < 0 ? AMB_E_INVALID_ARGUMENT : AMB_E_CAPACITY, "%d surfels for a capacity of %d",
                           count, config_.capacity);
    if (count > 0 && (!positions || !normals || !radii))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "positions, normals and radii are required");
    for (std::int32_t i = 0; i < count; ++i) {
        const Eigen::Map<const Eigen::Vector3f> p(positions + 3 * i), n(normals + 3 * i);
        if (!p.allFinite()) return error_.fail(AMB_E_INVALID_ARGUMENT, "surfel %d has a position that is not finite", i);
        if (!(std::abs(n.norm() - 1.0f) < 1e-3f))
            return error_.fail(AMB_E_INVALID_ARGUMENT, "surfel %d has a normal of length %g, not 1", i, n.norm());
        if (!(radii[i] > 0.0f) || !std::isfinite(radii[i]))
            return error_.fail(AMB_E_INVALID_ARGUMENT, "surfel %d has radius %g, must be > 0", i, radii[i]);
        if (confirmations && confirmations[i] < 1)
            return error_.fail(AMB_E_INVALID_ARGUMENT, "surfel %d has %d confirmations, must be >= 1", i,
                               confirmations[i]);
    }
    const std::size_t n = static_cast<std::size_t>(count);
    std::memcpy(positions_, positions, 3 * n * sizeof(float));
    std::memcpy(normals_, normals, 3 * n * sizeof(float));
    std::memcpy(radii_, radii, n * sizeof(float));
    std::memcpy(place_positions_, positions, 3 * n * sizeof(float));  // placed as if seen at the identity pose
    std::memcpy(place_normals_, normals, 3 * n * sizeof(float));
    for (std::size_t i = 0; i < n; ++i) {
        for (int c = 0; c < 3; ++c) colours_[3 * i + c] = colours ? colours[3 * i + c] : 0;
        confirmations_[i] = confirmations ? confirmations[i] : 1;
        created_at_[i] = 0;
        colour_view_[i] = 0.0f;
        stayed_votes_[i] = followed_votes_[i] = 0;
    }
    count_ = count;
    merges_ = 0;
    error_.clear();
    return AMB_OK;
}

}  // namespace amb
