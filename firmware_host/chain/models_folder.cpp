// models_folder.cpp: run.jsonl, digests and the atomic files of the models folder.
#include "models_folder.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "atomic_file.hpp"

namespace amb::host {
namespace {

constexpr const char *records_file = "run.jsonl";

Status make_folders(const std::string &path) {
    for (std::size_t at = 1; at <= path.size(); ++at) {
        if (at != path.size() && path[at] != '/') continue;
        const std::string prefix = path.substr(0, at);
        if (::mkdir(prefix.c_str(), 0755) != 0 && errno != EEXIST)
            return Status::error(Status::Code::io_error, prefix + ": cannot make the folder: " + std::strerror(errno));
    }
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0 || !S_ISDIR(info.st_mode))
        return Status::error(Status::Code::io_error, path + ": not a folder");
    return Status::ok();
}

Status read_whole(const std::string &path, std::string &bytes) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) return Status::error(Status::Code::not_found, path + ": missing");
    if (!S_ISREG(info.st_mode)) return Status::error(Status::Code::io_error, path + ": not a regular file");
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in && !in.eof()) return Status::error(Status::Code::io_error, path + ": cannot be read");
    bytes = text.str();
    return Status::ok();
}

}  // namespace

std::string digest(const std::string &bytes) {
    std::uint64_t hash = 14695981039346656037ull;  // FNV-1a 64
    for (unsigned char c : bytes) {
        hash ^= c;
        hash *= 1099511628211ull;
    }
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
    return text;
}

nlohmann::json record_json(const LayerRecord &r) {
    return {{"layer", r.layer},         {"status", r.ok ? "ok" : "failed"}, {"reused", r.reused},
            {"reason", r.reason},       {"figures", r.figures},             {"robot_start_s", r.robot_start_s},
            {"robot_time_s", r.robot_time_s},
            {"wall_time_s", r.wall_time_s}, {"peak_rss_bytes", r.peak_rss_bytes},
            {"inputs", r.inputs},       {"outputs", r.outputs},             {"readings", r.readings}};
}

Status record_from_json(const nlohmann::json &j, const std::string &where, LayerRecord &r) {
    auto bad = [&](const std::string &what) { return Status::error(Status::Code::invalid_argument, where + ": " + what); };
    if (!j.is_object()) return bad("not a JSON object");
    try {
        r.layer = j.at("layer").get<std::string>();
        const std::string status = j.at("status").get<std::string>();
        if (status != "ok" && status != "failed") return bad("status must be \"ok\" or \"failed\", got \"" + status + "\"");
        r.ok = status == "ok";
        r.reused = j.at("reused").get<bool>();
        r.reason = j.at("reason").get<std::string>();
        r.figures = j.at("figures");
        if (!r.figures.is_object()) return bad("figures must be an object");
        r.robot_start_s = j.at("robot_start_s").get<double>();
        r.robot_time_s = j.at("robot_time_s").get<double>();
        r.wall_time_s = j.at("wall_time_s").get<double>();
        r.peak_rss_bytes = j.value("peak_rss_bytes", std::uint64_t{0});
        r.inputs = j.at("inputs").get<std::string>();
        r.outputs = j.at("outputs").get<std::map<std::string, std::string>>();
        r.readings = j.at("readings").get<std::vector<double>>();
    } catch (const nlohmann::json::exception &e) {
        return bad(std::string("not a layer record: ") + e.what());
    }
    for (const auto &[name, hash] : r.outputs)
        if (name.empty() || name.find('/') != std::string::npos || name[0] == '.')
            return bad("outputs names a file outside the folder: \"" + name + "\"");
    return Status::ok();
}

Status ModelsFolder::open(const std::string &path, bool resume) {
    path_ = path;
    earlier_.clear();
    while (path_.size() > 1 && path_.back() == '/') path_.pop_back();
    std::string text;
    const Status read = read_whole(file(records_file), text);
    if (read.code() == Status::Code::not_found) return make_folders(path_);
    if (!read) return read;
    if (!resume)
        return Status::error(Status::Code::invalid_argument,
                             path_ + " holds a run already (run.jsonl): resume it or choose another folder");
    std::istringstream lines(text);
    std::string line;
    for (int number = 1; std::getline(lines, line); ++number) {
        if (line.empty()) continue;
        const std::string where = file(records_file) + ":" + std::to_string(number);
        const nlohmann::json json = nlohmann::json::parse(line, nullptr, false);
        if (json.is_discarded()) return Status::error(Status::Code::invalid_argument, where + ": not valid JSON");
        LayerRecord record;
        if (Status s = record_from_json(json, where, record); !s) return s;
        earlier_.push_back(record);
    }
    return Status::ok();
}

Status ModelsFolder::finished(const std::string &layer, LayerRecord &record) const {
    for (const LayerRecord &r : earlier_)
        if (r.layer == layer && r.ok) return record = r, Status::ok();
    return Status::error(Status::Code::not_found, file(records_file) + ": no finished " + layer + " layer");
}

Status ModelsFolder::write(const std::string &name, const std::string &bytes, LayerRecord &record) {
    if (Status s = write_file_atomically(file(name), bytes); !s) return s;
    record.outputs[name] = digest(bytes);
    return Status::ok();
}

Status ModelsFolder::read(const std::string &name, const LayerRecord &record, std::string &bytes) const {
    const auto kept = record.outputs.find(name);
    if (kept == record.outputs.end())
        return Status::error(Status::Code::invalid_argument, file(name) + ": not among the files of " + record.layer);
    if (Status s = read_whole(file(name), bytes); !s) return s;
    if (digest(bytes) != kept->second)
        return Status::error(Status::Code::invalid_argument, file(name) + ": changed since " + record.layer + " wrote it");
    return Status::ok();
}

bool ModelsFolder::intact(const LayerRecord &record) const {
    std::string bytes;
    for (const auto &[name, hash] : record.outputs)
        if (!read(name, record, bytes)) return false;
    return true;
}

Status ModelsFolder::write_records(const std::vector<LayerRecord> &records) {
    std::string text;
    for (const LayerRecord &r : records) text += record_json(r).dump() + "\n";
    return write_file_atomically(file(records_file), text);
}

}  // namespace amb::host
