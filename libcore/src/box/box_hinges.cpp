// box_hinges.cpp: hinges as pairs of edge points, the faces they cut the box into and the face tree
// (Sec. 6.4.1).
#include <cmath>

#include "amb/box/box_model.hpp"
#include "amb/box/polygon.hpp"

namespace amb {
namespace {

// Hinge b's interval lies inside hinge a's: j_a <= j_b < k_b <= k_a, not the same.
bool nested_in(const std::int32_t *a, const std::int32_t *b) {
    return a[0] <= b[0] && b[1] <= a[1] && (a[0] != b[0] || a[1] != b[1]);
}

}  // namespace

int BoxModel::check_hinges(const std::int32_t *pairs, std::int32_t count) {
    if (count < 0 || (count > 0 && !pairs)) return error_.fail(AMB_E_INVALID_ARGUMENT, "hinges are NULL or count %d < 0", count);
    if (count > config_.max_hinges)
        return error_.fail(AMB_E_CAPACITY, "%d hinges exceed max_hinges %d", count, config_.max_hinges);
    const std::int32_t n = edge_count_;
    if (count > 0 && n == 0) return error_.fail(AMB_E_STATE, "hinges need an outline first");
    for (std::int32_t h = 0; h < count; ++h) {
        const std::int32_t j = pairs[2 * h], k = pairs[2 * h + 1];
        if (j < 0 || k >= n || j >= k)
            return error_.fail(AMB_E_INVALID_ARGUMENT, "hinge %d (%d, %d) needs 0 <= j < k < %d edge points", h, j, k, n);
        if (k - j < 2 || n - (k - j) < 2)
            return error_.fail(AMB_E_INVALID_ARGUMENT, "hinge %d (%d, %d) joins neighbouring edge points: it cuts off no face",
                               h, j, k);
        // Inside the outline: it meets no edge of the contour but those ending at its own points, and its
        // middle is inside.
        const double *a = flat_xy_ + 2 * j, *b = flat_xy_ + 2 * k;
        for (std::int32_t i = 0; i < n; ++i) {
            const std::int32_t next = (i + 1) % n;
            if (i == j || next == j || i == k || next == k) continue;
            if (segments_meet(a, b, flat_xy_ + 2 * i, flat_xy_ + 2 * next))
                return error_.fail(AMB_E_INVALID_ARGUMENT, "hinge %d (%d, %d) leaves the outline at the edge from point %d", h,
                                   j, k, i);
        }
        if (!polygon_contains(flat_xy_, n, 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])))
            return error_.fail(AMB_E_INVALID_ARGUMENT, "hinge %d (%d, %d) runs outside the outline", h, j, k);
        for (std::int32_t g = 0; g < h; ++g) {
            const std::int32_t jg = pairs[2 * g], kg = pairs[2 * g + 1];
            if (jg == j && kg == k) return error_.fail(AMB_E_INVALID_ARGUMENT, "hinges %d and %d are the same", g, h);
            if ((jg < j && j < kg && kg < k) || (j < jg && jg < k && k < kg))
                return error_.fail(AMB_E_INVALID_ARGUMENT, "hinges %d (%d, %d) and %d (%d, %d) cross", g, jg, kg, h, j, k);
        }
    }
    return AMB_OK;
}

int BoxModel::set_hinges(const std::int32_t *pairs, std::int32_t count) {
    if (int status = check_hinges(pairs, count); status != AMB_OK) return status;
    hinge_count_ = count;
    for (std::int32_t i = 0; i < 2 * count; ++i) hinges_[i] = pairs[i];
    build_faces();
    to_face_coordinates();
    error_.clear();
    return AMB_OK;
}

void BoxModel::build_faces() {
    // The parent of a hinge's face is the face of the smallest hinge whose interval holds its interval.
    for (std::int32_t h = 0; h < hinge_count_; ++h) {
        std::int32_t parent = -1;
        for (std::int32_t g = 0; g < hinge_count_; ++g)
            if (nested_in(hinges_ + 2 * g, hinges_ + 2 * h) &&
                (parent < 0 || hinges_[2 * g + 1] - hinges_[2 * g] < hinges_[2 * parent + 1] - hinges_[2 * parent]))
                parent = g;
        parent_face_[h] = parent + 1;
    }
    // Parents first: a containing interval is longer than any it contains.
    for (std::int32_t h = 0; h < hinge_count_; ++h) order_[h] = h;
    for (std::int32_t s = 1; s < hinge_count_; ++s) {
        const std::int32_t h = order_[s], length = hinges_[2 * h + 1] - hinges_[2 * h];
        std::int32_t t = s;
        for (; t > 0 && hinges_[2 * order_[t - 1] + 1] - hinges_[2 * order_[t - 1]] < length; --t) order_[t] = order_[t - 1];
        order_[t] = h;
    }
    // Sec. 6.4.1: a face's frame sits on e_j with x along the hinge to e_k; the root's is the box frame.
    face_frames_[0] = PlaneFrame{};
    for (std::int32_t h = 0; h < hinge_count_; ++h) {
        const double *a = flat_xy_ + 2 * hinges_[2 * h], *b = flat_xy_ + 2 * hinges_[2 * h + 1];
        const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
        face_frames_[h + 1] = PlaneFrame{a[0], a[1], (b[0] - a[0]) / length, (b[1] - a[1]) / length};
    }
    for (std::int32_t h = 0; h < hinge_count_; ++h) {
        const PlaneFrame &p = face_frames_[parent_face_[h]], &f = face_frames_[h + 1];
        // parent^-1 * face: R_p^T R_f and R_p^T (t_f - t_p).
        const double dx = f.x - p.x, dy = f.y - p.y;
        relative_frames_[h] = PlaneFrame{p.c * dx + p.s * dy, -p.s * dx + p.c * dy, p.c * f.c + p.s * f.s, p.c * f.s - p.s * f.c};
    }
}

std::int32_t BoxModel::hinge_of_edge_point(std::int32_t i) const {
    std::int32_t best = -1;
    for (std::int32_t h = 0; h < hinge_count_; ++h) {
        const std::int32_t j = hinges_[2 * h], k = hinges_[2 * h + 1];
        if (j < i && i < k && (best < 0 || k - j < hinges_[2 * best + 1] - hinges_[2 * best])) best = h;
    }
    return best;
}

std::int32_t BoxModel::hinge_of_point(double x, double y) const {
    std::int32_t best = -1;
    for (std::int32_t h = 0; h < hinge_count_; ++h) {
        const std::int32_t j = hinges_[2 * h], k = hinges_[2 * h + 1];
        if (best >= 0 && k - j >= hinges_[2 * best + 1] - hinges_[2 * best]) continue;
        // The face cut off by the hinge: the contour from e_j to e_k, closed by the hinge.
        if (polygon_contains(flat_xy_ + 2 * j, k - j + 1, x, y)) best = h;
    }
    return best;
}

void BoxModel::to_face_coordinates() {
    auto to_local = [](const PlaneFrame &f, const double *p, double *out) {
        const double dx = p[0] - f.x, dy = p[1] - f.y;
        out[0] = f.c * dx + f.s * dy;
        out[1] = -f.s * dx + f.c * dy;
    };
    auto rotate_to_local = [](const PlaneFrame &f, const double *v, double *out) {
        out[0] = f.c * v[0] + f.s * v[1];
        out[1] = -f.s * v[0] + f.c * v[1];
    };
    for (std::int32_t i = 0; i < edge_count_; ++i) {
        const std::int32_t face = hinge_of_edge_point(i) + 1;
        edge_faces_[i] = face;
        to_local(face_frames_[face], flat_xy_ + 2 * i, local_xy_ + 2 * i);
        rotate_to_local(face_frames_[face], flat_normals_ + 2 * i, local_normals_ + 2 * i);
        for (int a = 0; a < 2; ++a)
            exterior_local_xy_[2 * i + a] = local_xy_[2 * i + a] + config_.exterior_sample_distance_m * local_normals_[2 * i + a];
    }
    for (std::int32_t s = 0; s < interior_count_; ++s) {
        const double *p = interior_flat_xy_ + 2 * s;
        const std::int32_t face = hinge_of_point(p[0], p[1]) + 1;
        interior_faces_[s] = face;
        to_local(face_frames_[face], p, interior_local_xy_ + 2 * s);
    }
}

void BoxModel::face_transforms(const double *hinge_angles_rad, Eigen::Matrix4d *T_box_faces) const {
    T_box_faces[0].setIdentity();
    for (std::int32_t o = 0; o < hinge_count_; ++o) {
        const std::int32_t h = order_[o];
        const PlaneFrame &r = relative_frames_[h];
        Eigen::Matrix4d flat = Eigen::Matrix4d::Identity();
        flat(0, 0) = r.c;
        flat(0, 1) = -r.s;
        flat(1, 0) = r.s;
        flat(1, 1) = r.c;
        flat(0, 3) = r.x;
        flat(1, 3) = r.y;
        // The face turns by its hinge angle about its own x axis, the hinge.
        const double c = std::cos(hinge_angles_rad[h]), s = std::sin(hinge_angles_rad[h]);
        Eigen::Matrix4d fold = Eigen::Matrix4d::Identity();
        fold(1, 1) = c;
        fold(1, 2) = -s;
        fold(2, 1) = s;
        fold(2, 2) = c;
        T_box_faces[h + 1] = T_box_faces[parent_face_[h]] * flat * fold;
    }
}

}  // namespace amb
