#pragma once
// The build that recorded a bit-for-bit reference: the compiler and the host's vector extensions
// (-march=native, DFDRL_NATIVE) decide the kernels' instructions and fused multiply-adds, and with
// them the last bits.  A reference test compares against it and skips on another build.
#include <string>

#include <fmt/format.h>

namespace dfdrl::test {

inline std::string buildFingerprint() {
    constexpr bool avx512 =
#ifdef __AVX512F__
        true;
#else
        false;
#endif
    constexpr bool fma =
#ifdef __FMA__
        true;
#else
        false;
#endif
    return fmt::format("build {} avx512f {} fma {}", __VERSION__, int(avx512), int(fma));
}

} // namespace dfdrl::test
