// colour_fit.hpp: the colour fitness of Eq. 6.7 (after Taiana and Nascimento 2008, Panin et al. 2008).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "amb/box/box_images.hpp"
#include "amb/box/box_model.hpp"
#include "amb/box/colour_histogram.hpp"

namespace amb {

struct ColourFit {
    double fit = 0.0;                 // Eq. 6.7
    std::int32_t interior_seen = 0;   // samples in I and E
    std::int32_t exterior_seen = 0;
};

// The histograms of the interior samples and of the samples outside the outline, one level's image.
void sample_colours(const BoxModel &model, const Eigen::Matrix4d *face_poses, const BoxImages &images,
                    const ColourBins &bins, std::int32_t stride, SampleHistogram &interior, SampleHistogram &exterior);

// Eq. 6.7 from the histograms sample_colours filled; 0 when no interior sample was seen.
ColourFit colour_fit(const ReferenceHistogram &box, const SampleHistogram &interior, const SampleHistogram &exterior,
                     double eta);

}  // namespace amb
