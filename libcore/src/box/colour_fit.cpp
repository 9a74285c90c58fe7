// colour_fit.cpp: Eq. 6.7, the colours inside and just outside the projected box against the box's own.
#include "amb/box/colour_fit.hpp"

#include "amb/box/projection.hpp"

namespace amb {
namespace {

void add_pixel(const BoxImages &images, const ColourBins &bins, std::int32_t pixel, SampleHistogram &histogram) {
    const std::uint8_t *hs = images.hue_saturation + 2 * static_cast<std::ptrdiff_t>(pixel);
    histogram.add(bins.bin(hs[0], hs[1]));
}

}  // namespace

void sample_colours(const BoxModel &model, const Eigen::Matrix4d *face_poses, const BoxImages &images,
                    const ColourBins &bins, std::int32_t stride, SampleHistogram &interior, SampleHistogram &exterior) {
    interior.clear();
    exterior.clear();
    FacePlane planes[BoxModel::kMaxFaces];
    for (std::int32_t f = 0; f < model.face_count(); ++f) planes[f] = FacePlane::of(face_poses[f]);
    ProjectedPoint p;
    std::int32_t pixel;
    const double *inside = model.local_interior_samples();
    const std::int32_t *inside_faces = model.interior_sample_faces();
    for (std::int32_t s = 0; s < model.interior_sample_count(); s += stride)
        if (planes[inside_faces[s]].project(images.camera, inside[2 * s], inside[2 * s + 1], p) &&
            images.pixel_at(p.u, p.v, pixel))
            add_pixel(images, bins, pixel, interior);
    // The samples outside lie along the edge points' normals, on their faces.
    const double *outside = model.local_exterior_samples();
    const std::int32_t *edge_faces = model.edge_point_faces();
    for (std::int32_t i = 0; i < model.edge_point_count(); i += stride)
        if (planes[edge_faces[i]].project(images.camera, outside[2 * i], outside[2 * i + 1], p) &&
            images.pixel_at(p.u, p.v, pixel))
            add_pixel(images, bins, pixel, exterior);
}

ColourFit colour_fit(const ReferenceHistogram &box, const SampleHistogram &interior, const SampleHistogram &exterior,
                     double eta) {
    ColourFit result;
    result.interior_seen = interior.total();
    result.exterior_seen = exterior.total();
    if (interior.total() == 0) return result;
    // Eq. 6.7: the inside should look like the box and the outside should not.
    result.fit = (1.0 - box.hellinger_distance(interior) + eta * box.hellinger_distance(exterior)) / (1.0 + eta);
    return result;
}

}  // namespace amb
