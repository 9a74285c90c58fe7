// can_command.cpp: amb-host can ...: decode a capture, serve simulated EPOS nodes on a socket, probe a
// CANopen node with the master's services (SDO both kinds, PDO set-up, SYNC, NMT).
#include <algorithm>
#include <cerrno>
#include <climits>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "config/robot_config.hpp"
#include "devices/can/bus_clock.hpp"
#include "devices/can/can_bus.hpp"
#include "devices/can/candump_log.hpp"
#include "devices/can/pcapng_reader.hpp"
#include "devices/canopen/301/cob_id.hpp"
#include "devices/canopen/301/frame_decoder.hpp"
#include "devices/canopen/301/nmt.hpp"
#include "devices/canopen/301/pdo_mapping.hpp"
#include "devices/canopen/301/sdo_abort.hpp"
#include "devices/canopen/301/sdo_client.hpp"
#include "devices/canopen/301/sync_producer.hpp"
#include "commands.hpp"
#include "devices/epos/frame_outbox.hpp"
#include "devices/epos/simulated_epos.hpp"
#include "inherited_socket.hpp"

namespace amb::host::app {
namespace {

constexpr const char *usage =
    "usage: amb-host can decode FILE            frames of a pcapng capture or candump log, one per line (TSV)\n"
    "       amb-host can sim-epos --fd N [--robot FILE] [--nodes 1,2,...]\n"
    "                                           simulated EPOS nodes on socket N (a SOCK_SEQPACKET socketpair\n"
    "                                           carrying struct can_frame) until the peer closes it\n"
    "       amb-host can probe --fd N --node ID  the master's services against node ID: SDO expedited and\n"
    "                                           segmented, PDO set-up, NMT start, SYNC; prints JSON\n";

bool ends_with(const std::string &s, const char *tail) {
    const std::size_t n = std::strlen(tail);
    return s.size() >= n && s.compare(s.size() - n, n, tail) == 0;
}

int decode(const std::string &path) {
    std::vector<can::CanFrame> frames;
    const Status s = ends_with(path, ".pcapng") ? can::read_pcapng_can(path, frames) : can::read_candump_log(path, frames);
    if (!s) {
        std::fprintf(stderr, "amb-host: %s\n", s.message().c_str());
        return exit_failure;
    }
    std::printf("frame\ttime_s\tcob_id\ttype\tnode\tcommand\tindex\tsub\tdata\tdescription\n");
    const double t0 = frames.empty() ? 0.0 : frames[0].time_s;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const can::CanFrame &f = frames[i];
        const canopen::DecodedFrame d = canopen::decode_frame(f);
        char data[24] = "", text[200];
        for (int k = 0; k < (d.has_object ? 4 : f.len); ++k)
            std::snprintf(data + 2 * k, 3, "%02x", d.has_object ? d.data[k] : f.data[k]);
        canopen::describe_frame(f, text, sizeof text);
        std::printf("%zu\t%.6f\t0x%03" PRIX32 "\t%s\t%d\t%s\t", i + 1, f.time_s - t0, f.id,
                    canopen::frame_kind_name(d.kind, d.pdo_number), d.node, d.command);
        if (d.has_object) std::printf("0x%04X\t0x%02X\t", d.index, d.sub);
        else std::printf("\t\t");
        std::printf("%s\t%s\n", data, text);
    }
    return exit_ok;
}

bool parse_int(const char *text, int &value) {
    char *end = nullptr;
    errno = 0;
    const long v = std::strtol(text, &end, 0);
    if (!text[0] || *end || errno || v < INT_MIN || v > INT_MAX) return false;
    value = static_cast<int>(v);
    return true;
}

int sim_epos(int fd, const std::string &robot_path, const std::vector<int> &wanted_nodes) {
    std::vector<epos::SimulatedEposConfig> configs;
    if (!robot_path.empty()) {
        RobotConfig robot;
        const Status s = load_robot_config(robot_path, robot);
        if (!s) return std::fprintf(stderr, "amb-host: %s\n", s.message().c_str()), exit_failure;
        for (const JointConfig &j : robot.joints) {
            epos::SimulatedEposConfig c;
            c.node = j.can_node_id;
            c.encoder_counts_per_rev = j.encoder_counts_per_rev;
            if (wanted_nodes.empty() || std::find(wanted_nodes.begin(), wanted_nodes.end(), c.node) != wanted_nodes.end())
                configs.push_back(c);
        }
    } else {
        for (int n : wanted_nodes.empty() ? std::vector<int>{1} : wanted_nodes) {
            epos::SimulatedEposConfig c;
            c.node = n;
            configs.push_back(c);
        }
    }
    can::CanBus bus = can::CanBus::adopt_socket(fd);
    can::MonotonicClock clock;
    std::vector<epos::SimulatedEpos> nodes(configs.size());
    epos::FrameOutbox outbox;
    for (std::size_t i = 0; i < nodes.size(); ++i) nodes[i].init(configs[i], clock.now_s());
    for (;;) {
        const double now = clock.now_s();
        can::CanFrame frame;
        for (;;) {
            const can::ReadResult r = bus.read(frame);
            if (r == can::ReadResult::closed) return exit_ok;
            if (r == can::ReadResult::failed)
                return std::fprintf(stderr, "amb-host can sim-epos: reading the socket failed: %s\n",
                                    std::strerror(bus.last_errno())), exit_failure;
            if (r == can::ReadResult::empty) break;
            if (r == can::ReadResult::frame)
                for (epos::SimulatedEpos &n : nodes) n.on_frame(frame, now, outbox);
        }
        for (epos::SimulatedEpos &n : nodes) n.process(now, outbox);
        while (outbox.pop_due(now, frame)) bus.try_write(frame);
        bus.wait_readable(0.0005);
    }
}

// The probe's SDO transfers, blocking on the monotonic clock.
struct Probe {
    can::CanBus bus;
    can::MonotonicClock clock;
    canopen::SdoClient sdo;
    std::vector<can::CanFrame> other;  // non-SDO frames seen while waiting

    std::string transfer() {
        while (sdo.busy()) {
            bus.wait_readable(0.001);
            can::CanFrame f;
            while (bus.read(f) == can::ReadResult::frame)
                if (!sdo.on_frame(f, clock.now_s())) other.push_back(f);
            sdo.process(clock.now_s());
        }
        if (sdo.result() == canopen::SdoResult::done) return "";
        char text[160];
        std::snprintf(text, sizeof text, "SDO 0x%04X:%02X %s 0x%08X %s", sdo.index(), sdo.sub(),
                      canopen::sdo_result_name(sdo.result()), sdo.abort_code(), canopen::sdo_abort_text(sdo.abort_code()));
        return text;
    }
    std::string upload(std::uint16_t index, std::uint8_t sub, std::uint8_t *buffer, std::size_t capacity) {
        sdo.start_upload(index, sub, buffer, capacity, clock.now_s());
        return transfer();
    }
    std::string download(std::uint16_t index, std::uint8_t sub, const std::uint8_t *data, std::size_t size) {
        sdo.start_download(index, sub, data, size, clock.now_s());
        return transfer();
    }
};

void json_string(const std::uint8_t *text, std::size_t size) {
    std::putchar('"');
    for (std::size_t i = 0; i < size; ++i) {
        const char c = static_cast<char>(text[i]);
        if (c == '"' || c == '\\') std::printf("\\%c", c);
        else if (c >= 32 && c < 127) std::putchar(c);
        else std::printf("\\u%04x", static_cast<unsigned char>(c));
    }
    std::putchar('"');
}

int probe(int fd, int node) {
    Probe p{can::CanBus::adopt_socket(fd), {}, {}, {}};
    p.sdo.init(p.bus, {node, 0.2, 2});
    std::uint8_t device_type[4] = {}, name[64] = {};
    std::string error = p.upload(0x1000, 0, device_type, sizeof device_type);
    std::size_t name_size = 0;
    if (error.empty()) error = p.upload(0x1008, 0, name, sizeof name), name_size = p.sdo.size();
    const char domain[] = "segmented download from the amb master";
    if (error.empty()) error = p.download(0x2000, 0, reinterpret_cast<const std::uint8_t *>(domain), sizeof domain - 1);
    canopen::PdoMapping tpdo, rpdo;
    tpdo.transmit = true, tpdo.number = 1, tpdo.cob_id = canopen::tpdo_cob(1, node), tpdo.transmission_type = 1;
    tpdo.entries[0] = {0x6041, 0, 16}, tpdo.entries[1] = {0x6064, 0, 32}, tpdo.entry_count = 2;
    rpdo.number = 1, rpdo.cob_id = canopen::rpdo_cob(1, node);
    rpdo.entries[0] = {0x6040, 0, 16}, rpdo.entries[1] = {0x607A, 0, 32}, rpdo.entry_count = 2;
    for (const canopen::PdoMapping *m : {&tpdo, &rpdo}) {
        canopen::SdoWrite writes[canopen::max_pdo_setup_writes];
        const std::size_t n = canopen::pdo_setup_writes(*m, writes, canopen::max_pdo_setup_writes);
        for (std::size_t i = 0; i < n && error.empty(); ++i) {
            std::uint8_t bytes[4];
            canopen::put_u32(bytes, writes[i].value);
            error = p.download(writes[i].index, writes[i].sub, bytes, writes[i].bytes);
        }
    }
    std::vector<std::uint32_t> statuswords, positions;
    if (error.empty()) {
        p.bus.write(canopen::nmt_frame(canopen::NmtCommand::start, node));
        canopen::SyncProducer sync;
        sync.init(p.bus, 0.01, p.clock.now_s() + 0.05);
        const double end = p.clock.now_s() + 0.05 + 0.2;
        while (p.clock.now_s() < end) {
            if (sync.process(p.clock.now_s())) {
                const std::uint32_t values[2] = {0x000F, 1000u + static_cast<std::uint32_t>(sync.count())};
                p.bus.write(canopen::pack_pdo(rpdo, values));
            }
            p.bus.wait_readable(0.001);
            can::CanFrame f;
            while (p.bus.read(f) == can::ReadResult::frame) p.other.push_back(f);
        }
        for (const can::CanFrame &f : p.other) {
            std::uint32_t values[2];
            if (f.id == tpdo.cob_id && canopen::unpack_pdo(tpdo, f, values))
                statuswords.push_back(values[0]), positions.push_back(values[1]);
        }
    }
    std::printf("{\"node\": %d, \"device_type\": %" PRIu32 ", \"device_name\": ", node, canopen::get_u32(device_type));
    json_string(name, name_size);
    std::printf(", \"tpdo_count\": %zu, \"statuswords\": [", statuswords.size());
    for (std::size_t i = 0; i < statuswords.size(); ++i) std::printf("%s%" PRIu32, i ? ", " : "", statuswords[i]);
    std::printf("], \"positions\": [");
    for (std::size_t i = 0; i < positions.size(); ++i)
        std::printf("%s%" PRId32, i ? ", " : "", static_cast<std::int32_t>(positions[i]));
    std::printf("], \"error\": ");
    json_string(reinterpret_cast<const std::uint8_t *>(error.data()), error.size());
    std::printf("}\n");
    return error.empty() ? exit_ok : exit_failure;
}

}  // namespace

int run_can(int argc, char **argv) {
    if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")))
        return std::fputs(usage, stdout), exit_ok;
    if (argc == 3 && !std::strcmp(argv[1], "decode")) return decode(argv[2]);
    if (argc >= 2 && (!std::strcmp(argv[1], "sim-epos") || !std::strcmp(argv[1], "probe"))) {
        int node = -1;
        std::string robot, fd_text;
        std::vector<int> nodes;
        for (int i = 2; i + 1 < argc; i += 2) {
            const std::string option = argv[i];
            int value = 0;
            if (option == "--fd") fd_text = argv[i + 1];
            else if (option == "--node" && parse_int(argv[i + 1], value)) node = value;
            else if (option == "--robot") robot = argv[i + 1];
            else if (option == "--nodes") {
                for (char *t = std::strtok(argv[i + 1], ","); t; t = std::strtok(nullptr, ","))
                    if (parse_int(t, value)) nodes.push_back(value);
            } else {
                std::fprintf(stderr, "amb-host can: bad option '%s %s'\n%s", argv[i], argv[i + 1], usage);
                return exit_usage;
            }
        }
        const bool serve = !std::strcmp(argv[1], "sim-epos");
        if (argc % 2 != 0 || fd_text.empty()) return std::fputs(usage, stderr), exit_usage;
        if (!serve && (node < 1 || node > 127))
            return std::fprintf(stderr, "amb-host can probe: --node must be 1..127\n%s", usage), exit_usage;
        int fd = -1;
        if (const Status s = inherited_socket("--fd " + fd_text, fd_text, fd); !s)
            return std::fprintf(stderr, "amb-host can %s: %s\n", argv[1], s.message().c_str()), exit_usage;
        return serve ? sim_epos(fd, robot, nodes) : probe(fd, node);
    }
    std::fputs(usage, stderr);
    return exit_usage;
}

}  // namespace amb::host::app
