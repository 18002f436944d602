// Instantiates every viscosity x diffusion combination for one kernel and dimension.
#include "sph/force_model_factory.h"

namespace floatsph {
template std::unique_ptr<ForceModel<3>> make_force_model_for_kernel<3, WendlandC2<3>>(
    const SchemeOptions<3>&);
}  // namespace floatsph
