// box_model.cpp: the box model's memory, its outline and its colour samples (Sec. 6.4.1, 6.4.4).
#include "amb/box/box_model.hpp"

#include <cmath>

#include "amb/box/polygon.hpp"

namespace amb {
namespace {

double point_distance(const double *a, const double *b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

}  // namespace

int BoxModel::check_config(const Config &c, ErrorText &why) {
    if (c.max_edge_points < 3) return why.fail(AMB_E_INVALID_ARGUMENT, "max_edge_points %d must be >= 3", c.max_edge_points);
    if (c.max_hinges < 0 || c.max_hinges > AMB_BOX_MAX_HINGES)
        return why.fail(AMB_E_INVALID_ARGUMENT, "max_hinges %d must be in [0, %d]", c.max_hinges, AMB_BOX_MAX_HINGES);
    if (c.max_interior_samples < 1)
        return why.fail(AMB_E_INVALID_ARGUMENT, "max_interior_samples %d must be >= 1", c.max_interior_samples);
    if (!(c.exterior_sample_distance_m > 0) || !std::isfinite(c.exterior_sample_distance_m))
        return why.fail(AMB_E_INVALID_ARGUMENT, "exterior_sample_distance_m %g must be > 0", c.exterior_sample_distance_m);
    return AMB_OK;
}

void BoxModel::lay_out(MemoryLayout &layout, const Config &c, BoxModel *self) {
    const std::size_t n = static_cast<std::size_t>(c.max_edge_points), m = static_cast<std::size_t>(c.max_interior_samples);
    double *flat_xy = layout.take<double>(2 * n);
    double *flat_normals = layout.take<double>(2 * n);
    std::int32_t *edge_faces = layout.take<std::int32_t>(n);
    double *local_xy = layout.take<double>(2 * n);
    double *local_normals = layout.take<double>(2 * n);
    double *exterior = layout.take<double>(2 * n);
    double *interior_flat = layout.take<double>(2 * m);
    double *interior_local = layout.take<double>(2 * m);
    std::int32_t *interior_faces = layout.take<std::int32_t>(m);
    if (!self) return;
    self->flat_xy_ = flat_xy;
    self->flat_normals_ = flat_normals;
    self->edge_faces_ = edge_faces;
    self->local_xy_ = local_xy;
    self->local_normals_ = local_normals;
    self->exterior_local_xy_ = exterior;
    self->interior_flat_xy_ = interior_flat;
    self->interior_local_xy_ = interior_local;
    self->interior_faces_ = interior_faces;
}

int BoxModel::check_outline(const double *xy, std::int32_t count) {
    if (!xy) return error_.fail(AMB_E_INVALID_ARGUMENT, "outline points are NULL");
    if (count < 3) return error_.fail(AMB_E_INVALID_ARGUMENT, "an outline needs >= 3 points, got %d", count);
    if (count > config_.max_edge_points)
        return error_.fail(AMB_E_CAPACITY, "%d outline points exceed max_edge_points %d", count, config_.max_edge_points);
    for (std::int32_t i = 0; i < 2 * count; ++i)
        if (!std::isfinite(xy[i])) return error_.fail(AMB_E_INVALID_ARGUMENT, "outline point %d is not finite", i / 2);
    for (std::int32_t i = 0; i < count; ++i)
        if (point_distance(xy + 2 * i, xy + 2 * ((i + 1) % count)) == 0.0)
            return error_.fail(AMB_E_INVALID_ARGUMENT, "outline points %d and %d coincide", i, (i + 1) % count);
    const double area = signed_area(xy, count);
    if (!(area < 0))
        return error_.fail(AMB_E_INVALID_ARGUMENT,
                           "the outline runs counter-clockwise (signed area %g m^2); list it clockwise seen from above", area);
    // A simple polygon: edges that are not neighbours never meet.
    for (std::int32_t i = 0; i < count; ++i)
        for (std::int32_t j = i + 2; j < count; ++j) {
            if (i == 0 && j == count - 1) continue;
            if (segments_meet(xy + 2 * i, xy + 2 * ((i + 1) % count), xy + 2 * j, xy + 2 * ((j + 1) % count)))
                return error_.fail(AMB_E_INVALID_ARGUMENT, "the outline crosses itself: edges from points %d and %d meet", i, j);
        }
    return AMB_OK;
}

int BoxModel::set_outline(const double *xy, std::int32_t count, double *centre_xy) {
    if (int status = check_outline(xy, count); status != AMB_OK) return status;
    // Sec. 6.4.1: the mean of the edge points is the origin of the box frame.
    double mean_x = 0.0, mean_y = 0.0;
    for (std::int32_t i = 0; i < count; ++i) {
        mean_x += xy[2 * i];
        mean_y += xy[2 * i + 1];
    }
    mean_x /= count;
    mean_y /= count;
    edge_count_ = count;
    radius_m_ = 0.0;
    for (std::int32_t i = 0; i < count; ++i) {
        flat_xy_[2 * i] = xy[2 * i] - mean_x;
        flat_xy_[2 * i + 1] = xy[2 * i + 1] - mean_y;
        radius_m_ = std::fmax(radius_m_, std::hypot(flat_xy_[2 * i], flat_xy_[2 * i + 1]));
    }
    // Sec. 6.4.4: a normal is perpendicular to the direction between the neighbouring edge points; going
    // clockwise the outside is on the left.
    for (std::int32_t i = 0; i < count; ++i) {
        const double *before = flat_xy_ + 2 * ((i + count - 1) % count), *after = flat_xy_ + 2 * ((i + 1) % count);
        const double dx = after[0] - before[0], dy = after[1] - before[1], length = std::hypot(dx, dy);
        flat_normals_[2 * i] = -dy / length;
        flat_normals_[2 * i + 1] = dx / length;
    }
    if (centre_xy) {
        centre_xy[0] = mean_x;
        centre_xy[1] = mean_y;
    }
    hinge_count_ = 0;
    place_interior_samples();
    build_faces();
    to_face_coordinates();
    error_.clear();
    return AMB_OK;
}

void BoxModel::place_interior_samples() {
    double low_x = flat_xy_[0], high_x = low_x, low_y = flat_xy_[1], high_y = low_y;
    for (std::int32_t i = 1; i < edge_count_; ++i) {
        low_x = std::fmin(low_x, flat_xy_[2 * i]);
        high_x = std::fmax(high_x, flat_xy_[2 * i]);
        low_y = std::fmin(low_y, flat_xy_[2 * i + 1]);
        high_y = std::fmax(high_y, flat_xy_[2 * i + 1]);
    }
    // A square grid with one sample per max_interior_samples-th of the area, coarsened until it fits.
    double spacing = std::sqrt(-signed_area(flat_xy_, edge_count_) / config_.max_interior_samples);
    for (;; spacing *= 1.05) {
        const std::int32_t columns = static_cast<std::int32_t>((high_x - low_x) / spacing) + 1;
        const std::int32_t rows = static_cast<std::int32_t>((high_y - low_y) / spacing) + 1;
        const double x0 = 0.5 * (low_x + high_x) - 0.5 * (columns - 1) * spacing;
        const double y0 = 0.5 * (low_y + high_y) - 0.5 * (rows - 1) * spacing;
        std::int32_t inside = 0;
        for (std::int32_t r = 0; r < rows; ++r)
            for (std::int32_t c = 0; c < columns; ++c)
                inside += polygon_contains(flat_xy_, edge_count_, x0 + c * spacing, y0 + r * spacing);
        if (inside > config_.max_interior_samples) continue;
        interior_count_ = 0;
        for (std::int32_t r = 0; r < rows; ++r)
            for (std::int32_t c = 0; c < columns; ++c) {
                const double x = x0 + c * spacing, y = y0 + r * spacing;
                if (!polygon_contains(flat_xy_, edge_count_, x, y)) continue;
                interior_flat_xy_[2 * interior_count_] = x;
                interior_flat_xy_[2 * interior_count_ + 1] = y;
                ++interior_count_;
            }
        return;
    }
}

}  // namespace amb
