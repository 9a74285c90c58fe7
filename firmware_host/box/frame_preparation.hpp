// frame_preparation.hpp: a colour frame to the images the box tracker reads (Sec. 6.4.2.2), into buffers
// made once: the image gradient (Sobel), Canny's edges from that gradient, and hue-saturation bytes.
//
// The colour is smoothed first (a Gaussian of blur_sigma_px, 0: none) so that the camera's noise splits
// the colour histograms' bins less. OpenCV may still allocate inside Canny and the blur.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

#include "amb/amb.h"
#include "amb/host/status.hpp"

namespace amb::host {

struct EdgeSettings {
    double canny_low = 50.0;    // Canny's hysteresis thresholds on the Sobel gradient (L1 magnitude)
    double canny_high = 120.0;
    double blur_sigma_px = 1.0;
};

class BoxFramePreparer {
public:
    BoxFramePreparer(int width, int height, const EdgeSettings &settings);

    // rgb: height rows of width R G B pixels, stride_bytes apart. The views of frame() change with it.
    Status prepare(const std::uint8_t *rgb, int stride_bytes);
    amb_box_frame frame() const;
    const cv::Mat &edges() const { return edges_; }

private:
    int width_, height_;
    EdgeSettings settings_;
    cv::Mat smoothed_, grey_, gradient_x_, gradient_y_, edges_, hsv_, hue_saturation_;
};

}  // namespace amb::host
