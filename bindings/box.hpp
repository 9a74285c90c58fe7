// box.hpp: the Python objects of the box module (Sec. 6.4) that the exploration bindings share: the model,
// one prepared frame and the tracker.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "amb/amb.h"
#include "arrays.hpp"
#include "component.hpp"

namespace amb::py {

using ByteImage = ::pybind11::array_t<std::uint8_t, ::pybind11::array::c_style | ::pybind11::array::forcecast>;
using ShortImage = ::pybind11::array_t<std::int16_t, ::pybind11::array::c_style | ::pybind11::array::forcecast>;

class PyBoxModel {
public:
    PyBoxModel(int max_edge_points, int max_hinges, int max_interior_samples, double exterior_sample_distance_m);
    const amb_box_model *handle() const { return model_.handle; }
    amb_box_model *handle() { return model_.handle; }
    std::size_t memory_bytes() const { return model_.bytes(); }

private:
    OwnedComponent<amb_box_model, amb_box_model_config> model_;
};

// The four images of a frame, kept alive while the frame is.
class PyBoxFrame {
public:
    PyBoxFrame(ByteImage edges, ShortImage gradient_x, ShortImage gradient_y, ByteImage hue_saturation);
    const amb_box_frame &view() const { return view_; }

private:
    ByteImage edges_;
    ShortImage gradient_x_, gradient_y_;
    ByteImage hue_saturation_;
    amb_box_frame view_{};
};

class PyBoxTracker {
public:
    explicit PyBoxTracker(const amb_box_tracker_config &config);
    amb_box_tracker *handle() const { return tracker_.handle; }
    const amb_box_tracker_config &config() const { return tracker_.config; }
    std::size_t memory_bytes() const { return tracker_.bytes(); }

private:
    OwnedComponent<amb_box_tracker, amb_box_tracker_config> tracker_;
};

// A state from a 4x4 T_cam_box and the model's hinge angles.
amb_box_state state_in(const PyBoxModel &model, const DoubleArray &T_cam_box, const DoubleArray &hinge_angles);

}  // namespace amb::py
