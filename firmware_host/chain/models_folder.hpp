// models_folder.hpp: the chain's outputs, one folder: every layer's files and run.jsonl, the record of
// every layer, one JSON object per line:
//
//   {"layer": "hand_model", "status": "ok" | "failed", "reused": false, "reason": "...",
//    "figures": {...}, "robot_start_s": 10.5, "robot_time_s": 31.2, "wall_time_s": 40.5, "inputs": "<digest>",
//    "outputs": {"hand_model.ply": "<digest>", ...}, "readings": [joint positions at the layer's end]}
//
// Digests are FNV-1a 64 of the bytes, in hex: inputs names what the layer's result depends on, outputs
// what its files held when they were written, so --resume can tell an unchanged input and an intact file.
// Every file, run.jsonl too, is replaced atomically (written aside, flushed, renamed).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "amb/host/status.hpp"

namespace amb::host {

struct LayerRecord {
    std::string layer;
    bool ok = false;
    bool reused = false;              // --resume: read back from an earlier run's files, not run again
    std::string reason;               // why it failed, or how it ended
    nlohmann::json figures = nlohmann::json::object();
    double robot_start_s = 0.0;       // the robot's clock when the layer started
    double robot_time_s = 0.0;        // on the robot's clock
    double wall_time_s = 0.0;
    // The peak resident memory of the process running the chain by the layer's end (getrusage; amb-host's,
    // or Python's through the bindings); 0 in a record from before it was kept.
    std::uint64_t peak_rss_bytes = 0;
    std::string inputs;               // digest
    std::map<std::string, std::string> outputs;  // file name -> digest
    std::vector<double> readings;     // the joints at the layer's end
};

std::string digest(const std::string &bytes);

class ModelsFolder {
public:
    // Makes the folder (and its parents) if it is missing. A folder that holds a run.jsonl is refused unless
    // resume, and then its records are read: a line that is not a record is refused naming it, and nothing
    // in the folder is touched.
    Status open(const std::string &path, bool resume);

    const std::string &path() const { return path_; }
    std::string file(const std::string &name) const { return path_ + "/" + name; }
    // The records read by open() (resume).
    const std::vector<LayerRecord> &earlier_records() const { return earlier_; }
    // The earlier record of a layer that finished; not_found naming the layer when there is none.
    Status finished(const std::string &layer, LayerRecord &record) const;

    // Writes a file of the layer now running (atomically) and records its digest in record.outputs.
    Status write(const std::string &name, const std::string &bytes, LayerRecord &record);
    // Reads a file of a finished layer and checks it against the digest its record kept.
    Status read(const std::string &name, const LayerRecord &record, std::string &bytes) const;
    // Whether every file of record is there with the digest it was written with.
    bool intact(const LayerRecord &record) const;

    Status write_records(const std::vector<LayerRecord> &records);

private:
    std::string path_;
    std::vector<LayerRecord> earlier_;
};

nlohmann::json record_json(const LayerRecord &record);
// file and line name the record in messages.
Status record_from_json(const nlohmann::json &json, const std::string &where, LayerRecord &record);

}  // namespace amb::host
