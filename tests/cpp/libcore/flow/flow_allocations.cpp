// flow_allocations: counts the heap allocations of the block flow over a sequence of frames, for
// `amb bench flow` (allocations_per_frame). The frames come as one raw file of width x height grey
// frames; every frame is pushed once and every allocation between the first push and the last counted.
//
//     libcore_flow_allocations FRAMES.raw WIDTH HEIGHT RADIUS KERNEL SUBPIXEL
//     -> {"frames": 20, "allocations": 0}
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "allocation_counter.hpp"
#include "amb/amb.h"

namespace {

int fail(const char *what) {
    std::fprintf(stderr, "libcore_flow_allocations: %s\n", what);
    return 2;
}

template <class Enum>
bool parse_enum(const char *text, const char *const *names, int count, Enum *out) {
    for (int i = 0; i < count; ++i)
        if (std::strcmp(text, names[i]) == 0) {
            *out = static_cast<Enum>(i);
            return true;
        }
    return false;
}

}  // namespace

int main(int argc, char **argv) {
    if (argc != 7) return fail("usage: libcore_flow_allocations FRAMES.raw WIDTH HEIGHT RADIUS KERNEL SUBPIXEL");
    std::ifstream file(argv[1], std::ios::binary);
    if (!file) return fail("cannot open the frames file");
    const std::vector<std::uint8_t> frames((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    const char *kernels[] = {"auto", "scalar", "sse2", "avx2"};
    const char *subpixels[] = {"none", "parabola", "equiangular"};
    amb_block_flow_config config{};
    config.width = std::atoi(argv[2]);
    config.height = std::atoi(argv[3]);
    config.radius = std::atoi(argv[4]);
    if (!parse_enum(argv[5], kernels, 4, &config.kernel)) return fail("KERNEL must be auto, scalar, sse2 or avx2");
    if (!parse_enum(argv[6], subpixels, 3, &config.subpixel)) return fail("SUBPIXEL must be none, parabola or equiangular");
    char why[AMB_ERROR_TEXT_BYTES];
    if (amb_block_flow_check_config(&config, why, sizeof why) != AMB_OK) return fail(why);
    const std::size_t frame_bytes = static_cast<std::size_t>(config.width) * config.height;
    if (frames.empty() || frames.size() % frame_bytes != 0) return fail("the file is not a whole number of frames");

    const std::size_t bytes = amb_block_flow_bytes_required(&config);
    void *memory = std::aligned_alloc(AMB_ALIGNMENT, (bytes + AMB_ALIGNMENT - 1) / AMB_ALIGNMENT * AMB_ALIGNMENT);
    amb_block_flow *flow = nullptr;
    if (amb_block_flow_init(memory, bytes, &config, &flow) != AMB_OK) return fail("init failed");
    const std::size_t count = frames.size() / frame_bytes;
    std::size_t allocations;
    {
        amb::test::CountAllocations scope;
        for (std::size_t i = 0; i < count; ++i) {
            const amb_grey_image frame{frames.data() + i * frame_bytes, config.width, config.height, config.width};
            if (amb_block_flow_push(flow, &frame) != AMB_OK) return fail(amb_block_flow_last_error(flow));
        }
        allocations = scope.count();
    }
    std::printf("{\"frames\": %zu, \"allocations\": %zu}\n", count, allocations);
    std::free(memory);
    return 0;
}
