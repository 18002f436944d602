#include "sph/force_model.h"

#include <type_traits>

#include "sph/kernel_dispatch.h"

namespace floatsph {

// Defined in sph/force_model_factory.h, instantiated once per kernel and
// dimension in the files sph/CMakeLists.txt generates from sph/kernel_list.def.
template <int Dim, class Kernel>
std::unique_ptr<ForceModel<Dim>> make_force_model_for_kernel(const SchemeOptions<Dim>& o);

template <int Dim>
std::unique_ptr<ForceModel<Dim>> make_force_model(const SchemeOptions<Dim>& o) {
  return with_kernel<Dim>(o.kernel, o.h, [&](const auto& kernel) {
    return make_force_model_for_kernel<Dim, std::decay_t<decltype(kernel)>>(o);
  });
}

template std::unique_ptr<ForceModel<2>> make_force_model<2>(const SchemeOptions<2>&);
template std::unique_ptr<ForceModel<3>> make_force_model<3>(const SchemeOptions<3>&);

}  // namespace floatsph
