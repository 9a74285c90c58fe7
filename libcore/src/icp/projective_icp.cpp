// projective_icp.cpp: the iterations of projective point-to-plane ICP (Sec. 4.2.3.1).
#include "amb/icp/projective_icp.hpp"

#include <cmath>

#include "amb/icp/point_to_plane.hpp"
#include "amb/icp/projective_association.hpp"

namespace amb {
namespace {

constexpr double kKeepMatchesScale = 10.0;

// The model's centroid: the pivot of the linearised rotation.
Eigen::Vector3d centroid(const amb_oriented_points &model) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::int32_t i = 0; i < model.count; ++i)
        sum += Eigen::Map<const Eigen::Vector3f>(model.positions + 3 * i).cast<double>();
    return model.count > 0 ? Eigen::Vector3d(sum / model.count) : sum;
}

}  // namespace

int ProjectiveIcp::check_config(const Config &c, ErrorText &why) {
    if (c.max_points <= 0) return why.fail(AMB_E_INVALID_ARGUMENT, "max_points %d must be > 0", c.max_points);
    if (c.camera.width <= 0 || c.camera.height <= 0 || !(c.camera.fx > 0) || !(c.camera.fy > 0) ||
        !std::isfinite(c.camera.cx) || !std::isfinite(c.camera.cy))
        return why.fail(AMB_E_INVALID_ARGUMENT, "camera %dx%d fx=%g fy=%g is not a usable pinhole camera",
                        c.camera.width, c.camera.height, c.camera.fx, c.camera.fy);
    if (c.max_iterations <= 0)
        return why.fail(AMB_E_INVALID_ARGUMENT, "max_iterations %d must be > 0", c.max_iterations);
    if (!(c.max_distance_m > 0) || !std::isfinite(c.max_distance_m))
        return why.fail(AMB_E_INVALID_ARGUMENT, "max_distance_m %g must be > 0", c.max_distance_m);
    if (!(c.max_normal_angle_rad > 0 && c.max_normal_angle_rad <= M_PI))
        return why.fail(AMB_E_INVALID_ARGUMENT, "max_normal_angle_rad %g must be in (0, pi]", c.max_normal_angle_rad);
    if (!(c.converged_rotation_rad >= 0) || !(c.converged_translation_m >= 0))
        return why.fail(AMB_E_INVALID_ARGUMENT, "convergence thresholds %g rad, %g m must be >= 0",
                        c.converged_rotation_rad, c.converged_translation_m);
    if (c.min_inliers < 6) return why.fail(AMB_E_INVALID_ARGUMENT, "min_inliers %d must be >= 6", c.min_inliers);
    if (!(c.fine_max_distance_m >= 0) || c.fine_max_distance_m > c.max_distance_m)
        return why.fail(AMB_E_INVALID_ARGUMENT, "fine_max_distance_m %g must be in [0, max_distance_m %g]",
                        c.fine_max_distance_m, c.max_distance_m);
    if (c.coarse_stride < 0 || c.coarse_stride > 64)
        return why.fail(AMB_E_INVALID_ARGUMENT, "coarse_stride %d must be in [0, 64]", c.coarse_stride);
    if (!(c.min_inlier_fraction >= 0 && c.min_inlier_fraction <= 1))
        return why.fail(AMB_E_INVALID_ARGUMENT, "min_inlier_fraction %g must be in [0, 1]", c.min_inlier_fraction);
    return AMB_OK;
}

void ProjectiveIcp::lay_out(MemoryLayout &layout, const Config &c, ProjectiveIcp *self) {
    float *nearest_depth = layout.take<float>(static_cast<std::size_t>(c.max_points));
    std::int32_t *model_of_point = layout.take<std::int32_t>(static_cast<std::size_t>(c.max_points));
    float *projected_u = layout.take<float>(static_cast<std::size_t>(c.max_points));
    float *projected_v = layout.take<float>(static_cast<std::size_t>(c.max_points));
    if (!self) return;
    self->nearest_depth_ = nearest_depth;
    self->model_of_point_ = model_of_point;
    self->projected_u_ = projected_u;
    self->projected_v_ = projected_v;
}

int ProjectiveIcp::align(const amb_oriented_points &model, const DepthCloud &frame, const Matrix4 &T_guess,
                         amb_icp_result &result) {
    const amb_intrinsics &k = config_.camera, &fk = frame.camera();
    if (fk.width != k.width || fk.height != k.height || fk.fx != k.fx || fk.fy != k.fy || fk.cx != k.cx || fk.cy != k.cy)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "the frame's camera differs from the configured one");
    if (frame.size() > config_.max_points)
        return error_.fail(AMB_E_CAPACITY, "frame of %d points exceeds max_points %d", frame.size(), config_.max_points);
    if (model.count < 0 || (model.count > 0 && (!model.positions || !model.normals)))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "model of %d points has no arrays", model.count);
    if (!is_rigid_transform(T_guess)) return error_.fail(AMB_E_INVALID_ARGUMENT, "T_guess is not a rigid transform");

    result = amb_icp_result{};
    transform_to_row_major(T_guess, result.T_cam_model);
    const float cos_max_angle = static_cast<float>(std::cos(config_.max_normal_angle_rad));
    float max_distance_sq = static_cast<float>(config_.max_distance_m * config_.max_distance_m);
    const double fine_distance = config_.fine_max_distance_m > 0 ? config_.fine_max_distance_m : config_.max_distance_m;
    const Eigen::Vector3d model_centroid = centroid(model);
    const float *points = frame.points(), *normals = frame.normals();
    Matrix4 T = T_guess, previous_step = Matrix4::Identity();
    std::int32_t stride = config_.coarse_stride > 1 ? config_.coarse_stride : 1, visible = 0;
    // The first phase: every stride-th model point, pairs up to max_distance_m apart; none when it would
    // equal the second.
    bool first_phase = stride > 1 || fine_distance < config_.max_distance_m;
    bool reassociate = true;
    for (std::int32_t iteration = 1; iteration <= config_.max_iterations; ++iteration) {
        const ModelPose pose{T.topLeftCorner<3, 3>().cast<float>(), T.topRightCorner<3, 1>().cast<float>()};
        const Projections projections{projected_u_, projected_v_};
        if (reassociate)
            visible = associate_projectively(model, pose, frame, nearest_depth_, model_of_point_,
                                             config_.subpixel_matching ? &projections : nullptr, stride);
        else if (config_.subpixel_matching)
            reproject_matches(model, pose, frame, model_of_point_, projections);
        // Eq. 4.9: eta(i) = 1 for a model point matched to a frame point that passes the outlier tests.
        const Eigen::Vector3d pivot = T.topLeftCorner<3, 3>() * model_centroid + T.topRightCorner<3, 1>();
        PointToPlaneSystem system(pivot);
        for (std::int32_t j = 0; j < frame.size(); ++j) {
            const std::int32_t i = model_of_point_[j];
            if (i < 0) continue;
            const Eigen::Vector3f s = pose.position(model, i), s_normal = pose.normal(model, i);
            Eigen::Vector3f d = Eigen::Map<const Eigen::Vector3f>(points + 3 * j);
            Eigen::Vector3f n = Eigen::Map<const Eigen::Vector3f>(normals + 3 * j);
            if (config_.subpixel_matching) interpolate_frame(frame, projected_u_[j], projected_v_[j], d, n);
            if ((s - d).squaredNorm() > max_distance_sq || s_normal.dot(n) < cos_max_angle) continue;
            system.add(s, d, config_.model_normals ? s_normal : n);
        }
        result.iterations = iteration;
        result.visible = visible * stride;
        result.inliers = system.pairs() * stride;
        result.residual_m = system.pairs() > 0 ? std::sqrt(system.squared_error() / system.pairs()) : 0.0;
        Matrix4 step;
        if (result.inliers < config_.min_inliers || result.inliers < config_.min_inlier_fraction * frame.size() ||
            !system.solve(step)) {
            result.lost = 1;
            transform_to_row_major(T_guess, result.T_cam_model);
            return error_.fail(AMB_E_LOST, "lost: %d inliers for %d frame points and %d visible model points",
                               result.inliers, frame.size(), result.visible);
        }
        T = step * T;
        // Re-orthonormalise against the drift of many products.
        const Eigen::Quaterniond q(Eigen::Matrix3d(T.topLeftCorner<3, 3>()));
        T.topLeftCorner<3, 3>() = q.normalized().toRotationMatrix();
        transform_to_row_major(T, result.T_cam_model);
        // A motion is small when it turns the model and moves its centroid less than scale times the
        // thresholds.
        auto small = [&](const Matrix4 &motion, double scale) {
            const double moved = (motion.topLeftCorner<3, 3>() * pivot + motion.topRightCorner<3, 1>() - pivot).norm();
            return rotation_angle(motion) < scale * config_.converged_rotation_rad &&
                   moved < scale * config_.converged_translation_m;
        };
        // A step within kKeepMatchesScale times the thresholds moves the model by a fraction of a pixel: the matches
        // stay as they are, and only their projections follow the pose.
        reassociate = !small(step, kKeepMatchesScale);
        if (first_phase) {
            // The first phase ends when its steps come within ten times the thresholds.
            if (small(step, 10.0)) {
                first_phase = false;
                stride = 1;
                max_distance_sq = static_cast<float>(fine_distance * fine_distance);
                reassociate = true;
            }
            continue;
        }
        // Converged when a step, or two successive steps together (the estimate alternating between two
        // sets of inliers), are small.
        if (small(step, 1.0) || small(step * previous_step, 1.0)) {
            result.converged = 1;
            error_.clear();
            return AMB_OK;
        }
        previous_step = step;
    }
    return error_.fail(AMB_E_NOT_CONVERGED, "not converged after %d iterations", config_.max_iterations);
}

}  // namespace amb
