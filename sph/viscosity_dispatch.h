// The one place where a run-time ViscosityType becomes a viscosity policy
// (sph/viscosity.h), built from the run's options. An unknown value is an
// error, never another model.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "sph/viscosity.h"

namespace floatsph {

// Calls f(policy) with the policy of o.viscosity made by from_options(o) and
// returns what f returns. The switch names every listed model (no default:
// -Wswitch sees a missing one); a value outside the enum throws.
template <int Dim, class F>
decltype(auto) with_viscosity(const SchemeOptions<Dim>& o, F&& f) {
  switch (o.viscosity) {
#define FLOATSPH_VISCOSITY(V, P) \
  case ViscosityType::V:         \
    return std::forward<F>(f)(P<Dim>::from_options(o));
#include "sph/viscosity_list.def"
#undef FLOATSPH_VISCOSITY
  }
  throw std::invalid_argument("unknown viscosity type " +
                              std::to_string(static_cast<int>(o.viscosity)));
}

// Every viscosity model with its YAML name (P<Dim>::name), in list order: the
// same shape as EnumNames<E>::entries in configs/config_enums.h.
inline constexpr std::array viscosity_names{
#define FLOATSPH_VISCOSITY(V, P) std::pair{ViscosityType::V, std::string_view(P<2>::name)},
#include "sph/viscosity_list.def"
#undef FLOATSPH_VISCOSITY
};

}  // namespace floatsph
