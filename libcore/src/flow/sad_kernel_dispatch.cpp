// sad_kernel_dispatch.cpp: which block-search kernels this CPU can run, chosen at run time.
#include "amb/flow/sad_search.hpp"

#if defined(__arm__)
#include <asm/hwcap.h>
#include <sys/auxv.h>
#endif

namespace amb::flow {

bool kernel_available(amb_flow_kernel kernel) {
    switch (kernel) {
    case AMB_FLOW_KERNEL_AUTO:
    case AMB_FLOW_KERNEL_SCALAR: return true;
#if defined(__x86_64__)
    case AMB_FLOW_KERNEL_SSE2: return true;
    case AMB_FLOW_KERNEL_AVX2: return __builtin_cpu_supports("avx2");
#elif defined(__aarch64__)
    case AMB_FLOW_KERNEL_NEON: return true;  // Advanced SIMD is part of every ARMv8-A CPU
#elif defined(__arm__)
    case AMB_FLOW_KERNEL_NEON: return (getauxval(AT_HWCAP) & HWCAP_NEON) != 0;  // optional on ARMv7
#endif
    default: return false;
    }
}

amb_flow_kernel resolve_kernel(amb_flow_kernel kernel) {
    if (kernel != AMB_FLOW_KERNEL_AUTO) return kernel;
    if (kernel_available(AMB_FLOW_KERNEL_AVX2)) return AMB_FLOW_KERNEL_AVX2;
    if (kernel_available(AMB_FLOW_KERNEL_SSE2)) return AMB_FLOW_KERNEL_SSE2;
    if (kernel_available(AMB_FLOW_KERNEL_NEON)) return AMB_FLOW_KERNEL_NEON;
    return AMB_FLOW_KERNEL_SCALAR;
}

SadKernel kernel_function(amb_flow_kernel resolved) {
    switch (resolved) {
#if defined(__x86_64__)
    case AMB_FLOW_KERNEL_SSE2: return search_block_sse2;
    case AMB_FLOW_KERNEL_AVX2: return search_block_avx2;
#elif defined(__aarch64__) || defined(__arm__)
    case AMB_FLOW_KERNEL_NEON: return search_block_neon;
#endif
    default: return search_block_scalar;
    }
}

}  // namespace amb::flow

extern "C" int amb_flow_kernel_available(amb_flow_kernel kernel) { return amb::flow::kernel_available(kernel); }

extern "C" const char *amb_flow_kernel_name(amb_flow_kernel kernel) {
    switch (kernel) {
    case AMB_FLOW_KERNEL_AUTO: return "auto";
    case AMB_FLOW_KERNEL_SCALAR: return "scalar";
    case AMB_FLOW_KERNEL_SSE2: return "sse2";
    case AMB_FLOW_KERNEL_AVX2: return "avx2";
    case AMB_FLOW_KERNEL_NEON: return "neon";
    default: return "unknown";
    }
}
