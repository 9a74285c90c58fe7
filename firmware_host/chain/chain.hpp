// chain.hpp: the layers of model building run as one program (Sec. 4.2: "each enabled by the last").
//
// A layer is one behaviour of the thesis with its inputs and outputs made explicit:
//
//   find_hand    LocateHandWithWave (Sec. 4.2.1)       -> the hand's box in the image
//   centre       CentreHand, Algorithm 1 (Sec. 4.2.2)  -> the hand's box at the image centre, the joints there
//   hand_model   BuildHandModel (Sec. 4.2.3)           -> the hand's surfel model, tracked
//   kinematics   IdentifyKinematics (Sec. 4.2.4)       -> the kinematic model (JSON, URDF, DH table)
//
// Each layer reads only what earlier layers left in ChainProducts and the robot's own readings, adds its
// own products there and writes its files into the models folder (every file atomically). The chain runs
// the layers in order over a Robot and a Camera; a layer that fails stops it with its reason, and what the
// earlier layers produced stays as it is. run.jsonl in the folder holds one record per layer (LayerRecord),
// rewritten atomically after each.
//
// --resume: a layer whose record says it finished, whose inputs (its settings, the robot description and
// the files of the layers before it) are unchanged and whose files are intact is not run again; its
// products are read back from its files and the robot is moved back to the joints it ended at. The first
// layer that cannot be reused, and every one after it, runs.
//
// A new layer (homing in front, boxes and text after) is one more Layer in make_layer and behaviour_tables;
// no other layer changes, because each finds what it needs in ChainProducts or says what is missing.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "amb/host/camera.hpp"
#include "amb/host/robot.hpp"
#include "config/robot_config.hpp"
#include "behaviour_settings.hpp"
#include "hand_tracker.hpp"
#include "locate_hand_with_wave.hpp"
#include "models/kinematic_model.hpp"
#include "models_folder.hpp"

namespace amb::host {

// What the layers have produced so far.
struct ChainProducts {
    std::optional<HandLocation> hand;       // the hand's latest box by its wave (find_hand, centre)
    std::vector<double> hand_readings;      // the joints where it was seen
    bool centred = false;                   // centre brought it within epsilon_hand of the image centre
    std::unique_ptr<HandTracker> tracker;   // the hand's surfel model, tracking the hand (hand_model)
    std::optional<KinematicModel> kinematics;  // (kinematics)
};

// Reports a chain's progress and asks whether to stop (a signal, a caller).
class ChainMonitor {
public:
    virtual ~ChainMonitor() = default;
    virtual void progress(const std::string &layer, const std::string &message) { (void)layer, (void)message; }
    // Checked before every camera frame; true stops the running layer at once (it fails "stopped").
    virtual bool stop_requested() { return false; }
};

// What a layer works with.
struct LayerContext {
    Robot &robot;
    Camera &camera;             // frames counted and reported, stop requests checked at every grab
    const RobotConfig &robot_config;
    const BehaviourSettings &settings;
    ModelsFolder &folder;
    ChainProducts &products;
    // What the layer is doing now, for the progress lines ("wrist turn", "sweeping shoulder_flexion").
    std::function<void(const std::string &)> set_step;
};

class Layer {
public:
    virtual ~Layer() = default;
    virtual std::string name() const = 0;
    // What the layer needs from earlier ones, in words, or "" when ChainProducts holds it.
    virtual std::string missing_input(const ChainProducts &products) const = 0;
    // Runs the layer; figures go into record.figures, files through context.folder. A failure (the hand not
    // found, a joint's sweep not converging, the camera silent) is the returned status.
    virtual Status run(LayerContext &context, LayerRecord &record) = 0;
    // Reads a finished run's products back from its files (--resume).
    virtual Status load(LayerContext &context, const LayerRecord &record) = 0;
};

// The layer of that name (one of behaviour_tables()), or null.
std::unique_ptr<Layer> make_layer(const std::string &name);

struct ChainOptions {
    std::vector<std::string> layers;  // the layers to run, a subset of behaviour_tables(); empty: all
    bool resume = false;              // reuse finished layers of the folder's run.jsonl
    std::string overrides_toml;       // merged over the robot description's [behaviours] tables
};

struct ChainResult {
    bool ok = false;                  // every selected layer finished
    std::string failed_layer, reason; // the layer that stopped the chain and why
    std::vector<LayerRecord> records; // every layer run or reused, in order (as run.jsonl)
};

// Runs the chain. The status is an error only when the chain cannot start (bad settings or layer names, a
// folder that holds another run or a corrupt one to resume, a layer whose inputs no earlier layer gives);
// a layer's failure is in the result.
Status run_chain(Robot &robot, Camera &camera, const RobotConfig &robot_config, const std::string &folder,
                 const ChainOptions &options, ChainMonitor &monitor, ChainResult &result);

}  // namespace amb::host
