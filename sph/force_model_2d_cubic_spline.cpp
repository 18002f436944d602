// Instantiates every viscosity x diffusion combination for one kernel and dimension.
#include "sph/force_model_factory.h"

namespace floatsph {
template std::unique_ptr<ForceModel<2>> make_force_model_for_kernel<2, CubicSpline<2>>(
    const SchemeOptions<2>&);
}  // namespace floatsph
