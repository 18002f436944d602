#include "sph/simd_dispatch.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>

namespace floatsph {

namespace {

PairLoopIsa from_environment(PairLoopIsa best) {
  const char* v = std::getenv("FLOATSPH_PAIR_LOOP");
  if (v == nullptr) return best;
  PairLoopIsa asked = best;
  if (std::strcmp(v, "generic") == 0) asked = PairLoopIsa::Generic;
  if (std::strcmp(v, "avx2") == 0) asked = PairLoopIsa::Avx2;
  if (std::strcmp(v, "avx512") == 0) asked = PairLoopIsa::Avx512;
  return std::min(asked, best);
}

std::atomic<int>& chosen() {
  static std::atomic<int> isa{static_cast<int>(from_environment(best_pair_loop_isa()))};
  return isa;
}

}  // namespace

PairLoopIsa best_pair_loop_isa() {
#if FLOATSPH_X86_SIMD
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw"))
    return PairLoopIsa::Avx512;
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return PairLoopIsa::Avx2;
#endif
  return PairLoopIsa::Generic;
}

PairLoopIsa pair_loop_isa() {
  return static_cast<PairLoopIsa>(chosen().load());
}

void set_pair_loop_isa(PairLoopIsa isa) {
  chosen().store(static_cast<int>(std::min(isa, best_pair_loop_isa())));
}

namespace {
std::atomic<bool> generic_rows{false};
}

bool pair_loop_generic_rows() {
  return generic_rows.load();
}
void set_pair_loop_generic_rows(bool on) {
  generic_rows.store(on);
}

const char* pair_loop_isa_name(PairLoopIsa isa) {
  switch (isa) {
    case PairLoopIsa::Avx512:
      return "avx512";
    case PairLoopIsa::Avx2:
      return "avx2";
    default:
      return "generic";
  }
}

}  // namespace floatsph
