// canopen_session_log: a BERT session on the simulated bus written as a candump log, for the check of our
// frame decoder against python-canopen (evals/canopen.py). The master starts the nodes (NMT, SDO
// configuration, PDO set-up, heartbeats), moves every joint on SYNC with RPDOs and TPDOs, then one node
// reports a drive fault (EMCY) and another reboots (boot-up) while the master halts and recovers. Every
// frame on the wire, both ways, in order.
//
//     canopen_session_log LOG
#include <cstdio>
#include <vector>

#include "devices/can/candump_log.hpp"
#include "simulated_bert.hpp"

int main(int argc, char **argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: canopen_session_log LOG\n");
        return 2;
    }
    amb::test::SimulatedBert b;
    if (!b.robot->start().is_ok()) {
        std::fprintf(stderr, "canopen_session_log: start failed: %s\n", b.robot->halt_reason().c_str());
        return 1;
    }
    std::vector<double> target;
    for (const auto &j : b.config.joints) target.push_back(0.5 * j.exploratory_limits().upper_rad);
    b.robot->command_positions(target.data(), nullptr);
    b.robot->run_until(b.now() + 0.3);
    b.nodes[3].inject_fault(0x2310, b.now(), b.network->outbox());   // overcurrent
    b.robot->run_until(b.now() + 0.2);
    b.nodes[4].reboot(b.now(), b.network->outbox());
    b.robot->run_until(b.now() + 0.2);
    b.robot->recover();
    b.robot->run_until(b.now() + 0.2);
    std::FILE *log = std::fopen(argv[1], "w");
    if (!log) {
        std::fprintf(stderr, "canopen_session_log: cannot write %s\n", argv[1]);
        return 2;
    }
    char line[96];
    for (const amb::host::can::CanFrame &f : b.traffic) {
        amb::host::can::format_candump_line(f, "can0", line, sizeof line);
        std::fprintf(log, "%s\n", line);
    }
    std::fclose(log);
    std::printf("%zu frames\n", b.traffic.size());
    return 0;
}
