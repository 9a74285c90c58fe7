// live_protocol.hpp: how a simulator feeds a live device of the project's OpenNI2 driver, the camera of a
// simulated robot served as a device (URI "amb-live:<socket path>").
//
// The simulator listens on a Unix stream socket; the driver connects when the device is opened. Numbers
// are little-endian.
//   hello, once from the simulator:  "AMBLIVE1", int32 width, int32 height, float64 fx, fy, cx, cy, rate_hz
//   a frame, each from the simulator: "FRAM", uint32 frame index (from 1), uint64 timestamp (microseconds),
//                                     width x height uint16 depth (mm, registered to colour, 0: none),
//                                     width x height x 3 uint8 RGB
// The simulator closing the socket ends the device, as a camera unplugged. The frames come when the
// simulator renders them, paced by its own clock (in lock-step with the host's, see can/lockstep_clock.hpp).
#pragma once

#include <cstdint>
#include <cstring>

namespace amb::openni2 {

inline constexpr char kLiveUriScheme[] = "amb-live:";
inline constexpr char kLiveHello[8] = {'A', 'M', 'B', 'L', 'I', 'V', 'E', '1'};
inline constexpr char kLiveFrame[4] = {'F', 'R', 'A', 'M'};
inline constexpr std::size_t kLiveHelloBytes = 8 + 2 * 4 + 5 * 8;
inline constexpr std::size_t kLiveFrameHeaderBytes = 4 + 4 + 8;

inline bool is_live_uri(const char *uri) { return uri && std::strncmp(uri, kLiveUriScheme, sizeof kLiveUriScheme - 1) == 0; }

}  // namespace amb::openni2
