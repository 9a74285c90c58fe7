// point_cloud_ply.hpp: point clouds and surfel models as PLY files (ASCII or binary, little or big endian).
//
// A cloud is read from the PLY's "vertex" element: x, y, z and, when present, nx, ny, nz; other properties
// and elements (faces, range grids) are skipped. A surfel model is written as binary little-endian PLY with
// the vertex properties x y z nx ny nz radius (float), red green blue (uchar) and confidence (int, the
// number of observations merged), which MeshLab, CloudCompare, Open3D and trimesh read; the file is
// replaced atomically (temporary file, then rename), so a crash never leaves a broken model.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "amb/host/status.hpp"

namespace amb::host {

struct PointCloud {
    std::vector<float> points;   // x y z per point, metres
    std::vector<float> normals;  // x y z per point, or empty
    std::size_t size() const { return points.size() / 3; }
};

struct SurfelModelData {
    std::vector<float> positions, normals, radii;
    std::vector<std::uint8_t> colours;       // r g b per surfel
    std::vector<std::int32_t> confirmations; // observations merged into each surfel
    std::size_t size() const { return radii.size(); }
};

// io_error for a file that cannot be read, invalid_argument for one that is not a PLY of vertices with
// x, y, z (the message names the file and what is wrong).
Status read_point_cloud_ply(const std::string &path, PointCloud &cloud);
Status read_surfel_ply(const std::string &path, SurfelModelData &model);
// The same from a PLY's bytes in memory; what names them in a message.
Status parse_point_cloud_ply(const std::string &bytes, const std::string &what, PointCloud &cloud);
Status parse_surfel_ply(const std::string &bytes, const std::string &what, SurfelModelData &model);
Status write_surfel_ply(const std::string &path, const SurfelModelData &model);
// The bytes write_surfel_ply writes; what names the model in a message.
Status surfel_ply_bytes(const SurfelModelData &model, const std::string &what, std::string &bytes);

}  // namespace amb::host
