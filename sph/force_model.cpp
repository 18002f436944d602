#include "sph/force_model.h"

#include <stdexcept>

#include "sph/kernels.h"

namespace floatsph {

template <int Dim, class Kernel>
std::unique_ptr<ForceModel<Dim>> make_force_model_for_kernel(const SchemeOptions<Dim>& o);

template <int Dim>
std::unique_ptr<ForceModel<Dim>> make_force_model(const SchemeOptions<Dim>& o) {
  switch (o.kernel) {
    case KernelType::CubicSpline:
      return make_force_model_for_kernel<Dim, CubicSpline<Dim>>(o);
    case KernelType::WendlandC2:
      return make_force_model_for_kernel<Dim, WendlandC2<Dim>>(o);
  }
  throw std::logic_error("unknown kernel");
}

template std::unique_ptr<ForceModel<2>> make_force_model<2>(const SchemeOptions<2>&);
template std::unique_ptr<ForceModel<3>> make_force_model<3>(const SchemeOptions<3>&);

}  // namespace floatsph
