// kdtree_icp.hpp: ICP for unorganised clouds (scans that are not depth images), Sec. 5.1.5.
//
// Each iteration moves the source by the current estimate, finds each source point's nearest target point
// in a kd-tree (FLANN, exact search), drops pairs farther apart than max_distance_m, and takes one step of
// libcore's solvers: Eq. 5.2 (point-to-point, closed form) or Eq. 4.9 (point-to-plane, linearised, against
// the target's normals, estimated from the target's neighbours when it has none). It has converged when a
// step turns the source by less than converged_rotation_rad and moves its centroid by less than
// converged_translation_m. The target's tree and the working buffers are made once, in set_target and
// the first align; iterations reuse them.
#pragma once

#include <flann/flann.hpp>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "amb/host/status.hpp"
#include "point_cloud_ply.hpp"

namespace amb::host {

enum class IcpMethod { point_to_point, point_to_plane };

struct KdTreeIcpOptions {
    IcpMethod method = IcpMethod::point_to_plane;
    double max_distance_m = 0.01;
    int max_iterations = 60;
    double converged_rotation_rad = 1e-6;
    double converged_translation_m = 1e-7;
    int normal_neighbours = 12;  // neighbours of a target point that fix its normal when the target has none
};

struct RegistrationResult {
    Eigen::Matrix4d T_target_source = Eigen::Matrix4d::Identity();
    double residual_m = 0;      // RMS distance of the inlier pairs (point-to-plane: along the normals)
    double inlier_fraction = 0; // of the source points, at the last iteration
    int iterations = 0;
    bool converged = false;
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

private:
    void estimate_target_normals();

    KdTreeIcpOptions options_;
    std::vector<float> target_points_, target_normals_;
    std::unique_ptr<flann::Index<flann::L2<float>>> index_;
    std::vector<float> moved_;
    std::vector<std::size_t> nearest_;
    std::vector<float> distances_sq_;
};

}  // namespace amb::host
