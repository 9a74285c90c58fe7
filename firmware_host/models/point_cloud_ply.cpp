// point_cloud_ply.cpp: a small PLY reader (header, then ASCII or binary rows) and the surfel writer.
#include "point_cloud_ply.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "atomic_file.hpp"

namespace amb::host {
namespace {

enum class Format { ascii, binary_little_endian, binary_big_endian };

struct Property {
    std::string name, type, list_count_type;  // list_count_type non-empty for a list property
};

struct Element {
    std::string name;
    std::size_t count = 0;
    std::vector<Property> properties;
};

struct Header {
    Format format = Format::ascii;
    std::vector<Element> elements;
};

std::size_t type_size(const std::string &type) {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32")
        return 4;
    if (type == "double" || type == "float64") return 8;
    return 0;
}

Status invalid(const std::string &path, const std::string &what) {
    return Status::error(Status::Code::invalid_argument, path + ": " + what);
}

Status read_header(std::istream &in, const std::string &path, Header &header) {
    std::string line;
    if (!std::getline(in, line) || line.rfind("ply", 0) != 0) return invalid(path, "not a PLY file (no 'ply' line)");
    bool has_format = false;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (keyword == "end_header") {
            if (!has_format) return invalid(path, "the header has no format line");
            return Status::ok();
        }
        if (keyword == "format") {
            std::string format;
            words >> format;
            if (format == "ascii") header.format = Format::ascii;
            else if (format == "binary_little_endian") header.format = Format::binary_little_endian;
            else if (format == "binary_big_endian") header.format = Format::binary_big_endian;
            else return invalid(path, "unknown format '" + format + "'");
            has_format = true;
        } else if (keyword == "element") {
            Element element;
            std::string count;
            errno = 0;
            char *end = nullptr;
            if (words >> element.name >> count) element.count = std::strtoull(count.c_str(), &end, 10);
            if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos || errno == ERANGE)
                return invalid(path, "bad element line '" + line.substr(0, 80) + "'");
            header.elements.push_back(element);
        } else if (keyword == "property") {
            if (header.elements.empty()) return invalid(path, "a property before any element");
            Property property;
            std::string type;
            words >> type;
            if (type == "list") words >> property.list_count_type >> type;
            words >> property.name;
            property.type = type;
            if (type_size(type) == 0 || (!property.list_count_type.empty() && type_size(property.list_count_type) == 0))
                return invalid(path, "property '" + property.name + "' has an unknown type '" + type + "'");
            header.elements.back().properties.push_back(property);
        }  // comment, obj_info and anything else: skipped
    }
    return invalid(path, "the header has no end_header line");
}

// Every element with rows has properties, and a binary file holds at least each row's scalars: a count
// that cannot be read is refused before the rows are walked.
Status check_counts(const Header &header, const std::string &path, std::uint64_t bytes_left) {
    std::uint64_t least = 0;
    for (const Element &e : header.elements) {
        if (e.count == 0) continue;
        if (e.properties.empty()) return invalid(path, "element '" + e.name + "' has rows but no properties");
        std::uint64_t row = 0;
        for (const Property &p : e.properties) row += type_size(p.list_count_type.empty() ? p.type : p.list_count_type);
        if (header.format != Format::ascii && (e.count > bytes_left / row || least + e.count * row > bytes_left))
            return invalid(path, "element '" + e.name + "' claims " + std::to_string(e.count) +
                                     " rows, more than the file's bytes hold");
        least += header.format == Format::ascii ? 0 : e.count * row;
    }
    return Status::ok();
}

// One scalar of the given type from a binary stream, as double.
bool read_binary(std::istream &in, const std::string &type, bool swap, double &value) {
    unsigned char bytes[8];
    const std::size_t n = type_size(type);
    if (!in.read(reinterpret_cast<char *>(bytes), static_cast<std::streamsize>(n))) return false;
    if (swap)
        for (std::size_t i = 0; i < n / 2; ++i) std::swap(bytes[i], bytes[n - 1 - i]);
    auto as = [&](auto zero) {
        decltype(zero) v;
        std::memcpy(&v, bytes, sizeof v);
        return static_cast<double>(v);
    };
    if (type == "char" || type == "int8") value = as(std::int8_t{});
    else if (type == "uchar" || type == "uint8") value = as(std::uint8_t{});
    else if (type == "short" || type == "int16") value = as(std::int16_t{});
    else if (type == "ushort" || type == "uint16") value = as(std::uint16_t{});
    else if (type == "int" || type == "int32") value = as(std::int32_t{});
    else if (type == "uint" || type == "uint32") value = as(std::uint32_t{});
    else if (type == "float" || type == "float32") value = as(float{});
    else value = as(double{});
    return true;
}

// A list longer than this (a face of a billion corners) is not one.
constexpr double kMaxListEntries = 1e6;

// Reads every element; calls row(element, values) for each row of each element with the scalar values
// of its non-list properties in order (lists are read and dropped).
template <class Row>
Status read_rows(std::istream &in, const std::string &path, const Header &header, Row row) {
    const bool swap = header.format == Format::binary_big_endian, ascii = header.format == Format::ascii;
    std::vector<double> values;
    // A value comes from the row's line (ASCII) or straight from the stream in its type (binary).
    std::istringstream words;
    auto next = [&](const std::string &type, double &v) {
        return ascii ? static_cast<bool>(words >> v) : read_binary(in, type, swap, v);
    };
    for (const Element &element : header.elements) {
        for (std::size_t r = 0; r < element.count; ++r) {
            values.clear();
            auto where = [&] { return element.name + " " + std::to_string(r); };
            if (ascii) {
                std::string line;
                if (!std::getline(in, line)) return invalid(path, where() + ": the file ends early");
                words.clear();
                words.str(line);
            }
            for (const Property &p : element.properties) {
                double v;
                if (!next(p.list_count_type.empty() ? p.type : p.list_count_type, v))
                    return invalid(path, where() + (ascii ? ": too few values" : ": the file ends early"));
                if (p.list_count_type.empty()) {
                    values.push_back(v);
                    continue;
                }
                if (!(v >= 0 && v <= kMaxListEntries)) return invalid(path, where() + ": bad list length");
                const long entries = static_cast<long>(v);
                for (long k = 0; k < entries; ++k)
                    if (!next(p.type, v)) return invalid(path, ascii ? where() + ": short list" : "the file ends inside a list");
            }
            row(element, values);
        }
    }
    return Status::ok();
}

// The position of each named non-list property among the element's non-list properties, or -1.
std::vector<int> columns(const Element &element, const std::vector<std::string> &names) {
    std::vector<int> at(names.size(), -1);
    int scalar = 0;
    for (const Property &p : element.properties) {
        if (!p.list_count_type.empty()) continue;
        for (std::size_t k = 0; k < names.size(); ++k)
            if (p.name == names[k]) at[k] = scalar;
        ++scalar;
    }
    return at;
}

// The vertices of the PLY in `in` (path names it in messages), each row handed to use.
template <class Use>
Status read_vertices(std::istream &in, const std::string &path, const std::vector<std::string> &names,
                     std::vector<int> &at, Use use) {
    Header header;
    if (Status s = read_header(in, path, header); !s) return s;
    const std::streamoff body = in.tellg();
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(body);
    if (Status s = check_counts(header, path, static_cast<std::uint64_t>(size - body)); !s) return s;
    const Element *vertex = nullptr;
    for (const Element &e : header.elements)
        if (e.name == "vertex") vertex = &e;
    if (!vertex) return invalid(path, "no vertex element");
    at = columns(*vertex, names);
    if (at[0] < 0 || at[1] < 0 || at[2] < 0) return invalid(path, "the vertices have no x, y and z");
    return read_rows(in, path, header, [&](const Element &e, const std::vector<double> &v) {
        if (&e == vertex) use(v);
    });
}

// The PLY's bytes from the file at path, or from bytes in memory when path is null.
template <class Read>
Status with_ply_stream(const std::string *bytes, const std::string &what, Read read) {
    if (bytes) {
        std::istringstream in(*bytes, std::ios::binary);
        return read(static_cast<std::istream &>(in));
    }
    std::ifstream in(what, std::ios::binary);
    if (!in) return Status::error(Status::Code::io_error, what + ": cannot open: " + std::strerror(errno));
    return read(static_cast<std::istream &>(in));
}

// A vertex without a position finite as float (a scanner's "no return") is dropped, as PCD readers do.
Status point_cloud_from(std::istream &in, const std::string &path, PointCloud &cloud) {
    cloud = PointCloud{};
    std::vector<int> at;
    return read_vertices(in, path, {"x", "y", "z", "nx", "ny", "nz"}, at, [&](const std::vector<double> &v) {
        float p[6];
        const bool normals = at[3] >= 0 && at[4] >= 0 && at[5] >= 0;
        for (int k = 0; k < (normals ? 6 : 3); ++k) p[k] = static_cast<float>(v[at[k]]);
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) return;
        cloud.points.insert(cloud.points.end(), p, p + 3);
        if (normals) cloud.normals.insert(cloud.normals.end(), p + 3, p + 6);
    });
}

// v as an integer within [lowest, highest], or false.
bool whole_within(double v, double lowest, double highest) { return v >= lowest && v <= highest && v == std::floor(v); }

Status surfels_from(std::istream &in, const std::string &path, SurfelModelData &model) {
    model = SurfelModelData{};
    std::vector<int> at;
    const std::vector<std::string> names = {"x", "y", "z", "nx", "ny", "nz", "radius", "red", "green", "blue", "confidence"};
    std::string bad;  // the first surfel that cannot be one, and why
    const Status status = read_vertices(in, path, names, at, [&](const std::vector<double> &v) {
        if (!bad.empty()) return;
        for (int k = 3; k < 7; ++k)
            if (at[k] < 0) {
                bad = "a surfel model needs nx, ny, nz and radius";
                return;
            }
        const std::string surfel = "surfel " + std::to_string(model.size());
        float f[7];
        for (int k = 0; k < 7; ++k) {
            f[k] = static_cast<float>(v[at[k]]);
            if (!std::isfinite(f[k])) {
                bad = surfel + " has a position, normal or radius that is not finite";
                return;
            }
        }
        for (int k = 7; k < 10; ++k)
            if (at[k] >= 0 && !whole_within(v[at[k]], 0, 255)) {
                bad = surfel + " has a colour outside 0..255";
                return;
            }
        if (at[10] >= 0 && !whole_within(v[at[10]], 0, INT32_MAX)) {
            bad = surfel + " has a confidence that is not a count";
            return;
        }
        model.positions.insert(model.positions.end(), f, f + 3);
        model.normals.insert(model.normals.end(), f + 3, f + 6);
        model.radii.push_back(f[6]);
        for (int k = 7; k < 10; ++k) model.colours.push_back(at[k] >= 0 ? static_cast<std::uint8_t>(v[at[k]]) : 0);
        model.confirmations.push_back(at[10] >= 0 ? static_cast<std::int32_t>(v[at[10]]) : 1);
    });
    if (!status) return status;
    if (!bad.empty()) {
        model = SurfelModelData{};
        return invalid(path, bad);
    }
    return Status::ok();
}

}  // namespace

Status read_point_cloud_ply(const std::string &path, PointCloud &cloud) {
    return with_ply_stream(nullptr, path, [&](std::istream &in) { return point_cloud_from(in, path, cloud); });
}

Status parse_point_cloud_ply(const std::string &bytes, const std::string &what, PointCloud &cloud) {
    return with_ply_stream(&bytes, what, [&](std::istream &in) { return point_cloud_from(in, what, cloud); });
}

Status read_surfel_ply(const std::string &path, SurfelModelData &model) {
    return with_ply_stream(nullptr, path, [&](std::istream &in) { return surfels_from(in, path, model); });
}

Status parse_surfel_ply(const std::string &bytes, const std::string &what, SurfelModelData &model) {
    return with_ply_stream(&bytes, what, [&](std::istream &in) { return surfels_from(in, what, model); });
}

Status write_surfel_ply(const std::string &path, const SurfelModelData &model) {
    std::string bytes;
    if (Status s = surfel_ply_bytes(model, path, bytes); !s) return s;
    return write_file_atomically(path, bytes);
}

Status surfel_ply_bytes(const SurfelModelData &model, const std::string &what, std::string &bytes) {
    const std::size_t n = model.size();
    if (model.positions.size() != 3 * n || model.normals.size() != 3 * n || model.colours.size() != 3 * n ||
        model.confirmations.size() != n)
        return Status::error(Status::Code::invalid_argument, what + ": the surfel arrays have different lengths");
    std::ostringstream out;
    out << "ply\nformat binary_little_endian 1.0\n"
           "comment amb surfel model (Sec. 4.2.3.2): metres, unit normals, confidence = observations merged\n"
        << "element vertex " << n << "\n"
        << "property float x\nproperty float y\nproperty float z\n"
           "property float nx\nproperty float ny\nproperty float nz\nproperty float radius\n"
           "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty int confidence\nend_header\n";
    bytes = out.str();
    const std::size_t header = bytes.size();
    const std::size_t row = 7 * sizeof(float) + 3 + sizeof(std::int32_t);
    bytes.resize(header + n * row);
    char *at = &bytes[header];
    // PLY binary_little_endian: the rows packed, in the order of the properties.
    static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the writer copies little-endian memory as it is");
    for (std::size_t i = 0; i < n; ++i) {
        std::memcpy(at, &model.positions[3 * i], 3 * sizeof(float)), at += 3 * sizeof(float);
        std::memcpy(at, &model.normals[3 * i], 3 * sizeof(float)), at += 3 * sizeof(float);
        std::memcpy(at, &model.radii[i], sizeof(float)), at += sizeof(float);
        std::memcpy(at, &model.colours[3 * i], 3), at += 3;
        std::memcpy(at, &model.confirmations[i], sizeof(std::int32_t)), at += sizeof(std::int32_t);
    }
    return Status::ok();
}

}  // namespace amb::host
