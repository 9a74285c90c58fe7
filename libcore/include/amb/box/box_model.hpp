// box_model.hpp: the articulated model of a flat-pack box (Sec. 6.4.1); see amb/box.h for the model.
//
// Everything is stored twice: flat, in the box frame with every hinge at 0 (what the caller gave), and in
// the frame of the face each point belongs to (what the fitness projects: a face's pose times a point
// with z = 0). Faces are numbered 0 (the root) and h + 1 for hinge h. A face's flat frame is a plane
// rigid motion (origin and x direction); its transform relative to its parent's frame, flat, is kept too,
// so that the transforms for given hinge angles are one product per face, parents first.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "amb/box.h"
#include "amb/core/error_text.hpp"
#include "amb/core/memory_layout.hpp"

namespace amb {

class BoxModel {
public:
    using Config = amb_box_model_config;
    static constexpr std::int32_t kMaxFaces = AMB_BOX_MAX_HINGES + 1;

    // A rigid motion of the plane: p -> R(c, s) p + (x, y), R = [c -s; s c].
    struct PlaneFrame {
        double x = 0.0, y = 0.0, c = 1.0, s = 0.0;
    };

    static int check_config(const Config &config, ErrorText &why);
    static void lay_out(MemoryLayout &layout, const Config &config, BoxModel *self);
    explicit BoxModel(const Config &config) : config_(config) {}

    int set_outline(const double *points_xy, std::int32_t count, double *centre_xy);
    int set_hinges(const std::int32_t *pairs, std::int32_t count);

    // T_box_face for every face, hinge_angles_rad holding hinge_count() angles.
    void face_transforms(const double *hinge_angles_rad, Eigen::Matrix4d *T_box_faces) const;

    std::int32_t edge_point_count() const { return edge_count_; }
    std::int32_t hinge_count() const { return hinge_count_; }
    std::int32_t face_count() const { return hinge_count_ + 1; }
    std::int32_t interior_sample_count() const { return interior_count_; }
    const double *edge_points() const { return flat_xy_; }
    const double *edge_normals() const { return flat_normals_; }
    const std::int32_t *edge_point_faces() const { return edge_faces_; }
    const std::int32_t *hinges() const { return hinges_; }
    // In face coordinates, for the fitness.
    const double *local_edge_points() const { return local_xy_; }
    const double *local_edge_normals() const { return local_normals_; }
    const double *local_exterior_samples() const { return exterior_local_xy_; }  // one per edge point
    const double *local_interior_samples() const { return interior_local_xy_; }
    const std::int32_t *interior_sample_faces() const { return interior_faces_; }
    // The largest distance of an edge point from the box origin.
    double radius_m() const { return radius_m_; }
    const char *last_error() const { return error_.c_str(); }

private:
    int check_outline(const double *points_xy, std::int32_t count);
    int check_hinges(const std::int32_t *pairs, std::int32_t count);
    void place_interior_samples();
    // The deepest hinge whose side holds the point, -1 for the root (see box.h).
    std::int32_t hinge_of_edge_point(std::int32_t i) const;
    std::int32_t hinge_of_point(double x, double y) const;
    void build_faces();
    void to_face_coordinates();

    Config config_;
    ErrorText error_;
    std::int32_t edge_count_ = 0, hinge_count_ = 0, interior_count_ = 0;
    double radius_m_ = 0.0;
    // max_edge_points long (pairs: twice that).
    double *flat_xy_ = nullptr;
    double *flat_normals_ = nullptr;
    std::int32_t *edge_faces_ = nullptr;
    double *local_xy_ = nullptr;
    double *local_normals_ = nullptr;
    double *exterior_local_xy_ = nullptr;
    // max_interior_samples long.
    double *interior_flat_xy_ = nullptr;
    double *interior_local_xy_ = nullptr;
    std::int32_t *interior_faces_ = nullptr;
    // The hinges and the face tree.
    std::int32_t hinges_[2 * AMB_BOX_MAX_HINGES] = {};
    std::int32_t parent_face_[AMB_BOX_MAX_HINGES] = {};  // of face h + 1
    std::int32_t order_[AMB_BOX_MAX_HINGES] = {};        // hinges, parents before children
    PlaneFrame face_frames_[kMaxFaces];                  // flat, in the box frame
    PlaneFrame relative_frames_[AMB_BOX_MAX_HINGES];     // face h + 1 in its parent's frame, flat
};

}  // namespace amb

struct amb_box_model : amb::BoxModel {
    using BoxModel::BoxModel;
};
