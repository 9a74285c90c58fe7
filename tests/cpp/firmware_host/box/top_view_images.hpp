// top_view_images.hpp: top-down images of flat polygons on a plain background, drawn with OpenCV from
// their true outline in the plane frame (top_view.hpp), for the outline and proposal tests.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "top_view.hpp"

namespace amb::test {

inline host::TopView kinect_top_view() { return {{525.0, 525.0, 319.5, 239.5, 640, 480}, 0.7}; }

// The image point of a plane point (the inverse of plane_point).
inline cv::Point2d image_point(const host::TopView &view, const Eigen::Vector2d &p) {
    return {p.x() * view.camera.fx / view.height_m + view.camera.cx, -p.y() * view.camera.fy / view.height_m + view.camera.cy};
}

// Blue-grey background, cardboard-brown polygons: a pixel is the box's when its centre is inside (the
// corners placed to 1/16 pixel), as a renderer without anti-aliasing draws it.
inline cv::Mat draw_top_view(const host::TopView &view, const std::vector<std::vector<Eigen::Vector2d>> &polygons,
                             const cv::Scalar &colour = cv::Scalar(190, 140, 90)) {
    cv::Mat image(view.camera.height, view.camera.width, CV_8UC3, cv::Scalar(60, 90, 120));
    for (const auto &polygon : polygons) {
        std::vector<cv::Point> points;
        for (const Eigen::Vector2d &p : polygon) {
            const cv::Point2d q = image_point(view, p);
            points.emplace_back(static_cast<int>(std::lround(q.x * 16)), static_cast<int>(std::lround(q.y * 16)));
        }
        cv::fillPoly(image, std::vector<std::vector<cv::Point>>{points}, colour, cv::LINE_8, 4);
    }
    return image;
}

// A cross (metres, clockwise from above): a 0.12 m square with arms of 0.06 m on its left, top and right
// and a 0.04 m wide arm below. Its hinges join the concave corners across the arms' roots.
inline std::vector<Eigen::Vector2d> cross_box() {
    return {{-0.06, 0.12}, {0.06, 0.12}, {0.06, 0.06}, {0.12, 0.06}, {0.12, -0.06}, {0.02, -0.06}, {0.02, -0.12},
            {-0.02, -0.12}, {-0.02, -0.06}, {-0.12, -0.06}, {-0.12, 0.06}, {-0.06, 0.06}};
}

}  // namespace amb::test
