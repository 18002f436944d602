// The one place where a run-time KernelType becomes a kernel object: every
// user of the scene's kernel (force model, Shepard filter, shifting, probes,
// surface pressure) goes through with_kernel, so a kernel is chosen the same
// way everywhere and an unknown value is an error, never another kernel.
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "sph/kernels.h"

namespace floatsph {

// Calls f(kernel) with the kernel `type` of smoothing length h and returns
// what f returns (the same type for every kernel). The switch names every
// listed kernel (no default: -Wswitch sees a missing one); a value outside
// the enum throws std::invalid_argument.
template <int Dim, class F>
decltype(auto) with_kernel(KernelType type, Real h, F&& f) {
  switch (type) {
#define FLOATSPH_KERNEL(T) \
  case KernelType::T:      \
    return std::forward<F>(f)(T<Dim>(h));
#include "sph/kernel_list.def"
#undef FLOATSPH_KERNEL
  }
  throw std::invalid_argument("unknown kernel type " + std::to_string(static_cast<int>(type)));
}

// Every kernel with its YAML name (T<Dim>::name), in list order: the same
// shape as EnumNames<E>::entries in configs/config_enums.h.
inline constexpr std::array kernel_names{
#define FLOATSPH_KERNEL(T) std::pair{KernelType::T, std::string_view(T<2>::name)},
#include "sph/kernel_list.def"
#undef FLOATSPH_KERNEL
};

// The YAML name of a kernel ("wendland_c2"); throws for a value outside the enum.
inline std::string_view kernel_name(KernelType type) {
  for (const auto& [t, name] : kernel_names)
    if (t == type) return name;
  throw std::invalid_argument("unknown kernel type " + std::to_string(static_cast<int>(type)));
}

// The kernel named `name`, or nothing.
inline std::optional<KernelType> kernel_from_name(std::string_view name) {
  for (const auto& [t, n] : kernel_names)
    if (n == name) return t;
  return std::nullopt;
}

}  // namespace floatsph
