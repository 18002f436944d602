// Which instruction set the vectorised pair loop runs with. The project is
// built for the baseline x86-64 (SSE2) so that one binary runs anywhere; the
// contiguous fluid-fluid loop (sph/fluid_forces.h) is also compiled for AVX2
// and AVX-512 with GCC's target attribute and chosen once at run time by what
// the CPU supports. The environment variable FLOATSPH_PAIR_LOOP (generic,
// avx2 or avx512) picks a lower one, for measurements and tests.
#pragma once

#include <string>

namespace floatsph {

enum class PairLoopIsa { Generic, Avx2, Avx512 };

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define FLOATSPH_X86_SIMD 1
#define FLOATSPH_TARGET_AVX2 __attribute__((target("avx2,fma")))
#define FLOATSPH_TARGET_AVX512 \
  __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw,avx2,fma,prefer-vector-width=512")))
#else
#define FLOATSPH_X86_SIMD 0
#endif

// The best this CPU supports, lowered by FLOATSPH_PAIR_LOOP or by
// set_pair_loop_isa() (never raised above what the CPU supports).
PairLoopIsa pair_loop_isa();
// What the CPU supports.
PairLoopIsa best_pair_loop_isa();
// For tests: use isa from now on (clamped to what the CPU supports).
void set_pair_loop_isa(PairLoopIsa isa);
const char* pair_loop_isa_name(PairLoopIsa isa);
// With the generic (SSE2) instruction set the list loop runs (the row loop
// measured slower there); tests switch the row loop on to compare it with
// the list loop on any CPU.
bool pair_loop_generic_rows();
void set_pair_loop_generic_rows(bool on);

}  // namespace floatsph
