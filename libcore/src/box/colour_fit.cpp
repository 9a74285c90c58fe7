// colour_fit.cpp: Eq. 6.7, the colours inside and just outside the projected box against the box's own.
#include "amb/box/colour_fit.hpp"

#include "amb/box/projection.hpp"

namespace amb {
namespace {

// Samples are projected a batch at a time and only then looked up, so that the loads of a batch's pixels
// (where a profile found this function waiting) overlap instead of each waiting behind its projection.
constexpr std::int32_t kBatch = 64;

// Adds to histogram the bins of every stride-th sample s in [0, count): the face point xy[2 s], xy[2 s + 1] on
// face faces[s], where it is in the image.
void add_samples(const FacePlane *planes, const BoxImages &images, const ColourBins &bins, const double *xy,
                 const std::int32_t *faces, std::int32_t count, std::int32_t stride, SampleHistogram &histogram) {
    std::int32_t pixels[kBatch];
    ProjectedPoint p;
    for (std::int32_t first = 0; first < count; first += kBatch * stride) {
        std::int32_t seen = 0;
        for (std::int32_t s = first; s < count && s < first + kBatch * stride; s += stride)
            if (planes[faces[s]].project(images.camera, xy[2 * s], xy[2 * s + 1], p) &&
                images.pixel_at(p.u, p.v, pixels[seen]))
                ++seen;
        const std::uint8_t *hue_saturation = images.hue_saturation;
        for (std::int32_t k = 0; k < seen; ++k) {
            const std::uint8_t *hs = hue_saturation + 2 * static_cast<std::ptrdiff_t>(pixels[k]);
            histogram.add(bins.bin(hs[0], hs[1]));
        }
    }
}

}  // namespace

void sample_colours(const BoxModel &model, const Eigen::Matrix4d *face_poses, const BoxImages &images,
                    const ColourBins &bins, std::int32_t stride, SampleHistogram &interior, SampleHistogram &exterior) {
    interior.clear();
    exterior.clear();
    FacePlane planes[BoxModel::kMaxFaces];
    for (std::int32_t f = 0; f < model.face_count(); ++f) planes[f] = FacePlane::of(face_poses[f]);
    add_samples(planes, images, bins, model.local_interior_samples(), model.interior_sample_faces(),
                model.interior_sample_count(), stride, interior);
    // The samples outside lie along the edge points' normals, on their faces.
    add_samples(planes, images, bins, model.local_exterior_samples(), model.edge_point_faces(), model.edge_point_count(),
                stride, exterior);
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
