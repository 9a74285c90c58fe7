// bench_canopen_cycle: the CANopen master cycle of EposRobot with nine simulated EPOS nodes (the thesis's
// neck and arm) at 100 Hz, for `amb bench canopen`. Prints one JSON object: the CPU time of one master
// cycle (thread CPU time of service(), median over the runs), heap allocations per cycle, and the bus load
// at 1 Mbit/s from the exact bit count (stuffing included) of every frame on the wire during the run.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "allocation_counter.hpp"
#include "devices/can/bus_load.hpp"
#include "simulated_bert.hpp"

namespace {

double thread_cpu_s() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char **argv) {
    const int runs = argc > 1 ? std::atoi(argv[1]) : 7;
    const int cycles = argc > 2 ? std::atoi(argv[2]) : 500;
    amb::test::SimulatedBert b;
    if (!b.robot->start().is_ok()) {
        std::fprintf(stderr, "bench_canopen_cycle: start failed: %s\n", b.robot->halt_reason().c_str());
        return 1;
    }
    b.traffic.clear();
    std::vector<double> upper;
    for (const auto &j : b.config.joints) upper.push_back(j.exploratory_limits().upper_rad);
    std::vector<double> run_medians;
    std::size_t allocations = 0, counted_cycles = 0;
    const double bus_start = b.now();
    for (int run = -1; run < runs; ++run) {  // run -1 is the warm-up
        std::vector<double> cycle_s;
        for (int c = 0; c < cycles; ++c) {
            if (c % 100 == 0) {
                std::vector<double> target(upper.size());
                for (std::size_t j = 0; j < upper.size(); ++j) target[j] = upper[j] * ((c / 100) % 2 ? 0.6 : 0.2);
                b.robot->command_positions(target.data(), nullptr);
            }
            // The nodes run up to the next SYNC, then the master handles their frames and its cycle.
            b.network->run_for(b.robot->statistics().syncs ? 0.01 : 0.0);
            amb::test::CountAllocations scope;
            const double t0 = thread_cpu_s();
            b.robot->service();
            const double cpu_s = thread_cpu_s() - t0;
            if (run >= 0) allocations += scope.count(), ++counted_cycles;
            cycle_s.push_back(cpu_s);
        }
        if (run >= 0) run_medians.push_back(median(cycle_s));
    }
    const double duration = b.now() - bus_start;
    double bits = 0;
    for (const auto &f : b.traffic) bits += amb::host::can::frame_bits_on_wire(f);
    std::printf("{\"cycle_us\": %.3f, \"allocations_per_cycle\": %.6f, \"bus_load_pct\": %.3f, \"nodes\": %zu, "
                "\"sync_hz\": %.1f, \"frames_per_s\": %.1f, \"halted\": %s}\n",
                median(run_medians) * 1e6, static_cast<double>(allocations) / counted_cycles,
                100.0 * bits / duration / 1e6, b.nodes.size(), b.robot->statistics().syncs / duration,
                b.traffic.size() / duration, b.robot->halted() ? "true" : "false");
    return 0;
}
