// synthetic_box.cpp: drawing the flap box (see synthetic_box.hpp).
#include "synthetic_box.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

namespace amb::test {
namespace {

constexpr std::uint8_t kRootGrey = 200, kFlapGrey = 170, kBackgroundGrey = 60;

void add_side(std::vector<double> &outline, double x0, double y0, double x1, double y1, double spacing) {
    const int steps = static_cast<int>(std::lround(std::hypot(x1 - x0, y1 - y0) / spacing));
    for (int i = 0; i < steps; ++i) {
        outline.push_back(x0 + (x1 - x0) * i / steps);
        outline.push_back(y0 + (y1 - y0) * i / steps);
    }
}

bool inside(const std::vector<Eigen::Vector2d> &polygon, double u, double v) {
    bool in = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Eigen::Vector2d &a = polygon[i], &b = polygon[j];
        if ((a.y() > v) != (b.y() > v) && u < (b.x() - a.x()) * (v - a.y()) / (b.y() - a.y()) + a.x()) in = !in;
    }
    return in;
}

}  // namespace

FlapBox flap_box() {
    FlapBox box;
    const double w = FlapBox::kHalfWidth, h = FlapBox::kHalfHeight, s = FlapBox::kSpacing;
    add_side(box.outline, -w, h, w, h, s);    // top, left to right
    add_side(box.outline, w, h, w, -h, s);    // right, down
    add_side(box.outline, w, -h, -w, -h, s);  // bottom, right to left
    add_side(box.outline, -w, -h, -w, h, s);  // left, up
    const int top = static_cast<int>(std::lround((FlapBox::kHingeX + w) / s));
    const int bottom = static_cast<int>(std::lround((2 * w + 2 * h + (w - FlapBox::kHingeX)) / s));
    box.hinge[0] = top;
    box.hinge[1] = bottom;
    return box;
}

Eigen::Vector3d posed_point(double x, double y, double flap_angle_rad) {
    if (x <= FlapBox::kHingeX) return {x, y, 0.0};
    const Eigen::Vector3d on_hinge(FlapBox::kHingeX, 0.0, 0.0);
    return on_hinge + Eigen::AngleAxisd(flap_angle_rad, -Eigen::Vector3d::UnitY()) * (Eigen::Vector3d(x, y, 0.0) - on_hinge);
}

amb_intrinsics kinect_colour_camera() { return {525.0, 525.0, 319.5, 239.5, 640, 480}; }

Eigen::Isometry3d viewing_pose() {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = (Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(-0.6, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3d(0.0, 0.0, 0.6);
    return T;
}

SyntheticFrame draw_flap_box(const amb_intrinsics &k, const Eigen::Isometry3d &T_cam_box, double angle, std::uint32_t seed) {
    const double w = FlapBox::kHalfWidth, h = FlapBox::kHalfHeight, x = FlapBox::kHingeX;
    const double faces[2][4][2] = {{{-w, h}, {x, h}, {x, -h}, {-w, -h}}, {{x, h}, {w, h}, {w, -h}, {x, -h}}};
    SyntheticFrame f;
    f.width = k.width;
    f.height = k.height;
    const std::size_t pixels = static_cast<std::size_t>(k.width) * k.height;
    std::vector<std::uint8_t> label(pixels, 0), grey(pixels, kBackgroundGrey);
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> sides;
    for (int face = 0; face < 2; ++face) {
        std::vector<Eigen::Vector2d> image;
        for (const auto &corner : faces[face]) {
            const Eigen::Vector3d p = T_cam_box * posed_point(corner[0] + (face ? 1e-9 : 0.0), corner[1], angle);
            image.emplace_back(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy);
        }
        for (std::size_t c = 0; c < image.size(); ++c) sides.emplace_back(image[c], image[(c + 1) % image.size()]);
        for (int v = 0; v < k.height; ++v)
            for (int u = 0; u < k.width; ++u)
                if (inside(image, u, v)) {
                    label[static_cast<std::size_t>(v) * k.width + u] = static_cast<std::uint8_t>(face + 1);
                    grey[static_cast<std::size_t>(v) * k.width + u] = face ? kFlapGrey : kRootGrey;
                }
    }
    // Edges: the pixels nearest the projected sides of the faces, drawn every 0.1 pixel along them; the
    // gradient: Sobel on the grey image.
    f.edges.assign(pixels, 0);
    for (const auto &side : sides) {
        const Eigen::Vector2d a = side.first, b = side.second;
        const int steps = static_cast<int>(std::ceil((b - a).norm() / 0.1));
        for (int i = 0; i <= steps; ++i) {
            const Eigen::Vector2d q = a + (b - a) * (static_cast<double>(i) / steps);
            const int u = static_cast<int>(std::floor(q.x() + 0.5)), v = static_cast<int>(std::floor(q.y() + 0.5));
            if (u >= 0 && v >= 0 && u < k.width && v < k.height) f.edges[static_cast<std::size_t>(v) * k.width + u] = 255;
        }
    }
    f.gradient_x.assign(pixels, 0);
    f.gradient_y.assign(pixels, 0);
    auto g = [&](int u, int v) {
        u = std::clamp(u, 0, k.width - 1);
        v = std::clamp(v, 0, k.height - 1);
        return static_cast<int>(grey[static_cast<std::size_t>(v) * k.width + u]);
    };
    for (int v = 0; v < k.height; ++v)
        for (int u = 0; u < k.width; ++u) {
            const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
            f.gradient_x[i] = static_cast<std::int16_t>(g(u + 1, v - 1) + 2 * g(u + 1, v) + g(u + 1, v + 1) - g(u - 1, v - 1) -
                                                        2 * g(u - 1, v) - g(u - 1, v + 1));
            f.gradient_y[i] = static_cast<std::int16_t>(g(u - 1, v + 1) + 2 * g(u, v + 1) + g(u + 1, v + 1) - g(u - 1, v - 1) -
                                                        2 * g(u, v - 1) - g(u + 1, v - 1));
        }
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> noise(-4, 4);
    f.hue_saturation.resize(2 * pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
        const bool box = label[i] != 0;
        f.hue_saturation[2 * i] = static_cast<std::uint8_t>((box ? 15 : 100) + noise(rng));
        f.hue_saturation[2 * i + 1] = static_cast<std::uint8_t>((box ? 160 : 90) + noise(rng));
    }
    return f;
}

amb_box_state state_of(const Eigen::Isometry3d &T_cam_box, double flap_angle_rad) {
    amb_box_state s{};
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(s.T_cam_box) = T_cam_box.matrix();
    s.hinge_angles_rad[0] = flap_angle_rad;
    return s;
}

Eigen::Isometry3d pose_of(const amb_box_state &state) {
    return Eigen::Isometry3d(Eigen::Matrix4d(Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(state.T_cam_box)));
}

}  // namespace amb::test
