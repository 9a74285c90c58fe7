// error_frame.cpp: decoding SocketCAN error frames into plain words.
#include "devices/can/error_frame.hpp"

#include <cstdio>
#include <cstring>

#include <linux/can/error.h>

namespace amb::host::can {

std::uint32_t error_classes_of_interest() {
    return CAN_ERR_TX_TIMEOUT | CAN_ERR_CRTL | CAN_ERR_PROT | CAN_ERR_TRX | CAN_ERR_ACK | CAN_ERR_BUSOFF |
           CAN_ERR_RESTARTED;
}

bool is_bus_off(const CanFrame &frame) { return frame.error && (frame.id & CAN_ERR_BUSOFF); }

bool is_bus_degraded(const CanFrame &frame) {
    if (!frame.error) return false;
    if (frame.id & CAN_ERR_BUSOFF) return true;
    return (frame.id & CAN_ERR_CRTL) && (frame.data[1] & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE));
}

namespace {

struct Text {
    char *out;
    std::size_t room;
    std::size_t used = 0;
    void add(const char *piece) {
        if (room == 0) return;
        const int n = std::snprintf(out + used, room - used, "%s%s", used ? ", " : "", piece);
        if (n > 0) used = std::min(room - 1, used + static_cast<std::size_t>(n));
    }
};

}  // namespace

void describe_error_frame(const CanFrame &frame, char *text, std::size_t text_bytes) {
    if (text_bytes == 0) return;
    text[0] = '\0';
    Text t{text, text_bytes};
    if (!frame.error) return t.add("not an error frame");
    const std::uint32_t c = frame.id;
    if (c & CAN_ERR_BUSOFF) t.add("bus off");
    if (c & CAN_ERR_TX_TIMEOUT) t.add("transmit timeout");
    if (c & CAN_ERR_LOSTARB) t.add("lost arbitration");
    if (c & CAN_ERR_CRTL) {
        const std::uint8_t d = frame.data[1];
        if (d & CAN_ERR_CRTL_RX_OVERFLOW) t.add("controller problem: RX buffer overflow");
        if (d & CAN_ERR_CRTL_TX_OVERFLOW) t.add("controller problem: TX buffer overflow");
        if (d & CAN_ERR_CRTL_RX_WARNING) t.add("controller problem: RX error warning");
        if (d & CAN_ERR_CRTL_TX_WARNING) t.add("controller problem: TX error warning");
        if (d & CAN_ERR_CRTL_RX_PASSIVE) t.add("controller problem: RX error passive");
        if (d & CAN_ERR_CRTL_TX_PASSIVE) t.add("controller problem: TX error passive");
        if (d & CAN_ERR_CRTL_ACTIVE) t.add("controller recovered to error active");
        if (d == 0) t.add("controller problem");
    }
    if (c & CAN_ERR_PROT) t.add("protocol violation");
    if (c & CAN_ERR_TRX) t.add("transceiver problem");
    if (c & CAN_ERR_ACK) t.add("no ACK on transmission");
    if (c & CAN_ERR_BUSERROR) t.add("bus error");
    if (c & CAN_ERR_RESTARTED) t.add("controller restarted");
    if (t.used == 0) t.add("unspecified error");
}

}  // namespace amb::host::can
