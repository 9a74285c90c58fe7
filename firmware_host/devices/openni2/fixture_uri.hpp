// fixture_uri.hpp: how OpenNI2 users address the project's fixture driver, and the one property it adds.
#pragma once

#include <cstring>

namespace amb::openni2 {

// A device URI "amb-fixture:<folder>" opens the fixture in <folder> (see fixture_driver/fixture_folder.hpp).
inline constexpr char kFixtureUriScheme[] = "amb-fixture:";

inline bool is_fixture_uri(const char *uri) {
    return uri && std::strncmp(uri, kFixtureUriScheme, sizeof kFixtureUriScheme - 1) == 0;
}

// Device property (char[kFixtureErrorBytes], zero-terminated): why the device stopped streaming, or "".
inline constexpr int kFixturePropertyStreamError = 0x616d6201;
inline constexpr int kFixtureErrorBytes = 256;

// Depth values must stay below this (the Kinect's range, and the bound OpenNI2's recorder codes depth with).
inline constexpr int kFixtureMaxDepthMm = 10000;

}  // namespace amb::openni2
