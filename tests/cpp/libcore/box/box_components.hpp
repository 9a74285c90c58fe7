// box_components.hpp: the box model and tracker in aligned heap memory, with the thesis's parameters.
#pragma once

#include <cstdlib>
#include <memory>

#include "amb/amb.h"
#include "synthetic_box.hpp"

namespace amb::test {

struct FreeMemory {
    void operator()(void *p) const { std::free(p); }
};

template <class H, class C>
struct Component {
    Component(const C &config, std::size_t (*bytes_required)(const C *), int (*init)(void *, std::size_t, const C *, H **)) {
        bytes = bytes_required(&config);
        memory.reset(std::aligned_alloc(AMB_ALIGNMENT, (bytes + AMB_ALIGNMENT - 1) / AMB_ALIGNMENT * AMB_ALIGNMENT));
        status = init(memory.get(), bytes, &config, &handle);
    }
    std::unique_ptr<void, FreeMemory> memory;
    std::size_t bytes = 0;
    H *handle = nullptr;
    int status = AMB_E_STATE;
    operator H *() const { return handle; }
};

inline amb_box_model_config model_config() { return {512, 4, 300, 0.01}; }

// Sec. 6.4.2: D_i = 2.5 cm, lambda = 0.3, eta = 1.5.
inline amb_box_tracker_config tracker_config() {
    amb_box_tracker_config c{};
    c.camera = kinect_colour_camera();
    c.hue_bins = 16;
    c.saturation_bins = 16;
    c.search_distance_m = 0.025;
    c.subpixel_edges = 1;
    c.lambda = 0.3;
    c.eta = 1.5;
    c.max_evaluations = 2000;
    c.pyramid_levels = 3;
    c.max_candidates = 10;
    return c;
}

using Model = Component<amb_box_model, amb_box_model_config>;
using Tracker = Component<amb_box_tracker, amb_box_tracker_config>;

inline Model make_model(const amb_box_model_config &c = model_config()) {
    return Model(c, amb_box_model_bytes_required, amb_box_model_init);
}
inline Tracker make_tracker(const amb_box_tracker_config &c = tracker_config()) {
    return Tracker(c, amb_box_tracker_bytes_required, amb_box_tracker_init);
}

// The flap box as a model with its one hinge.
inline Model make_flap_model() {
    Model model = make_model();
    const FlapBox box = flap_box();
    amb_box_model_set_outline(model, box.outline.data(), static_cast<int32_t>(box.outline.size() / 2), nullptr);
    amb_box_model_set_hinges(model, box.hinge, 1);
    return model;
}

}  // namespace amb::test
