/*
 * amb.h: the plain C interface of libcore, the fixed-memory core of amb.
 *
 * libcore holds the algorithms of autonomous model building (A. Broun, "Autonomous Model Building
 * Using Vision and Manipulation", 2016): block-matching flow and wave detection (Sec. 4.2.1), depth
 * clouds and ICP (Sec. 4.2.3.1), surfel fusion (Sec. 4.2.3.2), screws and kinematic chains (Sec. 4.2.4),
 * the box tracker (Sec. 6.4) and the optimisers they need. It knows nothing of devices, files or
 * languages other than C and C++.
 *
 * Memory. Every stateful component is used in three steps:
 *
 *     size_t bytes = amb_X_bytes_required(&config);      // pure function of the configuration
 *     void *memory = aligned_alloc(AMB_ALIGNMENT, bytes); // the caller owns the memory
 *     amb_X *x; amb_X_init(memory, bytes, &config, &x);   // lays the component out inside it
 *
 * After init a component never allocates: every capacity (points, surfels, blocks, frames, edge points)
 * is fixed by its configuration, and a call that would exceed one returns AMB_E_CAPACITY, leaving the
 * component as it was. There is no global state; a handle may be used by one thread at a time, and
 * different handles by different threads. The memory is released by the caller; there is no destroy.
 *
 * Errors. Every call that can fail returns an amb_status (zero on success, negative on failure). A
 * handle keeps a short text describing its last failure, returned by amb_X_last_error(); calls that fail
 * before a handle exists describe the failure through amb_status_name() alone.
 *
 * Units are SI (metres, radians, seconds). Depth images are uint16 millimetres, 0 meaning no reading.
 * The camera frame has x right, y down, z forward.
 */
#ifndef AMB_AMB_H
#define AMB_AMB_H

/* One header per module; this one includes them all. */
#include "amb/core.h"
#include "amb/cloud.h"
#include "amb/icp.h"
#include "amb/surfel.h"
#include "amb/kinematics.h"
#include "amb/flow.h"
#include "amb/optim.h"
#include "amb/box.h"

#endif /* AMB_AMB_H */
