#pragma once
// Whether the step may take its AVX (AVX2) lanes on this CPU: glibc's view of the CPU,
// which GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-AVX switches off as it does glibc's own
// code paths. So the CTest entry GoldenHashesWithoutFmaOrAvx (tests/CMakeLists.txt) runs
// whole golden scenarios on the scalar code, as a CPU without AVX would (docs/scaling.md,
// "The same bits on every CPU"). Elsewhere (no glibc 2.33) the CPU is asked.

#if defined(__x86_64__) && __has_include(<sys/platform/x86.h>)
#define SIDESTEP_CPU_LANES_FROM_GLIBC 1
#if defined(__clang__)
#define _Bool bool  // the header is C; clang's C++ has no _Bool (GCC's accepts it)
#include <sys/platform/x86.h>
#undef _Bool
#else
#include <sys/platform/x86.h>
#endif
#endif

namespace sidestep {

inline bool cpu_runs_avx() {
#if defined(SIDESTEP_CPU_LANES_FROM_GLIBC)
  return CPU_FEATURE_ACTIVE(AVX);  // also false where the OS does not save AVX's registers
#elif defined(__x86_64__)
  return __builtin_cpu_supports("avx");
#else
  return false;
#endif
}

// AVX2 needs AVX too: the tunable -AVX alone leaves AVX2 marked active.
inline bool cpu_runs_avx2() {
#if defined(SIDESTEP_CPU_LANES_FROM_GLIBC)
  return CPU_FEATURE_ACTIVE(AVX) && CPU_FEATURE_ACTIVE(AVX2);
#elif defined(__x86_64__)
  return __builtin_cpu_supports("avx") && __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

}  // namespace sidestep
