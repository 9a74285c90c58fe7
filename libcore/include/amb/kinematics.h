/*
 * kinematics.h: screws, joint axes from tracked sweeps, and the arm's kinematic chain (Sec. 4.2.4).
 *
 * The robot learns its kinematics in camera space. It sweeps one joint at a time while tracking its
 * hand; every tracked motion is a screw (Chasles' theorem: a rotation about an axis and a translation
 * along it, Eq. 4.10-4.19), and the screw's axis is the joint's axis. With every joint's axis measured at
 * one reference pose, and the hand's pose at that pose, the arm is a zero-reference model (Mooring et al.
 * 1991): forward kinematics is a product of exponentials, T(q) = exp(xi_1 dq_1) ... exp(xi_n dq_n) M,
 * where dq_i is joint i's reading minus its reading at the reference pose. The model converts to
 * Denavit-Hartenberg parameters and drives damped-least-squares inverse kinematics to camera-space
 * targets within the joint limits.
 *
 * Transforms are 4x4 row-major arrays of 16 doubles; T_a_b maps points of frame b into frame a. Joint
 * readings are radians (revolute) or metres (prismatic).
 *
 * Pure functions (screws, DH) take a caller buffer for the text of what went wrong (may be NULL). The
 * two stateful components (the axis fit and the chain) follow the fixed-memory rules of amb.h.
 */
#ifndef AMB_KINEMATICS_H
#define AMB_KINEMATICS_H

#include "amb/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- screws (Sec. 4.2.4.1-4.2.4.2) ---------------------------------------------------------- */

typedef enum amb_screw_kind {
    AMB_SCREW_ROTATION = 0,    /* a rotation about direction through point, and a displacement along it */
    AMB_SCREW_TRANSLATION = 1, /* no rotation: a displacement along direction; point is the reference */
    AMB_SCREW_IDENTITY = 2     /* no motion at all: direction is (0, 0, 1) by convention, angle 0 */
} amb_screw_kind;

typedef struct amb_screw {
    int32_t kind;          /* an amb_screw_kind */
    double direction[3];   /* s, unit */
    double point[3];       /* s0, a point on the axis */
    double angle_rad;      /* theta, right-handed about direction */
    double displacement_m; /* d_s, along direction */
} amb_screw;

/* Eq. 4.10: the transform of a screw (kind is ignored; direction must be unit within 1e-6). */
int amb_screw_to_transform(const amb_screw *screw, double transform[16], char *why, size_t why_bytes);

/* Eq. 4.13-4.19: the screw of a rigid transform. The angle is in [0, pi] (the direction carries the
 * sense); the point is the one on the axis nearest reference_point (NULL: the origin). A rotation of at
 * most min_angle_rad is taken as none (AMB_SCREW_TRANSLATION, point = reference_point); a translation of
 * at most 1e-12 m with it is AMB_SCREW_IDENTITY. The rotation block must be orthonormal within 1e-6 and
 * the last row (0, 0, 0, 1). */
int amb_screw_from_transform(const double transform[16], const double reference_point[3], double min_angle_rad,
                             amb_screw *screw, char *why, size_t why_bytes);

/* ---- joints ------------------------------------------------------------------------------- */

typedef enum amb_joint_type { AMB_JOINT_REVOLUTE = 0, AMB_JOINT_PRISMATIC = 1 } amb_joint_type;

/* One joint of a zero-reference model, in camera space at the reference pose. */
typedef struct amb_joint {
    int32_t type;               /* an amb_joint_type */
    int32_t robot_joint;        /* which entry of the robot's vector of joint readings drives this joint */
    double direction[3];        /* unit axis; a positive reading change turns (or slides) about it */
    double point[3];            /* a point on the axis (for a prismatic joint it places the DH line) */
    double reference_position;  /* the joint's reading at the reference pose */
} amb_joint;

/* ---- axis fit: one joint's axis from every tracked pose of a sweep (Sec. 4.2.4, 5.1.5) ------- */

/* Collects (hand pose, joint reading) pairs of one sweep, every other joint still, and fits the axis to
 * all of them in the least-squares sense (not only to the first and last), with its uncertainty. */
typedef struct amb_axis_fit amb_axis_fit;

typedef struct amb_axis_fit_config {
    int32_t max_poses;       /* capacity; one more is AMB_E_CAPACITY */
    double min_rotation_rad; /* a sweep whose hand turns less than this is a prismatic joint */
    /* 1: the readings are the joint's angles (calibrated encoders), and a revolute axis is refined against
     * every pose with those angles (see axis_fit.hpp); 0: the tracked rotations alone give the angles. */
    int32_t angles_from_readings;
} amb_axis_fit_config;

typedef struct amb_axis_estimate {
    amb_joint joint;              /* type, direction (oriented so readings and motion agree), point */
    int32_t poses;                /* how many poses the fit used */
    double motion_per_reading;    /* measured angle (m) per unit of reading change: 1 for a good sweep */
    double motion_range;          /* measured rotation (rad) or translation (m) between the extremes */
    double direction_sigma_rad;   /* one standard deviation of the direction, from the residuals */
    double point_sigma_m;         /* one standard deviation of the axis position at the point */
    double motion_rms;            /* RMS of the measured motion about the line fitted to the readings */
    double pitch_m_per_rad;       /* translation along the axis per radian (revolute; ~0 for a good joint) */
} amb_axis_estimate;

int amb_axis_fit_check_config(const amb_axis_fit_config *config, char *text, size_t text_bytes);
size_t amb_axis_fit_bytes_required(const amb_axis_fit_config *config);
int amb_axis_fit_init(void *memory, size_t bytes, const amb_axis_fit_config *config, amb_axis_fit **out);
const char *amb_axis_fit_last_error(const amb_axis_fit *fit);

/* Forgets every pose. */
void amb_axis_fit_reset(amb_axis_fit *fit);
/* Adds the hand's pose in camera space with the joint's reading at that moment. */
int amb_axis_fit_add(amb_axis_fit *fit, const double T_cam_hand[16], double reading);
int32_t amb_axis_fit_count(const amb_axis_fit *fit);
/* Fits the axis; the point is the one nearest reference_point (NULL: the mean hand position). Needs at
 * least 3 poses whose readings differ. estimate->joint.robot_joint and reference_position are set to
 * -1 and the first reading; the caller sets them. */
int amb_axis_fit_solve(amb_axis_fit *fit, const double reference_point[3], amb_axis_estimate *estimate);

/* ---- kinematic chain: the zero-reference model (Mooring et al. 1991) ------------------------- */

typedef struct amb_chain amb_chain;

typedef struct amb_chain_config {
    int32_t max_joints; /* capacity of the chain */
} amb_chain_config;

/* Damped-least-squares inverse kinematics. Error e = (p_target - p, w * log(R_target R^T)), both in camera
 * space, w = rotation_weight_m; step dq = J^T (J J^T + damping^2 I)^-1 e, clamped to the limits. */
typedef struct amb_ik_options {
    double damping;                /* lambda, in metres; larger is steadier near singularities */
    double rotation_weight_m;      /* metres of position error worth one radian; 0 solves position only */
    double position_tolerance_m;   /* converged when the hand is this near the target ... */
    double rotation_tolerance_rad; /* ... and turned this little from it (ignored when weight is 0) */
    double max_step;               /* largest change of one reading per iteration (rad or m) */
    int32_t max_iterations;
} amb_ik_options;

typedef struct amb_ik_result {
    int32_t iterations;
    double position_error_m;
    double rotation_error_rad;
} amb_ik_result;

/* One row of a standard Denavit-Hartenberg table: A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha). The joint's
 * reading is added to theta (revolute) or d (prismatic). */
typedef struct amb_dh_row {
    int32_t type;        /* an amb_joint_type */
    int32_t robot_joint; /* which reading drives it */
    double theta_rad;
    double d_m;
    double a_m;
    double alpha_rad;
} amb_dh_row;

int amb_chain_check_config(const amb_chain_config *config, char *text, size_t text_bytes);
size_t amb_chain_bytes_required(const amb_chain_config *config);
int amb_chain_init(void *memory, size_t bytes, const amb_chain_config *config, amb_chain **out);
const char *amb_chain_last_error(const amb_chain *chain);

/* Sets the chain, in order from the camera to the hand, and the hand's pose at the reference pose.
 * robot_joint must number the joints 0 .. count-1, each once; directions must be unit within 1e-6. On any
 * error (AMB_E_CAPACITY when count > max_joints) the chain is unchanged. */
int amb_chain_set(amb_chain *chain, const amb_joint *joints, int32_t count, const double T_cam_hand_reference[16]);
int32_t amb_chain_joint_count(const amb_chain *chain);
/* Joint i as set. */
int amb_chain_joint(const amb_chain *chain, int32_t i, amb_joint *joint);
/* The hand's pose for the robot's readings (joint_count of them, in the robot's order). Like every call
 * that computes, it uses the handle's scratch memory: one thread at a time. */
int amb_chain_forward(amb_chain *chain, const double *readings, double T_cam_hand[16]);
/* The axes at the given readings: joint i's current direction and point (camera space). */
int amb_chain_axes(amb_chain *chain, const double *readings, amb_joint *joints);
/* Moves the hand to T_cam_target from the readings in `readings` (replaced by the solution), every
 * reading kept within [lower, upper] (robot order; lower == upper freezes a joint). AMB_E_NOT_CONVERGED
 * leaves the best readings found. result may be NULL. */
int amb_chain_inverse(amb_chain *chain, const double T_cam_target[16], const double *lower, const double *upper,
                      const amb_ik_options *options, double *readings, amb_ik_result *result);

/* Mooring's conversion of the zero-reference model to a DH table (joint_count rows, chain order):
 * T_cam_hand(q) = base * A_1(q) ... A_n(q) * tool. */
int amb_chain_to_dh(amb_chain *chain, amb_dh_row *rows, double base[16], double tool[16]);
/* The zero-reference model of a DH table, with the readings all zero as the reference pose. */
int amb_chain_set_dh(amb_chain *chain, const amb_dh_row *rows, int32_t count, const double base[16],
                     const double tool[16]);

#ifdef __cplusplus
}
#endif

#endif /* AMB_KINEMATICS_H */
