// kdtree_icp.hpp: ICP for unorganised clouds (scans that are not depth images), Sec. 5.1.5.
//
// Each iteration moves the source by the current estimate, finds each source point's nearest target point
// in a kd-tree (FLANN, exact search), drops pairs farther apart than the stage's gate, and takes one step of
// libcore's solvers: Eq. 5.2 (point-to-point, closed form) or Eq. 4.9 (point-to-plane, linearised, against
// the target's normals, estimated from the target's neighbours when it has none).
//
// Defaults a user need not tune, because they come from the clouds themselves:
// - Gates, coarse to fine. A single gate cannot be right for a start that is centimetres off and for the
//   last tenth of a millimetre: a wide gate pairs points of the source that the target never saw with the
//   target's rim and drags the estimate off; a narrow one finds no pairs until the clouds are already close.
//   So the stages halve the gate from coarse_gate_spacings down to fine_gate_spacings times the target's
//   point spacing (the median distance from a target point to its nearest neighbour), each stage iterated
//   until it converges. max_distance_m and min_distance_m, when set, replace either end.
// - Robust weights. Within a stage each pair is weighted by Tukey's biweight of how far apart its points are,
//   c(r) = (1 - (r / g)^2)^2 for r < g, the stage's gate g (iteratively reweighted least squares): pairs
//   near the gate, most of them wrong, pull little, and the weight is soft where the gate is a cliff. The
//   distance apart, not the point-to-plane residual, judges the pairing: a source point the target never
//   saw pairs with the target's rim at a small residual along the rim's normal but far from it. With
//   point-to-point the same weight favours pairs whose samples happen to coincide, a bias of the
//   sampling, so on sparse clouds (gates of a few spacings) loss none may serve it better.
// - Only finite points (and, with normals, finite non-zero normals) take part; the rest are counted and left.
//
// A stage has converged when a step turns the source by less than converged_rotation_rad and moves its
// centroid by less than converged_translation_m, or when an iteration finds the same number of pairs within
// the gate as the one before and their RMS residual changed by converged_relative_residual or less (as
// Open3D's ICP stops; point-to-point creeps along a surface in ever smaller steps, and the step test alone
// lets it run to max_iterations). The target's tree and the working buffers are made once,
// in set_target and the first align; iterations reuse them.
#pragma once

#include <flann/flann.hpp>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "amb/host/status.hpp"
#include "point_cloud_ply.hpp"

namespace amb::host {

enum class IcpMethod { point_to_point, point_to_plane };
enum class RobustLoss { none, tukey };

struct KdTreeIcpOptions {
    IcpMethod method = IcpMethod::point_to_plane;
    RobustLoss loss = RobustLoss::tukey;
    double max_distance_m = 0;          // the first stage's gate; 0: coarse_gate_spacings point spacings
    double min_distance_m = 0;          // the last stage's gate; 0: fine_gate_spacings point spacings
    double coarse_gate_spacings = 32;
    double fine_gate_spacings = 2;
    int max_iterations = 30;            // per stage (as Open3D's ICP has it)
    double converged_rotation_rad = 1e-6;
    double converged_translation_m = 1e-7;
    double converged_relative_residual = 1e-6;
    int normal_neighbours = 12;  // neighbours of a target point that fix its normal when the target has none
};

struct RegistrationResult {
    Eigen::Matrix4d T_target_source = Eigen::Matrix4d::Identity();
    double residual_m = 0;      // RMS distance of the last stage's inlier pairs (point-to-plane: along the normals)
    double inlier_fraction = 0; // of the valid source points, at the last iteration
    int iterations = 0;         // over all stages
    bool converged = false;     // the last stage converged
    double point_spacing_m = 0; // the target's median nearest-neighbour distance
    std::vector<double> gates_m;  // the stages' gates, coarsest first
    std::size_t source_points_used = 0, source_points_invalid = 0;
};

class KdTreeIcp {
public:
    explicit KdTreeIcp(const KdTreeIcpOptions &options);
    ~KdTreeIcp();
    // The cloud to align with; its normals are estimated here when the method needs them and it has none.
    Status set_target(const PointCloud &target);
    // Aligns source with the target, starting from T_init (source frame to target frame).
    Status align(const PointCloud &source, const Eigen::Matrix4d &T_init, RegistrationResult &result);
    const std::vector<float> &target_normals() const { return target_normals_; }
    std::size_t target_points_invalid() const { return target_invalid_; }
    double target_point_spacing_m() const { return target_spacing_m_; }

private:
    void estimate_target_normals();
    double measure_target_spacing() const;
    std::vector<double> gates() const;
    // One stage at gate_m, moving T on; a fault when the pairs within the gate no longer fix a motion.
    Status run_stage(double gate_m, Eigen::Matrix4d &T, RegistrationResult &result);

    KdTreeIcpOptions options_;
    std::vector<float> target_points_, target_normals_;
    std::size_t target_invalid_ = 0;
    double target_spacing_m_ = 0;
    std::unique_ptr<flann::Index<flann::L2<float>>> index_;
    std::vector<float> source_points_, moved_;
    Eigen::Vector3d source_centroid_ = Eigen::Vector3d::Zero();
    std::vector<std::size_t> nearest_;
    std::vector<float> distances_sq_;
};

}  // namespace amb::host
