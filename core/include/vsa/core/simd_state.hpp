#pragma once
// Clears the upper halves of the AVX registers before a hot integration loop.
//
// Why: the core is compiled for baseline x86-64 (legacy SSE encoding) so that it runs on any
// machine, while glibc's libm (sin, pow) and Qt pick AVX/FMA code at run time. A thread whose
// upper register state was left dirty by such code (Qt's string and drawing routines, or the
// parent thread, whose register state a new thread inherits) makes every legacy SSE instruction
// wait on the full register: measured in the workbench's study thread, one 4 s DOPRI5 run took
// 60–70 ms instead of 7 ms. VZEROUPPER costs a cycle, so it is issued at the top of each block of
// integration steps. It is a no-op on CPUs without AVX and on other architectures.
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace vsa {

#if defined(__x86_64__) || defined(__i386__)
namespace detail {
__attribute__((target("avx"))) inline void zero_upper_avx() {
  _mm256_zeroupper();
}
}  // namespace detail

inline void clear_upper_simd_state() {
  static const bool has_avx = __builtin_cpu_supports("avx");
  if (has_avx) detail::zero_upper_avx();
}
#else
inline void clear_upper_simd_state() {}
#endif

}  // namespace vsa
