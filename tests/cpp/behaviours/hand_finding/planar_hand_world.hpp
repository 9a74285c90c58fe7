// planar_hand_world.hpp: a small image world for the hand-finding behaviours: a Robot and a Camera whose
// "hand" is a textured patch on a textured wall. Four arm joints move the patch through a known, mildly
// nonlinear map; the wrist joint swings it along a diagonal; an optional distractor patch moves on its
// own. Joints move at their speed limits; time advances 1/30 s per grab and as needed to settle. Every
// command is checked against the limits, and one outside them is refused and remembered. With play_rad,
// the arm's joints have gear play: a link stays where it is until its motor, which the robot reads, has
// crossed the play and pushes it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "amb/host/camera.hpp"
#include "amb/host/robot.hpp"
#include "config/robot_config.hpp"

namespace amb::test {

constexpr int kWidth = 320, kHeight = 240;
constexpr double kRate = 30.0;
constexpr std::size_t kJoints = 5, kWrist = 4;

// A grey texture smoothed over a few pixels, sampled bilinearly at real positions.
struct Texture {
    Texture(int width, int height, std::uint32_t seed) : width(width), height(height), values(std::size_t(width) * height) {
        std::mt19937 random(seed);
        std::uniform_real_distribution<double> u(0.0, 255.0);
        std::vector<double> raw(values.size());
        for (double &v : raw) v = u(random);
        for (int y = 0; y < height; ++y)  // a 3x3 box blur keeps contrast yet makes motion sub-pixel smooth
            for (int x = 0; x < width; ++x) {
                double sum = 0;
                int n = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int sx = std::clamp(x + dx, 0, width - 1), sy = std::clamp(y + dy, 0, height - 1);
                        sum += raw[std::size_t(sy) * width + sx], ++n;
                    }
                values[std::size_t(y) * width + x] = sum / n;
            }
    }
    double at(double x, double y) const {
        const int x0 = std::clamp(int(std::floor(x)), 0, width - 2), y0 = std::clamp(int(std::floor(y)), 0, height - 2);
        const double fx = std::clamp(x - x0, 0.0, 1.0), fy = std::clamp(y - y0, 0.0, 1.0);
        auto v = [&](int xx, int yy) { return values[std::size_t(yy) * width + xx]; };
        return (1 - fy) * ((1 - fx) * v(x0, y0) + fx * v(x0 + 1, y0)) + fy * ((1 - fx) * v(x0, y0 + 1) + fx * v(x0 + 1, y0 + 1));
    }
    int width, height;
    std::vector<double> values;
};

struct Patch {
    Texture texture;
    double x = 0, y = 0;  // top-left, pixels
};

class PlanarHandWorld : public host::Robot, public host::Camera {
public:
    PlanarHandWorld() : wall_(kWidth, kHeight, 1), hand_{Texture(48, 40, 2)}, distractor_{Texture(56, 48, 3)} {
        for (std::size_t j = 0; j < kJoints; ++j) {
            host::JointConfig joint;
            joint.name = j == kWrist ? "wrist" : "arm" + std::to_string(j);
            joint.limits = {-1.0, 1.0};
            joint.max_speed_rad_s = j == kWrist ? 2.0 : 0.8;
            joints_.push_back(joint);
        }
        rgb_.resize(std::size_t(kWidth) * kHeight * 3);
    }

    // The hand's top-left corner for the arm angles (a linear map plus a small curvature) and the wrist.
    static std::array<double, 2> hand_corner(const std::array<double, kJoints> &q) {
        const double u = 136 + 180 * q[0] + 40 * q[1] - 60 * q[2] + 30 * q[3] + 25 * q[0] * q[0];
        const double v = 100 + 30 * q[0] + 150 * q[1] + 50 * q[2] - 70 * q[3] - 20 * q[1] * q[1];
        return {u + 60.0 * q[kWrist], v - 45.0 * q[kWrist]};  // the wrist swings the hand along a diagonal
    }
    // The links' angles: the motors' and the play each is off by.
    std::array<double, kJoints> links() const {
        std::array<double, kJoints> q = position_;
        for (std::size_t j = 0; j < kJoints; ++j) q[j] += play_[j];
        return q;
    }
    // The hand's centre, pixels.
    std::array<double, 2> hand_centre() const {
        const auto c = hand_corner(links());
        return {c[0] + hand_.texture.width / 2.0, c[1] + hand_.texture.height / 2.0};
    }
    // The true box (x, y, width, height) of the hand.
    std::array<double, 4> hand_box() const {
        const auto c = hand_corner(links());
        return {c[0], c[1], double(hand_.texture.width), double(hand_.texture.height)};
    }

    // A distractor whose corner is a function of time (and of the world, e.g. the wrist angle).
    std::function<std::array<double, 2>(const PlanarHandWorld &)> distractor;

    std::vector<host::JointConfig> &joints() { return joints_; }
    std::array<double, kJoints> &position() { return position_; }
    const std::array<double, kJoints> &position() const { return position_; }
    double time() const { return time_; }
    int refused_commands() const { return refused_; }
    double noise_grey = 2.0;
    double play_rad = 0.0;  // each arm joint's play, the whole width

    // ---- Robot ----
    std::size_t joint_count() const override { return kJoints; }
    std::string joint_name(std::size_t joint) const override { return joints_[joint].name; }
    host::Status command_positions(const double *targets, const double *speeds) override {
        for (std::size_t j = 0; j < kJoints; ++j)
            if (!joints_[j].limits.contains(targets[j])) {
                ++refused_;
                return host::Status::error(host::Status::Code::out_of_limits, joints_[j].name + " target out of limits");
            }
        for (std::size_t j = 0; j < kJoints; ++j) {
            target_[j] = targets[j];
            speed_[j] = std::min(speeds[j], joints_[j].max_speed_rad_s);
        }
        return host::Status::ok();
    }
    host::Status read_positions(double *positions, double *time_s) override {
        std::copy(position_.begin(), position_.end(), positions);
        *time_s = time_;
        return host::Status::ok();
    }
    host::Status wait_until_settled(double timeout_s) override {
        for (double waited = 0; waited <= timeout_s; waited += 1.0 / kRate) {
            if (settled()) return host::Status::ok();
            advance(1.0 / kRate);
        }
        return host::Status::error(host::Status::Code::timeout, "not settled");
    }

    // ---- Camera ----
    amb_intrinsics intrinsics() const override { return {262.5, 262.5, 159.5, 119.5, kWidth, kHeight}; }
    host::Status grab(host::Frame &frame, double) override {
        advance(1.0 / kRate);
        render();
        frame.rgb = rgb_.data();
        frame.depth_mm = nullptr;
        frame.width = kWidth;
        frame.height = kHeight;
        frame.time_s = time_;
        frame.index = ++frames_;
        return host::Status::ok();
    }
    std::uint64_t dropped_frames() const override { return 0; }

private:
    bool settled() const {
        for (std::size_t j = 0; j < kJoints; ++j)
            if (std::abs(position_[j] - target_[j]) > 1e-9) return false;
        return true;
    }
    void advance(double dt) {
        for (std::size_t j = 0; j < kJoints; ++j) {
            const double step = speed_[j] * dt, error = target_[j] - position_[j];
            const double moved = std::clamp(error, -step, step);
            position_[j] += moved;
            // The play operator: the link keeps its angle while it lies within half the play of its motor.
            if (j != kWrist) play_[j] = std::clamp(play_[j] - moved, -0.5 * play_rad, 0.5 * play_rad);
        }
        time_ += dt;
    }
    void paste(const Texture &texture, double x0, double y0, std::vector<double> &image) const {
        for (int y = std::max(0, int(std::ceil(y0))); y < std::min(kHeight, int(y0) + texture.height); ++y)
            for (int x = std::max(0, int(std::ceil(x0))); x < std::min(kWidth, int(x0) + texture.width); ++x)
                if (x - x0 <= texture.width - 1 && y - y0 <= texture.height - 1)
                    image[std::size_t(y) * kWidth + x] = texture.at(x - x0, y - y0);
    }
    void render() {
        std::vector<double> image = wall_.values;
        if (distractor) {
            const auto c = distractor(*this);
            paste(distractor_.texture, c[0], c[1], image);
        }
        const auto c = hand_corner(links());
        paste(hand_.texture, c[0], c[1], image);
        std::normal_distribution<double> noise(0.0, noise_grey);
        for (std::size_t i = 0; i < image.size(); ++i) {
            const auto grey = static_cast<std::uint8_t>(std::clamp(std::lround(image[i] + noise(random_)), 0L, 255L));
            rgb_[3 * i] = rgb_[3 * i + 1] = rgb_[3 * i + 2] = grey;
        }
    }

    Texture wall_;
    Patch hand_, distractor_;
    std::vector<host::JointConfig> joints_;
    std::array<double, kJoints> position_{}, target_{}, speed_{1, 1, 1, 1, 1}, play_{};
    double time_ = 0.0;
    int refused_ = 0;
    std::uint64_t frames_ = 0;
    std::mt19937 random_{7};
    std::vector<std::uint8_t> rgb_;
};

}  // namespace amb::test
