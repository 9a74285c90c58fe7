// build_hand_model.hpp: BuildHandModel and TrackHand (Sec. 4.2.3, 4.2.3.3) over a Robot and a Camera.
//
// BuildHandModel starts from the centred pose with the hand's 2D box: it makes the first frame the model
// (beyond the thesis, only its part in the blocks that moved with the wave),
// then turns the wrist slowly to +turn, to -turn and back (2 x turn of the wrist seen, a frame about every
// degree at the default speed), each way stopping limit_margin_rad short of the wrist's limits, tracking
// every frame and merging every phi_model. Beyond the thesis, every
// tracked frame also counts, per surfel, whether it stayed where it was seen when made or followed the hand
// (HandTracker::observe_left_behind), and at the end the surfels shown staying go: what the hand's box held
// that the wrist does not turn (a wrist housing, the background). Only the wrist moves; the robot refuses
// any target outside its limits. With the tracker's static test on, the first view and each end of the turn
// are its reference views: a merge adds no point they show staying where it is (HandTracker).
//
// remove_what_stays_behind then turns each joint between the wrist joint and the hand (BERT's wrist flexion
// and deviation) up and down and back, within its limits less a margin, tracking the hand: what the wrist
// joint turns beside the hand (a wrist cover) is in the model and stays where it was while these joints
// turn. Before each joint's turns every surfel's place becomes where it is (HandTracker::mark_places); every
// tracked frame votes; after the joint's turns the surfels shown staying go. Rounds repeat it all: each
// tracks the turns better, with less left behind. With wrist_turn_rad, the wrist then turns that far each
// way (tracking, within its limits less the margin) and the rounds are made again there, and the wrist
// comes back: a cover that the wrist turns about its own axis (a forearm or wrist housing, round about the
// wrist's axis) looks to the wrist turn as if it followed the hand, so the model holds it all round, and
// from one wrist angle the camera sees only the half of it that faces it; a surfel can only be voted on
// where the camera sees its place.
//
// TrackHand is then the HandPoseSource the other behaviours use: each next() grabs a frame and tracks the
// hand in it.
#pragma once

#include <cstddef>
#include <vector>

#include "amb/host/camera.hpp"
#include "amb/host/robot.hpp"
#include "config/robot_config.hpp"
#include "hand_pose_source.hpp"
#include "hand_tracker.hpp"

namespace amb::host {

struct BuildHandModelConfig {
    std::size_t wrist_joint = 0;           // the joint that turns the hand in front of the camera
    JointRange limits{-3.14159265358979323846, 3.14159265358979323846};  // the wrist's (before homing: exploratory)
    double turn_rad = 3.14159265358979323846 / 2;  // each way from the centred pose ...
    double limit_margin_rad = 0.05;        // ... stopping this short of the limits
    double speed_rad_s = 0.52;             // about a degree per frame at 30 Hz
    std::vector<double> max_speeds_rad_s;  // every joint's; the held joints' commands ask no more (empty: speed_rad_s)
    double arrived_rad = 0.002;            // the wrist is at its target within this
    double frame_timeout_s = 1.0;
    int max_frames = 5000;                 // a turn gives up after this many frames
    double left_behind_tolerance_m = 0.003;  // of the stayed/followed votes; 0: keep what stays (the thesis)
};

struct BuildHandModelReport {
    int frames = 0;
    int merges = 0;
    int lost_frames = 0;
    int left_behind = 0;  // surfels removed as staying behind the turning hand
    double seconds = 0;  // on the camera's clock, first frame to last
};

// blocks (may be null): the hand's blocks by its wave, which the first model is made of (HandTracker::start).
Status build_hand_model(Robot &robot, Camera &camera, HandTracker &tracker, const amb_pixel_rect &hand_rect,
                        const HandBlocks *blocks, const BuildHandModelConfig &config, BuildHandModelReport &report);

struct DistalJoint {
    std::size_t joint = 0;  // the robot's joint index
    double lower_rad = 0, upper_rad = 0;  // its limits
};

struct DistalTurnsConfig {
    std::vector<DistalJoint> joints;  // the joints between the wrist joint and the hand
    double turn_rad = 0.35;           // each way from the current reading ...
    double limit_margin_rad = 0.05;   // ... stopping this short of the limits
    double speed_rad_s = 0.52;
    std::vector<double> max_speeds_rad_s;  // as BuildHandModelConfig's
    double arrived_rad = 0.002;
    double frame_timeout_s = 1.0;
    int max_frames = 5000;            // per turn
    int rounds = 2;
    double tolerance_m = 0.003;       // of the stayed/followed votes
    std::size_t wrist_joint = 0;      // the joint that turned the hand while its model was built ...
    JointRange wrist_limits{-3.14159265358979323846, 3.14159265358979323846};
    double wrist_turn_rad = 0;        // ... turned this far each way for the rounds again; 0: not turned
};

struct DistalTurnsReport {
    int frames = 0;
    int lost_frames = 0;
    int removed = 0;  // surfels removed as staying behind
};

Status remove_what_stays_behind(Robot &robot, Camera &camera, HandTracker &tracker, const DistalTurnsConfig &config,
                                DistalTurnsReport &report);

class TrackHand : public HandPoseSource {
public:
    TrackHand(Camera &camera, HandTracker &tracker, double frame_timeout_s = 1.0)
        : camera_(camera), tracker_(tracker), frame_timeout_s_(frame_timeout_s) {}
    Status next(HandObservation &observation) override;

private:
    Camera &camera_;
    HandTracker &tracker_;
    double frame_timeout_s_;
};

}  // namespace amb::host
