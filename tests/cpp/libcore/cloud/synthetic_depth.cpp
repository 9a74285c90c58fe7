// synthetic_depth.cpp: ray casting of spheres, boxes and planes.
#include "synthetic_depth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace amb::test {
namespace {

constexpr double kNoHit = std::numeric_limits<double>::infinity();

// Nearest positive t of origin 0 + t dir on the sphere, and its outward normal.
double hit_sphere(const Sphere &s, const Eigen::Vector3d &dir, Eigen::Vector3d &normal) {
    const double b = dir.dot(s.centre), c = s.centre.squaredNorm() - s.radius * s.radius;
    const double disc = b * b - c;
    if (disc < 0) return kNoHit;
    const double t = b - std::sqrt(disc);
    if (t <= 0) return kNoHit;
    normal = (t * dir - s.centre) / s.radius;
    return t;
}

// Slab test in the box frame (the ray starts at the camera, outside the box); T_box_cam is the inverse of
// T_cam_box.
double hit_box(const OrientedBox &b, const Eigen::Isometry3d &T_cam_box, const Eigen::Isometry3d &T_box_cam,
               const Eigen::Vector3d &dir, Eigen::Vector3d &normal) {
    const Eigen::Vector3d o = T_box_cam.translation(), d = T_box_cam.linear() * dir;
    double t_near = -kNoHit, t_far = kNoHit;
    int axis = -1;
    for (int k = 0; k < 3; ++k) {
        if (std::abs(d[k]) < 1e-15) {
            if (std::abs(o[k]) > b.half_size[k]) return kNoHit;
            continue;
        }
        double t0 = (-b.half_size[k] - o[k]) / d[k], t1 = (b.half_size[k] - o[k]) / d[k];
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > t_near) t_near = t0, axis = k;
        t_far = std::min(t_far, t1);
    }
    if (t_near > t_far || t_near <= 0 || axis < 0) return kNoHit;
    Eigen::Vector3d n_box = Eigen::Vector3d::Zero();
    n_box[axis] = d[axis] > 0 ? -1.0 : 1.0;
    normal = T_cam_box.linear() * n_box;
    return t_near;
}

// axis is the unit direction from a to b, length their distance.
double hit_capsule(const Capsule &c, const Eigen::Vector3d &axis, double length, const Eigen::Vector3d &dir,
                   Eigen::Vector3d &normal) {
    // The infinite cylinder: |(t dir - a) x axis| = r, then the caps as spheres at a and b.
    double best = kNoHit;
    const Eigen::Vector3d d_perp = dir - dir.dot(axis) * axis, a_perp = -c.a + c.a.dot(axis) * axis;
    const double qa = d_perp.squaredNorm(), qb = 2 * d_perp.dot(a_perp), qc = a_perp.squaredNorm() - c.radius * c.radius;
    const double disc = qb * qb - 4 * qa * qc;
    if (qa > 1e-15 && disc >= 0) {
        const double t = (-qb - std::sqrt(disc)) / (2 * qa);
        const double along = (t * dir - c.a).dot(axis);
        if (t > 0 && along >= 0 && along <= length) {
            best = t;
            const Eigen::Vector3d on_axis = c.a + along * axis;
            normal = (t * dir - on_axis) / c.radius;
        }
    }
    for (const Eigen::Vector3d &end : {c.a, c.b}) {
        Eigen::Vector3d n;
        const double t = hit_sphere(Sphere{end, c.radius}, dir, n);
        if (t < best) best = t, normal = n;
    }
    return best;
}

double hit_plane(const Plane &p, const Eigen::Vector3d &dir, Eigen::Vector3d &normal) {
    const double denom = p.normal.dot(dir);
    if (std::abs(denom) < 1e-12) return kNoHit;
    const double t = p.offset / denom;
    if (t <= 0) return kNoHit;
    normal = denom > 0 ? Eigen::Vector3d(-p.normal) : p.normal;
    return t;
}

// A primitive in the camera frame with what its ray tests need of it computed once per rendering, and the
// sphere that bounds it: a ray that passes outside that sphere cannot hit it (planes are unbounded).
struct CameraPrimitive {
    int kind;
    Sphere sphere;
    OrientedBox box;
    Eigen::Isometry3d T_cam_box, T_box_cam;
    Plane plane;
    Capsule capsule;
    Eigen::Vector3d capsule_axis;
    double capsule_length;
    Eigen::Vector3d bound_centre;
    double bound_radius;
};

// True when the ray t dir (dir a unit vector) passes farther than the bounding radius from the bounding
// centre; a relative margin keeps the test from refusing a grazing hit to rounding.
bool misses_bound(const CameraPrimitive &p, const Eigen::Vector3d &dir) {
    if (p.kind == 2) return false;
    const double along = dir.dot(p.bound_centre);
    return p.bound_centre.squaredNorm() - along * along > p.bound_radius * p.bound_radius * (1.0 + 1e-6) + 1e-12;
}

}  // namespace

void Scene::add(const Sphere &s, const Eigen::Vector3i &colour) { primitives_.push_back({0, s, {}, {}, {}, colour}); }
void Scene::add(const OrientedBox &b, const Eigen::Vector3i &colour) { primitives_.push_back({1, {}, b, {}, {}, colour}); }
void Scene::add(const Plane &p, const Eigen::Vector3i &colour) { primitives_.push_back({2, {}, {}, p, {}, colour}); }
void Scene::add(const Capsule &c, const Eigen::Vector3i &colour) { primitives_.push_back({3, {}, {}, {}, c, colour}); }

Rendering Scene::render(const amb_intrinsics &k, const Eigen::Isometry3d &T_cam_object, double noise_sigma_m,
                        unsigned seed) const {
    // Every primitive in the camera frame.
    std::vector<CameraPrimitive> in_camera(primitives_.size());
    for (std::size_t i = 0; i < in_camera.size(); ++i) {
        const Primitive &q = primitives_[i];
        CameraPrimitive &p = in_camera[i];
        p.kind = q.kind, p.box = q.box, p.plane = q.plane;
        if (p.kind == 0) {
            p.sphere = {T_cam_object * q.sphere.centre, q.sphere.radius};
            p.bound_centre = p.sphere.centre, p.bound_radius = p.sphere.radius;
        }
        if (p.kind == 1) {
            p.T_cam_box = T_cam_object * q.box.T_object_box, p.T_box_cam = p.T_cam_box.inverse();
            p.bound_centre = p.T_cam_box.translation(), p.bound_radius = q.box.half_size.norm();
        }
        if (p.kind == 2) {
            const Eigen::Vector3d n = T_cam_object.linear() * q.plane.normal;
            p.plane.offset = q.plane.offset + n.dot(T_cam_object.translation());
            p.plane.normal = n;
        }
        if (p.kind == 3) {
            p.capsule = {T_cam_object * q.capsule.a, T_cam_object * q.capsule.b, q.capsule.radius};
            p.capsule_axis = (p.capsule.b - p.capsule.a).normalized();
            p.capsule_length = (p.capsule.b - p.capsule.a).norm();
            p.bound_centre = 0.5 * (p.capsule.a + p.capsule.b);
            p.bound_radius = 0.5 * p.capsule_length + p.capsule.radius;
        }
    }
    Rendering r;
    r.width = k.width, r.height = k.height;
    const std::size_t pixels = static_cast<std::size_t>(k.width) * k.height;
    r.depth_mm.assign(pixels, 0);
    r.rgb.assign(3 * pixels, 0);
    r.points.assign(pixels, Eigen::Vector3d::Zero());
    r.normals.assign(pixels, Eigen::Vector3d::Zero());
    r.primitive.assign(pixels, -1);
    std::mt19937 random(seed);
    std::normal_distribution<double> noise(0.0, noise_sigma_m > 0 ? noise_sigma_m : 1.0);
    for (int v = 0; v < k.height; ++v) {
        for (int u = 0; u < k.width; ++u) {
            const Eigen::Vector3d dir = Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0).normalized();
            double best = kNoHit;
            Eigen::Vector3d best_normal = Eigen::Vector3d::Zero();
            int best_index = -1;
            for (std::size_t i = 0; i < in_camera.size(); ++i) {
                const CameraPrimitive &p = in_camera[i];
                if (misses_bound(p, dir)) continue;
                Eigen::Vector3d n;
                const double t = p.kind == 0   ? hit_sphere(p.sphere, dir, n)
                                 : p.kind == 1 ? hit_box(p.box, p.T_cam_box, p.T_box_cam, dir, n)
                                 : p.kind == 2 ? hit_plane(p.plane, dir, n)
                                               : hit_capsule(p.capsule, p.capsule_axis, p.capsule_length, dir, n);
                if (t < best) best = t, best_normal = n, best_index = static_cast<int>(i);
            }
            if (best_index < 0) continue;
            const std::size_t at = static_cast<std::size_t>(v) * k.width + u;
            const Eigen::Vector3d point = best * dir;
            double z = point.z();
            if (noise_sigma_m > 0) z += noise(random);
            const double mm = std::round(z * 1000.0);
            if (mm < 1 || mm > 65535) continue;
            r.depth_mm[at] = static_cast<std::uint16_t>(mm);
            r.points[at] = point;
            r.normals[at] = best_normal.dot(point) > 0 ? Eigen::Vector3d(-best_normal) : best_normal;
            r.primitive[at] = best_index;
            for (int c = 0; c < 3; ++c) r.rgb[3 * at + c] = static_cast<std::uint8_t>(primitives_[best_index].colour[c]);
        }
    }
    return r;
}

double Scene::distance_to_surface(const Eigen::Vector3d &p) const {
    double best = kNoHit;
    for (const Primitive &q : primitives_) {
        double d = kNoHit;
        if (q.kind == 0) d = std::abs((p - q.sphere.centre).norm() - q.sphere.radius);
        if (q.kind == 1) {
            // Distance to a box surface from inside or outside.
            const Eigen::Vector3d local = q.box.T_object_box.inverse() * p;
            const Eigen::Vector3d excess = local.cwiseAbs() - q.box.half_size;
            d = excess.maxCoeff() > 0 ? excess.cwiseMax(0.0).norm() : -excess.maxCoeff();
        }
        if (q.kind == 3) {
            const Eigen::Vector3d ab = q.capsule.b - q.capsule.a;
            const double t = std::clamp((p - q.capsule.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
            d = std::abs((p - (q.capsule.a + t * ab)).norm() - q.capsule.radius);
        }
        best = std::min(best, d);
    }
    return best;
}

amb_intrinsics kinect_camera() { return {525.0, 525.0, 319.5, 239.5, 640, 480}; }

Eigen::Isometry3d pose(const Eigen::Vector3d &axis, double angle_rad, const Eigen::Vector3d &translation) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
    t.translation() = translation;
    return t;
}

Scene hand_like_object() {
    Scene scene;
    // The palm (9 x 10 x 3 cm), fingers of 7 to 9 cm splayed a little, a thumb to one side.
    scene.add(OrientedBox{pose({0, 0, 1}, 0.0, {0, 0, 0}), {0.045, 0.05, 0.015}}, {180, 140, 120});
    scene.add(Capsule{{-0.033, -0.055, 0.0}, {-0.045, -0.125, 0.004}, 0.009}, {175, 135, 115});
    scene.add(Capsule{{-0.011, -0.058, 0.0}, {-0.013, -0.148, 0.006}, 0.0095}, {170, 130, 110});
    scene.add(Capsule{{0.011, -0.058, 0.0}, {0.016, -0.140, 0.005}, 0.0095}, {165, 125, 105});
    scene.add(Capsule{{0.033, -0.055, 0.0}, {0.045, -0.115, 0.003}, 0.0085}, {160, 120, 100});
    scene.add(Capsule{{0.045, 0.02, -0.005}, {0.085, -0.03, -0.02}, 0.011}, {200, 150, 130});
    return scene;
}

}  // namespace amb::test
