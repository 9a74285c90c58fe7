// frame_decoder.cpp: CANopen meaning of CAN frames, following Wireshark's dissector's vocabulary.
#include "devices/canopen/301/frame_decoder.hpp"

#include <cstdio>
#include <algorithm>
#include <cstring>

#include "devices/canopen/301/cob_id.hpp"
#include "devices/canopen/301/emcy.hpp"
#include "devices/canopen/301/nmt.hpp"
#include "devices/canopen/301/sdo_abort.hpp"
#include "devices/canopen/301/sdo_protocol.hpp"

namespace amb::host::canopen {

const char *frame_kind_name(FrameKind kind, int pdo_number) {
    static const char *const tpdo[] = {"PDO1 (tx)", "PDO2 (tx)", "PDO3 (tx)", "PDO4 (tx)"};
    static const char *const rpdo[] = {"PDO1 (rx)", "PDO2 (rx)", "PDO3 (rx)", "PDO4 (rx)"};
    switch (kind) {
    case FrameKind::nmt: return "NMT";
    case FrameKind::sync: return "SYNC";
    case FrameKind::emcy: return "EMCY";
    case FrameKind::time: return "TIME";
    case FrameKind::tpdo: return tpdo[(pdo_number - 1) & 3];
    case FrameKind::rpdo: return rpdo[(pdo_number - 1) & 3];
    case FrameKind::sdo_rx: return "Default-SDO (rx)";
    case FrameKind::sdo_tx: return "Default-SDO (tx)";
    case FrameKind::heartbeat: return "NMT Error Control";
    case FrameKind::boot_up: return "NMT Error Control (boot-up)";
    case FrameKind::lss: return "LSS";
    case FrameKind::error_frame: return "CAN error frame";
    default: return "unknown";
    }
}

namespace {

const char *client_command(std::uint8_t cs) {
    switch (cs) {
    case sdo::ccs_download_segment: return "Download segment request";
    case sdo::ccs_initiate_download: return "Initiate download request";
    case sdo::ccs_initiate_upload: return "Initiate upload request";
    case sdo::ccs_upload_segment: return "Upload segment request";
    case sdo::cs_abort: return "Abort transfer";
    case 5: return "Block upload";
    case 6: return "Block download";
    default: return "unknown command specifier";
    }
}

const char *server_command(std::uint8_t cs) {
    switch (cs) {
    case sdo::scs_upload_segment: return "Upload segment response";
    case sdo::scs_download_segment: return "Download segment response";
    case sdo::scs_initiate_upload: return "Initiate upload response";
    case sdo::scs_initiate_download: return "Initiate download response";
    case sdo::cs_abort: return "Abort transfer";
    case 5: return "Block download";
    case 6: return "Block upload";
    default: return "unknown command specifier";
    }
}

void decode_sdo(const can::CanFrame &f, bool from_client, DecodedFrame &d) {
    if (f.len < 1) return;
    const std::uint8_t command = f.data[0];
    const std::uint8_t cs = sdo::specifier(command);
    d.command = from_client ? client_command(cs) : server_command(cs);
    const bool initiate = from_client ? (cs == sdo::ccs_initiate_download || cs == sdo::ccs_initiate_upload)
                                      : (cs == sdo::scs_initiate_upload || cs == sdo::scs_initiate_download);
    const bool segment = from_client ? (cs == sdo::ccs_download_segment) : (cs == sdo::scs_upload_segment);
    if ((initiate || cs == sdo::cs_abort) && f.len >= 8) {
        d.has_object = true;
        d.index = get_u16(f.data.data() + 1);
        d.sub = f.data[3];
        std::memcpy(d.data, f.data.data() + 4, 4);
        d.value = get_u32(f.data.data() + 4);
        const bool carries_data = cs != sdo::cs_abort && (from_client ? cs == sdo::ccs_initiate_download
                                                                      : cs == sdo::scs_initiate_upload);
        if (carries_data) {
            d.expedited = (command & sdo::expedited_bit) != 0;
            d.size_indicated = (command & sdo::size_bit) != 0;
            d.data_bytes = d.expedited ? (d.size_indicated ? 4 - sdo::expedited_unused(command) : 4) : 4;
            if (d.expedited && d.data_bytes < 4) d.value &= (1u << (8 * d.data_bytes)) - 1u;
        } else {
            d.data_bytes = cs == sdo::cs_abort ? 4 : 0;
        }
    } else if (segment && f.len >= 8) {
        d.data_bytes = 7 - sdo::segment_unused(command);
        std::memcpy(d.data, f.data.data() + 1, 7);
    }
}

}  // namespace

DecodedFrame decode_frame(const can::CanFrame &f) {
    DecodedFrame d;
    if (f.error) return d.kind = FrameKind::error_frame, d;
    if (f.extended) return d;
    const std::uint32_t function = f.id & 0x780, node = f.id & 0x7F;
    d.node = static_cast<int>(node);
    if (f.id == cob_nmt) d.kind = FrameKind::nmt, d.node = f.len >= 2 ? f.data[1] : 0;
    else if (f.id == cob_sync) d.kind = FrameKind::sync;
    else if (function == cob_emcy && node) d.kind = FrameKind::emcy;
    else if (f.id == 0x100) d.kind = FrameKind::time;
    else if (f.id == 0x7E4 || f.id == 0x7E5) d.kind = FrameKind::lss;
    else if (function >= 0x180 && function <= 0x500 && node) {
        const bool tx = ((function - 0x180) / 0x80) % 2 == 0;
        d.kind = tx ? FrameKind::tpdo : FrameKind::rpdo;
        d.pdo_number = static_cast<int>((function - 0x180) / 0x100 + 1);
    } else if (function == cob_sdo_tx && node) d.kind = FrameKind::sdo_tx, decode_sdo(f, false, d);
    else if (function == cob_sdo_rx && node) d.kind = FrameKind::sdo_rx, decode_sdo(f, true, d);
    else if (function == cob_heartbeat && node)
        d.kind = f.len >= 1 && f.data[0] == 0 ? FrameKind::boot_up : FrameKind::heartbeat;
    return d;
}

void describe_frame(const can::CanFrame &f, char *text, std::size_t text_bytes) {
    if (text_bytes == 0) return;
    const DecodedFrame d = decode_frame(f);
    int n = std::snprintf(text, text_bytes, "%s", frame_kind_name(d.kind, d.pdo_number));
    auto more = [&](const char *format, auto... args) {
        if (n >= 0 && static_cast<std::size_t>(n) < text_bytes) n += std::snprintf(text + n, text_bytes - n, format, args...);
    };
    switch (d.kind) {
    case FrameKind::nmt:
        more(" command 0x%02X to node %d", f.len ? f.data[0] : 0, d.node);
        break;
    case FrameKind::emcy: {
        Emergency e;
        if (decode_emergency(f, e)) more(" node %d: 0x%04X %s, register 0x%02X", e.node, e.error_code,
                                         emcy_error_text(e.error_code), e.error_register);
        break;
    }
    case FrameKind::heartbeat:
        more(" node %d: %s", d.node, nmt_state_name(static_cast<NmtState>(f.len ? f.data[0] & 0x7F : 0xFF)));
        break;
    case FrameKind::sdo_rx:
    case FrameKind::sdo_tx:
        more(" node %d: %s", d.node, d.command);
        if (d.has_object) more(" 0x%04X:%02X", d.index, d.sub);
        if (std::strcmp(d.command, "Abort transfer") == 0) more(" 0x%08X %s", d.value, sdo_abort_text(d.value));
        else if (d.expedited) more(" expedited %d bytes 0x%0*X", d.data_bytes, 2 * d.data_bytes, d.value);
        break;
    case FrameKind::tpdo:
    case FrameKind::rpdo:
    case FrameKind::boot_up:
        more(" node %d", d.node);
        break;
    default:
        break;
    }
    if (d.kind == FrameKind::tpdo || d.kind == FrameKind::rpdo || d.kind == FrameKind::unknown) {
        more(" data");
        // A length beyond a classical frame's 8 bytes (a corrupt frame) shows what the frame holds.
        for (int i = 0; i < std::min<int>(f.len, static_cast<int>(f.data.size())); ++i) more(" %02X", f.data[i]);
    }
}

}  // namespace amb::host::canopen
