// Whether the vectorised kernels (AVX2, core/*_avx2.cpp) run: where the CPU has AVX2, unless the
// environment variable CASCADE_KERNEL=scalar asks for the scalar reference. Both give the same
// bits (the tests hold them equal), so the choice changes only the run time.
#pragma once

#include <cstdlib>
#include <cstring>

namespace cascade {

inline bool use_avx2() {
    const char* choice = std::getenv("CASCADE_KERNEL");
    if (choice && std::strcmp(choice, "scalar") == 0) return false;
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2");
}

}  // namespace cascade
