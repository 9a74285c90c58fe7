// edge_fit.cpp: Eq. 6.6, the search along each projected edge normal for the nearest edge pixel.
#include "amb/box/edge_fit.hpp"

#include <algorithm>
#include <cmath>

#include "amb/box/projection.hpp"

namespace amb {
namespace {

// Projected normals shorter than this (pixels per metre) look along the viewing ray: nothing to match.
constexpr double kMinNormalPxPerM = 1e-6;

struct Search {
    bool found = false;
    double distance_px = 0.0;  // of the edge pixel's centre from the point, along the normal
    std::int32_t x = 0, y = 0;  // the edge pixel
    double gradient_length = 0.0;  // |grad I| there, when subpixel_distance has measured it (else 0)
};

// 1 / n, infinite for 0: the ray parameter per pixel along an axis the ray does not move along.
double inverse_or_infinity(double n) { return n != 0.0 ? 1.0 / n : HUGE_VAL; }

// The pixels a ray from (u, v) along the unit direction (nu, nv) passes through, every one it crosses
// (Amanatides and Woo 1987), so that no thin diagonal edge slips between two steps. across_x, across_y:
// 1 / |nu| and 1 / |nv| (inverse_or_infinity), shared by the two directions of a normal.
class RayWalk {
public:
    RayWalk(double u, double v, double nu, double nv, double across_x, double across_y)
        : x_(static_cast<std::int32_t>(std::floor(u + 0.5))), y_(static_cast<std::int32_t>(std::floor(v + 0.5))),
          step_x_(nu > 0 ? 1 : -1), step_y_(nv > 0 ? 1 : -1),
          next_x_(nu != 0.0 ? (0.5 + step_x_ * (x_ - u)) * across_x : HUGE_VAL),
          next_y_(nv != 0.0 ? (0.5 + step_y_ * (y_ - v)) * across_y : HUGE_VAL), across_x_(across_x),
          across_y_(across_y) {}

    std::int32_t x() const { return x_; }
    std::int32_t y() const { return y_; }
    // The ray parameter at which the walk enters its next pixel.
    double next_entry() const { return next_x_ < next_y_ ? next_x_ : next_y_; }
    void advance() {
        if (next_x_ < next_y_) {
            next_x_ += across_x_;
            x_ += step_x_;
        } else {
            next_y_ += across_y_;
            y_ += step_y_;
        }
    }

private:
    std::int32_t x_, y_;
    const std::int32_t step_x_, step_y_;
    double next_x_, next_y_;  // the ray parameter at which it crosses the next pixel border in x and in y
    const double across_x_, across_y_;  // and between borders
};

bool is_edge(const BoxImages &images, std::int32_t x, std::int32_t y) {
    return x >= 0 && y >= 0 && x < images.width && y < images.height && images.edges[y * images.stride + x] != 0;
}

// The nearer of the first edge pixels on either side of the point along its normal (n_u, n_v), within reach;
// at equal distances the outward one. Both sides are walked together, the nearer pixel first, and a side
// stops once its next pixel lies beyond the nearest edge found: the search costs the distance to the edge,
// not the reach, on whichever side the edge is.
Search nearest_edge(const BoxImages &images, double u, double v, double nu, double nv, double reach) {
    Search s;
    const double across_x = inverse_or_infinity(std::fabs(nu)), across_y = inverse_or_infinity(std::fabs(nv));
    RayWalk outwards(u, v, nu, nv, across_x, across_y), inwards(u, v, -nu, -nv, across_x, across_y);
    auto distance_of = [&](std::int32_t x, std::int32_t y) { return std::fabs((x - u) * nu + (y - v) * nv); };
    auto take = [&](std::int32_t x, std::int32_t y, double sign) {
        const double d = distance_of(x, y);
        const bool nearer = !s.found || d < std::fabs(s.distance_px) || (sign > 0.0 && d == std::fabs(s.distance_px));
        if (!nearer) return;
        s.found = true;
        s.distance_px = sign * d;
        s.x = x;
        s.y = y;
        reach = d;
    };
    if (is_edge(images, outwards.x(), outwards.y())) {
        take(outwards.x(), outwards.y(), 1.0);
        return s;
    }
    bool outwards_open = true, inwards_open = true;
    for (;;) {
        outwards_open = outwards_open && outwards.next_entry() <= reach;
        inwards_open = inwards_open && inwards.next_entry() <= reach;
        if (!outwards_open && !inwards_open) return s;
        if (outwards_open && (!inwards_open || outwards.next_entry() <= inwards.next_entry())) {
            outwards.advance();
            if (is_edge(images, outwards.x(), outwards.y())) {
                take(outwards.x(), outwards.y(), 1.0);
                outwards_open = false;
            }
        } else {
            inwards.advance();
            if (is_edge(images, inwards.x(), inwards.y())) {
                take(inwards.x(), inwards.y(), -1.0);
                inwards_open = false;
            }
        }
    }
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
// instead of in whole pixels. Returns the signed distance along the normal; sets s.gradient_length when it
// measures it.
double subpixel_distance(const BoxImages &images, Search &s, double u, double v, double nu, double nv) {
    const std::int32_t x = s.x, y = s.y;
    const std::int32_t dx = neighbour_step(nu), dy = neighbour_step(nv);
    const double at_pixel = (x - u) * nu + (y - v) * nv;
    if (x - dx < 0 || x + dx < 0 || y - dy < 0 || y + dy < 0 || x - dx >= images.width || x + dx >= images.width ||
        y - dy >= images.height || y + dy >= images.height)
        return at_pixel;
    const double before = gradient_magnitude(images, x - dx, y - dy), here = gradient_magnitude(images, x, y);
    const double after = gradient_magnitude(images, x + dx, y + dy);
    s.gradient_length = here;
    const double curvature = before - 2.0 * here + after;
    if (!(curvature < 0.0)) return at_pixel;
    const double offset = std::max(-0.5, std::min(0.5, 0.5 * (before - after) / curvature));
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
                normal *= 1.0 / length;
                // D_i: the search distance in model space, seen at this point along its normal.
                const double reach = outward_length * search_distance_m;
                Search s = nearest_edge(images, p.u, p.v, normal.x(), normal.y(), reach);
                if (s.found && subpixel) s.distance_px = subpixel_distance(images, s, p.u, p.v, normal.x(), normal.y());
                match.normal_u = normal.x();
                match.normal_v = normal.y();
                match.search_px = reach;
                if (s.found) {
                    const std::int32_t at = s.y * images.stride + s.x;
                    const double gx = images.gradient_x[at], gy = images.gradient_y[at];
                    const double g = s.gradient_length > 0.0 ? s.gradient_length : length_of(gx, gy);
                    // Eq. 6.6: |(1 - |d_i| / D_i) n'^T o_i|, o_i the unit normal of the edge pixel.
                    const double alignment = g > 0.0 ? (normal.x() * gx + normal.y() * gy) / g : 0.0;
                    match.score = std::fabs(std::max(0.0, 1.0 - std::fabs(s.distance_px) / reach) * alignment);
                    match.found = 1;
                    match.distance_px = s.distance_px;
                    match.edgel_u = s.x;
                    match.edgel_v = s.y;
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
