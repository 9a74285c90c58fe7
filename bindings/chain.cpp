// chain.cpp: the chain (firmware_host/chain/chain.hpp) run from Python over a Robot and a Camera
// (python_devices.hpp): the same code as amb-host run, the simulated robot in place of the devices.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "config/robot_config.hpp"
#include "behaviour_settings.hpp"
#include "chain.hpp"
#include "python_devices.hpp"
#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

// progress(layer, message) and stop() -> bool, each optional.
class PythonMonitor : public host::ChainMonitor {
public:
    PythonMonitor(::py::object progress, ::py::object stop) : progress_(std::move(progress)), stop_(std::move(stop)) {}
    void progress(const std::string &layer, const std::string &message) override {
        if (!progress_.is_none()) progress_(layer, message);
    }
    bool stop_requested() override { return !stop_.is_none() && stop_().cast<bool>(); }

private:
    ::py::object progress_, stop_;
};

::py::object json_to_python(const nlohmann::json &j) {
    return ::py::module_::import("json").attr("loads")(j.dump());
}

}  // namespace

void bind_chain(::py::module_ &m) {
    m.def("check_robot_description", [](const ::py::bytes &text, const std::string &name) {
        host::RobotConfig robot;
        raise(host::parse_robot_config(std::string(text), name, robot));
    }, ::py::arg("text"), ::py::arg("name"),
       "Checks a robot description's bytes as amb-host reads them; ValueError naming the file (name) and key");

    m.def("behaviour_settings", [](const std::string &robot_file, const std::string &overrides) {
        host::RobotConfig robot;
        raise(host::load_robot_config(robot_file, robot));
        host::BehaviourSettings settings;
        raise(host::read_behaviour_settings(robot, overrides, settings));
        ::py::dict tables;
        for (const std::string &table : host::behaviour_tables()) tables[table.c_str()] = host::settings_text(settings, table);
        return tables;
    }, ::py::arg("robot_file"), ::py::arg("overrides") = "",
       "Every layer's settings as the chain reads them (defaults filled in), as TOML text per table");

    m.def("run_chain", [](::py::object robot, ::py::object camera, const std::string &robot_file,
                          const std::string &folder, const std::vector<std::string> &layers, bool resume,
                          const std::string &overrides, ::py::object progress, ::py::object stop) {
        host::RobotConfig config;
        raise(host::load_robot_config(robot_file, config));
        RobotArgument r(robot);
        CameraArgument c(camera);
        PythonMonitor monitor(progress, stop);
        host::ChainOptions options{layers, resume, overrides};
        host::ChainResult result;
        raise(host::run_chain(r.robot(), c.camera(), config, folder, options, monitor, result));
        ::py::dict out;
        out["ok"] = result.ok;
        out["failed_layer"] = result.failed_layer;
        out["reason"] = result.reason;
        ::py::list records;
        for (const host::LayerRecord &record : result.records) records.append(json_to_python(host::record_json(record)));
        out["records"] = records;
        return out;
    }, ::py::arg("robot"), ::py::arg("camera"), ::py::arg("robot_file"), ::py::arg("folder"),
       ::py::arg("layers") = std::vector<std::string>{}, ::py::arg("resume") = false, ::py::arg("overrides") = "",
       ::py::arg("progress") = ::py::none(), ::py::arg("stop") = ::py::none(),
       "Runs the chain of layers into a models folder; a dict of ok, failed_layer, reason and every layer's record "
       "(as run.jsonl). Raises ValueError when the chain cannot start.");
}

}  // namespace amb::py
