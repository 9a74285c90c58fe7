// edge_fit.cpp: Eq. 6.6, the search along each projected edge normal for the nearest edge pixel.
#include "amb/box/edge_fit.hpp"

#include <cmath>

#include "amb/box/projection.hpp"

namespace amb {
namespace {

// Projected normals shorter than this (pixels per metre) look along the viewing ray: nothing to match.
constexpr double kMinNormalPxPerM = 1e-6;

struct Search {
    bool found = false;
    double distance_px = 0.0;  // of the edge pixel's centre from the point, along the normal
    std::int32_t pixel = 0;
};

// The first edge pixel of those the ray from (u, v) along the unit direction (nu, nv) passes through for
// reach pixels, visiting every pixel it crosses (Amanatides and Woo 1987), so that no thin diagonal edge
// slips between two steps.
Search first_edge_along(const BoxImages &images, double u, double v, double nu, double nv, double reach) {
    Search s;
    std::int32_t x = static_cast<std::int32_t>(std::floor(u + 0.5)), y = static_cast<std::int32_t>(std::floor(v + 0.5));
    const std::int32_t step_x = nu > 0 ? 1 : -1, step_y = nv > 0 ? 1 : -1;
    // The ray parameter at which it crosses the next pixel border in x and in y, and between borders.
    double next_x = nu != 0.0 ? (x + 0.5 * step_x - u) / nu : HUGE_VAL, next_y = nv != 0.0 ? (y + 0.5 * step_y - v) / nv : HUGE_VAL;
    const double across_x = nu != 0.0 ? 1.0 / std::fabs(nu) : HUGE_VAL, across_y = nv != 0.0 ? 1.0 / std::fabs(nv) : HUGE_VAL;
    for (double t = 0.0; t <= reach;) {
        if (x >= 0 && y >= 0 && x < images.width && y < images.height && images.edges[y * images.stride + x]) {
            s.found = true;
            s.distance_px = std::fabs((x - u) * nu + (y - v) * nv);
            s.pixel = y * images.stride + x;
            return s;
        }
        if (next_x < next_y) {
            t = next_x;
            next_x += across_x;
            x += step_x;
        } else {
            t = next_y;
            next_y += across_y;
            y += step_y;
        }
    }
    return s;
}

// The nearer of the first edge pixels on either side of the point along its normal, within reach.
Search nearest_edge(const BoxImages &images, double u, double v, double nu, double nv, double reach) {
    const Search outwards = first_edge_along(images, u, v, nu, nv, reach);
    Search inwards = first_edge_along(images, u, v, -nu, -nv, outwards.found ? outwards.distance_px : reach);
    if (!inwards.found || (outwards.found && outwards.distance_px <= inwards.distance_px)) return outwards;
    inwards.distance_px = -inwards.distance_px;
    return inwards;
}

double length_of(double x, double y) { return std::sqrt(x * x + y * y); }  // std::hypot guards overflow, slowly

double gradient_magnitude(const BoxImages &images, std::int32_t x, std::int32_t y) {
    const std::int32_t at = y * images.stride + x;
    return length_of(images.gradient_x[at], images.gradient_y[at]);
}

// The step (-1, 0 or +1) along one axis towards the pixel neighbouring in the direction of unit n.
std::int32_t neighbour_step(double n) { return (n > 0.5) - (n < -0.5); }

// Beyond the thesis: the edge's position across the found pixel, from a parabola through the gradient
// magnitudes of the pixel and its two neighbours along the normal; d_i then follows the image smoothly
// instead of in whole pixels. Returns the signed distance along the normal.
double subpixel_distance(const BoxImages &images, const Search &s, double u, double v, double nu, double nv) {
    const std::int32_t x = s.pixel % images.stride, y = s.pixel / images.stride;
    const std::int32_t dx = neighbour_step(nu), dy = neighbour_step(nv);
    const double at_pixel = (x - u) * nu + (y - v) * nv;
    if (x - dx < 0 || x + dx < 0 || y - dy < 0 || y + dy < 0 || x - dx >= images.width || x + dx >= images.width ||
        y - dy >= images.height || y + dy >= images.height)
        return at_pixel;
    const double before = gradient_magnitude(images, x - dx, y - dy), here = gradient_magnitude(images, x, y);
    const double after = gradient_magnitude(images, x + dx, y + dy);
    const double curvature = before - 2.0 * here + after;
    if (!(curvature < 0.0)) return at_pixel;
    const double offset = std::fmax(-0.5, std::fmin(0.5, 0.5 * (before - after) / curvature));
    return at_pixel + offset * (dx * nu + dy * nv);
}

}  // namespace

EdgeFit edge_fit(const BoxModel &model, const Eigen::Matrix4d *face_poses, const BoxImages &images,
                 double search_distance_m, bool subpixel, std::int32_t stride, amb_box_edge_match *matches) {
    const double *points = model.local_edge_points(), *normals = model.local_edge_normals();
    const std::int32_t *faces = model.edge_point_faces();
    FacePlane planes[BoxModel::kMaxFaces];
    for (std::int32_t f = 0; f < model.face_count(); ++f) planes[f] = FacePlane::of(face_poses[f]);
    double sum = 0.0;
    EdgeFit result;
    for (std::int32_t i = 0; i < model.edge_point_count(); i += stride) {
        amb_box_edge_match match{};
        ProjectedPoint p;
        std::int32_t pixel;
        const FacePlane &plane = planes[faces[i]];
        // Eq. 6.2-6.3: the edge point in the image.
        if (plane.project(images.camera, points[2 * i], points[2 * i + 1], p) && images.pixel_at(p.u, p.v, pixel)) {
            ++result.seen;
            match.visible = 1;
            match.u = p.u;
            match.v = p.v;
            // n'_i: the normal of the projected outline, perpendicular to the image of the tangent (a tilted
            // face's projected normal is not) on the side of the image of the outward normal.
            const double nx = normals[2 * i], ny = normals[2 * i + 1];
            const Eigen::Vector2d outward = plane.image_direction(images.camera, p, nx, ny);
            const Eigen::Vector2d along = plane.image_direction(images.camera, p, ny, -nx);
            Eigen::Vector2d normal(-along.y(), along.x());
            if (normal.dot(outward) < 0) normal = -normal;
            const double length = length_of(normal.x(), normal.y()), outward_length = length_of(outward.x(), outward.y());
            if (length > kMinNormalPxPerM && outward_length > kMinNormalPxPerM) {
                normal /= length;
                // D_i: the search distance in model space, seen at this point along its normal.
                const double reach = outward_length * search_distance_m;
                Search s = nearest_edge(images, p.u, p.v, normal.x(), normal.y(), reach);
                if (s.found && subpixel) s.distance_px = subpixel_distance(images, s, p.u, p.v, normal.x(), normal.y());
                match.normal_u = normal.x();
                match.normal_v = normal.y();
                match.search_px = reach;
                if (s.found) {
                    const double gx = images.gradient_x[s.pixel], gy = images.gradient_y[s.pixel];
                    const double g = length_of(gx, gy);
                    // Eq. 6.6: |(1 - |d_i| / D_i) n'^T o_i|, o_i the unit normal of the edge pixel.
                    const double alignment = g > 0.0 ? (normal.x() * gx + normal.y() * gy) / g : 0.0;
                    match.score = std::fabs(std::fmax(0.0, 1.0 - std::fabs(s.distance_px) / reach) * alignment);
                    match.found = 1;
                    match.distance_px = s.distance_px;
                    match.edgel_u = s.pixel % images.stride;
                    match.edgel_v = s.pixel / images.stride;
                    sum += match.score;
                }
            }
        }
        if (matches) matches[i] = match;
    }
    result.fit = result.seen > 0 ? sum / result.seen : 0.0;
    return result;
}

}  // namespace amb
