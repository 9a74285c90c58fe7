// image_jacobian.cpp: one exploratory move per joint, each measured with the template tracker (Sec. 4.2.2).
#include "image_jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace amb::host {
namespace {

constexpr double kSettleTimeoutS = 10.0;  // a move of an exploratory step settles well within this

}  // namespace

Status BuildJacobian::create(const ImageJacobianConfig &config, std::unique_ptr<BuildJacobian> &out) {
    if (config.limits.empty() || config.limits.size() != config.max_speeds_rad_s.size())
        return Status::error(Status::Code::invalid_argument, "build jacobian: limits and speeds must give every joint");
    for (std::size_t j : config.joints)
        if (j >= config.limits.size())
            return Status::error(Status::Code::invalid_argument, "build jacobian: joint index out of range");
    if (!(config.step_rad > 0) || config.still_frames < 1 || config.max_settle_frames < config.still_frames ||
        !(config.still_px >= 0) || !(config.take_up_rad >= 0))
        return Status::error(Status::Code::invalid_argument,
                             "build jacobian: step_rad > 0, still_frames >= 1, max_settle_frames >= still_frames, still_px >= 0 "
                             "and take_up_rad >= 0");
    std::unique_ptr<BuildJacobian> made(new BuildJacobian(config));
    const amb_template_tracker_config tracker{config.camera.width, config.camera.height,
                                              config.camera.width * config.camera.height / 2, config.search_radius_px,
                                              config.min_score};
    if (Status s = made->tracker_.create(tracker, amb_template_tracker_check_config, amb_template_tracker_bytes_required,
                                         amb_template_tracker_init, "template tracker");
        !s)
        return s;
    made->grey_.resize(static_cast<std::size_t>(config.camera.width) * config.camera.height);
    made->window_.resize(static_cast<std::size_t>(config.still_frames));
    out = std::move(made);
    return Status::ok();
}

Status BuildJacobian::grab_grey(Camera &camera) {
    Frame frame;
    if (Status s = camera.grab(frame, 1.0); !s) return s;
    if (frame.width != config_.camera.width || frame.height != config_.camera.height || !frame.rgb)
        return Status::error(Status::Code::device_error, "build jacobian: the camera gave a frame of another size");
    amb_grey_from_rgb(frame.rgb, frame.width, frame.height, 3 * frame.width, grey_.data(), frame.width);
    return Status::ok();
}

Status BuildJacobian::move(Robot &robot, const std::vector<double> &targets) {
    for (std::size_t j = 0; j < targets.size(); ++j)
        if (!config_.limits[j].contains(targets[j]))
            return Status::error(Status::Code::out_of_limits, "build jacobian: target of " + robot.joint_name(j) + " leaves its limits");
    if (Status s = robot.command_positions(targets.data(), config_.max_speeds_rad_s.data()); !s) return s;
    return robot.wait_until_settled(kSettleTimeoutS);
}

int BuildJacobian::find(amb_template_match &match, double guess_x, double guess_y) {
    const amb_grey_image image{grey_.data(), config_.camera.width, config_.camera.height, config_.camera.width};
    return amb_template_tracker_find(tracker_.handle, &image, static_cast<std::int32_t>(std::lround(guess_x)),
                                     static_cast<std::int32_t>(std::lround(guess_y)), &match);
}

Status BuildJacobian::find_at_rest(Camera &camera, double guess_x, double guess_y, amb_template_match &match, bool &found) {
    // The hand is at rest when the last still_frames matches all lie within still_px.
    const std::size_t n = window_.size();
    std::size_t run = 0;  // consecutive frames with a match; window_[k % n] holds the k-th of them
    for (int frame = 1; frame <= config_.max_settle_frames; ++frame) {
        if (Status s = grab_grey(camera); !s) return s;
        if (find(match, guess_x, guess_y) != AMB_OK) {
            run = 0;
            continue;
        }
        guess_x = match.x, guess_y = match.y;
        window_[run++ % n] = match;
        if (run < n) continue;
        double low_x = match.x, high_x = match.x, low_y = match.y, high_y = match.y, sum_x = 0.0, sum_y = 0.0;
        for (const amb_template_match &m : window_) {
            low_x = std::min(low_x, m.x), high_x = std::max(high_x, m.x), sum_x += m.x;
            low_y = std::min(low_y, m.y), high_y = std::max(high_y, m.y), sum_y += m.y;
        }
        if (high_x - low_x <= config_.still_px && high_y - low_y <= config_.still_px) {
            match.x = sum_x / n, match.y = sum_y / n;
            found = true;
            return Status::ok();
        }
    }
    // Still ringing (or lost) when the frames run out: the last match counts if there is one.
    found = run > 0;
    return Status::ok();
}

Status BuildJacobian::wait_until_still(Camera &camera, double u, double v) {
    amb_template_match match{};
    bool found = false;
    return find_at_rest(camera, u - 0.5 * box_.width, v - 0.5 * box_.height, match, found);
}

Status BuildJacobian::build(Robot &robot, Camera &camera, const HandLocation &hand, ImageJacobian &jacobian) {
    if (hand.outcome != HandLocationOutcome::found || hand.episodes.empty())
        return Status::error(Status::Code::invalid_argument, "build jacobian: the hand has not been found");
    const WaveEpisodeResult &episode = hand.episodes.back();
    const amb_pixel_box box = hand.box;
    box_ = box;
    // The template's mask: the pixels of the blocks of the hand's set.
    mask_.assign(static_cast<std::size_t>(box.width) * box.height, 0);
    for (std::int32_t v = 0; v < box.height; ++v)
        for (std::int32_t u = 0; u < box.width; ++u) {
            const std::int32_t bx = (box.x + u) / AMB_FLOW_BLOCK_SIZE, by = (box.y + v) / AMB_FLOW_BLOCK_SIZE;
            mask_[static_cast<std::size_t>(v) * box.width + u] = hand.block_mask[by * episode.blocks_x + bx];
        }
    const amb_grey_image rest{episode.rest_image.data(), config_.camera.width, config_.camera.height, config_.camera.width};
    if (amb_template_tracker_set(tracker_.handle, &rest, box, mask_.data(), box.width) != AMB_OK)
        return Status::error(Status::Code::invalid_argument,
                             std::string("build jacobian: ") + amb_template_tracker_last_error(tracker_.handle));

    const std::size_t n = config_.joints.size(), joints = robot.joint_count();
    jacobian.columns.assign(2 * n, 0.0);
    jacobian.measured.assign(n, false);
    jacobian.directions.assign(n, 0);
    std::vector<double> positions(joints);
    double now;
    if (Status s = robot.read_positions(positions.data(), &now); !s) return s;
    double x = box.x, y = box.y;  // the template's top-left corner where it was last found
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = config_.joints[i];
        const JointRange &range = config_.limits[j];
        // Away from the nearer limit, so the moves always fit.
        const double travel = config_.take_up_rad + config_.step_rad;
        const int direction = positions[j] + travel <= range.upper_rad ? 1 : -1;
        const double step = direction * config_.step_rad;
        if (!range.contains(positions[j] + direction * travel)) continue;  // the range is narrower than the moves
        amb_template_match match{};
        bool found = false;
        std::vector<double> targets = positions;
        if (config_.take_up_rad > 0) {  // the motor brought against the link in the move's direction
            targets[j] += direction * config_.take_up_rad;
            if (Status s = move(robot, targets); !s) return s;
            if (Status s = find_at_rest(camera, x, y, match, found); !s) return s;
        }
        if (found || config_.take_up_rad <= 0) {
            const double reference_x = found ? match.x : x, reference_y = found ? match.y : y;
            targets[j] += step;
            if (Status s = move(robot, targets); !s) return s;
            if (Status s = find_at_rest(camera, reference_x, reference_y, match, found); !s) return s;
            if (found) {
                // Eq. 4.6: x' = x + J delta_theta, one joint at a time.
                jacobian.columns[i] = (match.x - reference_x) / step;
                jacobian.columns[n + i] = (match.y - reference_y) / step;
                jacobian.measured[i] = true;
                jacobian.directions[i] = direction;
                x = match.x, y = match.y;
                positions = targets;
                continue;
            }
        }
        // The hand was lost: undo the moves and leave the column at zero.
        if (Status s = move(robot, positions); !s) return s;
        if (Status s = find_at_rest(camera, x, y, match, found); !s) return s;
        if (!found) return Status::error(Status::Code::not_found, "build jacobian: the hand is lost even after moving back");
        x = match.x, y = match.y;
    }
    jacobian.u = x + 0.5 * box.width;
    jacobian.v = y + 0.5 * box.height;
    return Status::ok();
}

}  // namespace amb::host
