// frame_preparation.cpp: smoothing, grey, Sobel, Canny and hue-saturation into the preparer's buffers.
#include "frame_preparation.hpp"

#include <string>

#include <opencv2/imgproc.hpp>

namespace amb::host {

BoxFramePreparer::BoxFramePreparer(int width, int height, const EdgeSettings &settings)
    : width_(width), height_(height), settings_(settings), smoothed_(height, width, CV_8UC3), grey_(height, width, CV_8U),
      gradient_x_(height, width, CV_16S), gradient_y_(height, width, CV_16S), edges_(height, width, CV_8U),
      hsv_(height, width, CV_8UC3), hue_saturation_(height, width, CV_8UC2) {}

Status BoxFramePreparer::prepare(const std::uint8_t *rgb, int stride_bytes) {
    if (!rgb || stride_bytes < 3 * width_)
        return Status::error(Status::Code::invalid_argument,
                             "frame preparation: no pixels, or a stride under 3 * width = " + std::to_string(3 * width_));
    const cv::Mat input(height_, width_, CV_8UC3, const_cast<std::uint8_t *>(rgb), static_cast<std::size_t>(stride_bytes));
    if (settings_.blur_sigma_px > 0) cv::GaussianBlur(input, smoothed_, cv::Size(0, 0), settings_.blur_sigma_px);
    else input.copyTo(smoothed_);
    cv::cvtColor(smoothed_, grey_, cv::COLOR_RGB2GRAY);
    // The gradient gives Eq. 6.6 the edges' orientation; Canny runs on the same gradient.
    cv::Sobel(grey_, gradient_x_, CV_16S, 1, 0, 3);
    cv::Sobel(grey_, gradient_y_, CV_16S, 0, 1, 3);
    cv::Canny(gradient_x_, gradient_y_, edges_, settings_.canny_low, settings_.canny_high);
    cv::cvtColor(smoothed_, hsv_, cv::COLOR_RGB2HSV);
    const int hue_and_saturation[] = {0, 0, 1, 1};
    cv::mixChannels(&hsv_, 1, &hue_saturation_, 1, hue_and_saturation, 2);
    return Status::ok();
}

amb_box_frame BoxFramePreparer::frame() const {
    return {edges_.ptr<std::uint8_t>(), gradient_x_.ptr<std::int16_t>(), gradient_y_.ptr<std::int16_t>(),
            hue_saturation_.ptr<std::uint8_t>(), width_, height_, width_};
}

}  // namespace amb::host
