// wave_episode.cpp: hold, wave, record, settle, detect (Sec. 4.2.1, Eq. 4.1-4.5).
#include "wave_episode.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace amb::host {
namespace {

constexpr int kMaxDelays = 64;

Status invalid(const std::string &why) { return Status::error(Status::Code::invalid_argument, "wave episode: " + why); }

}  // namespace

Status WaveEpisode::create(const WaveEpisodeConfig &config, std::unique_ptr<WaveEpisode> &out) {
    if (config.limits.empty() || config.limits.size() != config.max_speeds_rad_s.size())
        return invalid("limits and max_speeds_rad_s must give every joint");
    if (!(config.camera_rate_hz > 0)) return invalid("camera_rate_hz must be > 0");
    if (!(config.max_episode_s > 0)) return invalid("max_episode_s must be > 0");
    std::unique_ptr<WaveEpisode> made(new WaveEpisode(config));
    const amb_block_flow_config flow{config.camera.width, config.camera.height, config.search_radius_px,
                                     AMB_FLOW_KERNEL_AUTO, config.subpixel, config.still_margin,
                                     config.normalise_brightness ? 1 : 0};
    if (Status s = made->flow_.create(flow, amb_block_flow_check_config, amb_block_flow_bytes_required,
                                      amb_block_flow_init, "block flow");
        !s)
        return s;
    const amb_wave_config wave{amb_block_flow_blocks_x(made->flow_.handle), amb_block_flow_blocks_y(made->flow_.handle),
                               AMB_FLOW_BLOCK_SIZE, static_cast<std::int32_t>(std::ceil(config.max_episode_s * config.camera_rate_hz)),
                               kMaxDelays, config.lambda_hand, config.smoothing_frames};
    if (Status s = made->wave_.create(wave, amb_wave_check_config, amb_wave_bytes_required, amb_wave_init, "wave detector");
        !s)
        return s;
    made->grey_.resize(static_cast<std::size_t>(config.camera.width) * config.camera.height);
    out = std::move(made);
    return Status::ok();
}

Status WaveEpisode::grab_grey(Camera &camera, Frame &frame) {
    if (Status s = camera.grab(frame, config_.frame_timeout_s); !s) return s;
    if (frame.width != config_.camera.width || frame.height != config_.camera.height || !frame.rgb)
        return Status::error(Status::Code::device_error, "wave episode: the camera gave a frame of another size");
    if (amb_grey_from_rgb(frame.rgb, frame.width, frame.height, 3 * frame.width, grey_.data(), frame.width) != AMB_OK)
        return Status::error(Status::Code::fault, "wave episode: grey conversion failed");
    const amb_grey_image image{grey_.data(), frame.width, frame.height, frame.width};
    if (amb_block_flow_push(flow_.handle, &image) != AMB_OK)
        return Status::error(Status::Code::fault, std::string("wave episode: ") + amb_block_flow_last_error(flow_.handle));
    return Status::ok();
}

Status WaveEpisode::command(Robot &robot, const std::vector<double> &targets) {
    for (std::size_t j = 0; j < targets.size(); ++j)
        if (!config_.limits[j].contains(targets[j]))
            return Status::error(Status::Code::out_of_limits,
                                 "wave episode: target of joint " + robot.joint_name(j) + " leaves its limits");
    return robot.command_positions(targets.data(), config_.max_speeds_rad_s.data());
}

Status WaveEpisode::run(Robot &robot, Camera &camera, const WaveMotion &motion, WaveEpisodeResult &result) {
    const std::size_t joints = config_.limits.size();
    if (robot.joint_count() != joints) return invalid("the robot's joint count differs from the configuration's");
    if (motion.joint >= joints) return invalid("the wave joint is not a joint of the robot");
    if (!(motion.amplitude_rad > 0) || !(motion.frequency_hz > 0) || !(motion.cycles > 0) || motion.hold_s < 0 ||
        motion.settle_s < 0)
        return invalid("amplitude, frequency and cycles must be > 0, hold and settle >= 0");
    const double duration = motion.hold_s + motion.cycles / motion.frequency_hz + motion.settle_s;
    if (duration > config_.max_episode_s) return invalid("the wave is longer than max_episode_s");

    std::vector<double> base(joints);
    double now = 0.0;
    if (Status s = robot.read_positions(base.data(), &now); !s) return s;
    // Centre the wave on the wrist, moved inwards where A would leave the limits (Eq. 4.1 around the centre).
    const JointRange &range = config_.limits[motion.joint];
    if (range.lower_rad + motion.amplitude_rad > range.upper_rad - motion.amplitude_rad)
        return invalid("the amplitude does not fit within the wave joint's limits");
    const double centre = std::clamp(base[motion.joint], range.lower_rad + motion.amplitude_rad,
                                     range.upper_rad - motion.amplitude_rad);
    for (std::size_t j = 0; j < joints; ++j) base[j] = std::clamp(base[j], config_.limits[j].lower_rad, config_.limits[j].upper_rad);
    base[motion.joint] = centre;
    if (Status s = command(robot, base); !s) return s;
    if (Status s = robot.wait_until_settled(10.0); !s) return s;

    amb_block_flow_restart(flow_.handle);
    amb_wave_begin(wave_.handle);
    Frame frame;
    if (Status s = grab_grey(camera, frame); !s) return s;
    const double wave_start = frame.time_s + motion.hold_s;
    const double wave_end = wave_start + motion.cycles / motion.frequency_hz;
    const double stop = wave_end + motion.settle_s;
    double previous_time = frame.time_s, period = 1.0 / config_.camera_rate_hz;
    std::vector<double> targets = base;
    while (true) {
        // The wrist's target for the next frame, Eq. 4.1 while the wave plays, the centre outside it.
        const double t = previous_time + period - wave_start;
        const bool playing = t >= 0.0 && previous_time + period <= wave_end;
        targets[motion.joint] = centre + (playing ? motion.amplitude_rad * std::sin(2.0 * M_PI * motion.frequency_hz * t) : 0.0);
        if (Status s = command(robot, targets); !s) return s;
        if (Status s = grab_grey(camera, frame); !s) return s;
        if (frame.time_s > previous_time) period = frame.time_s - previous_time;
        const int added = amb_wave_add_motion(wave_.handle, amb_block_flow_motions(flow_.handle),
                                              amb_block_flow_blocks_x(flow_.handle) * amb_block_flow_blocks_y(flow_.handle),
                                              0.5 * (previous_time + frame.time_s));
        if (added != AMB_OK)
            return Status::error(Status::Code::fault, std::string("wave episode: ") + amb_wave_last_error(wave_.handle));
        previous_time = frame.time_s;
        if (frame.time_s >= stop) break;
    }
    targets[motion.joint] = centre;
    if (Status s = command(robot, targets); !s) return s;
    if (Status s = robot.wait_until_settled(10.0); !s) return s;

    // Delays one frame apart over one period (Sec. 4.2.1, Fig. 4.2).
    const int delays = std::clamp(static_cast<int>(std::lround(config_.camera_rate_hz / motion.frequency_hz)), 4, kMaxDelays);
    result.motion = motion;
    result.signal = {motion.frequency_hz, wave_start, motion.cycles, delays};
    amb_wave_detection detection{};
    if (amb_wave_detect(wave_.handle, &result.signal, &detection) != AMB_OK)
        return Status::error(Status::Code::fault, std::string("wave episode: ") + amb_wave_last_error(wave_.handle));
    collect(detection, result);
    result.rest_image = grey_;
    result.rest_time_s = frame.time_s;
    return Status::ok();
}

void WaveEpisode::collect(const amb_wave_detection &detection, WaveEpisodeResult &result) const {
    result.blocks_x = amb_block_flow_blocks_x(flow_.handle);
    result.blocks_y = amb_block_flow_blocks_y(flow_.handle);
    result.frames = amb_wave_frames(wave_.handle);
    const std::size_t blocks = static_cast<std::size_t>(result.blocks_x) * result.blocks_y;
    result.components.resize(static_cast<std::size_t>(detection.components));
    for (std::int32_t i = 0; i < detection.components; ++i) amb_wave_component_at(wave_.handle, i, &result.components[i]);
    result.labels.assign(amb_wave_labels(wave_.handle), amb_wave_labels(wave_.handle) + blocks);
    result.ncc_x.assign(amb_wave_ncc_x(wave_.handle), amb_wave_ncc_x(wave_.handle) + blocks);
    result.ncc_y.assign(amb_wave_ncc_y(wave_.handle), amb_wave_ncc_y(wave_.handle) + blocks);
}

}  // namespace amb::host
