#include "coupling/added_mass.h"

#include <algorithm>

#include "bodies/body_frame.h"

namespace floatsph {

DisplacedFluid displaced_fluid(const BodyDescription& body, Real fluid_density) {
  DisplacedFluid f;
  f.free = body.motion == MotionKind::Free;
  if (!f.free || !(body.mass > 0)) return f;
  f.mass = fluid_density * body.shape.measure();
  const Real scale = f.mass / body.mass;
  f.inertia = scale * body.inertia;
  f.principal_moments = scale * body_frame(body).axes.moments;
  return f;
}

AddedInertia added_inertia(const DisplacedFluid& fluid, Real wetted_share, Real coefficient) {
  AddedInertia a;
  if (!fluid.free) return a;
  const Real s = coefficient * std::clamp<Real>(wetted_share, 0, 1);
  a.mass = s * fluid.mass;
  a.principal_moments = s * fluid.principal_moments;
  a.inertia = s * fluid.inertia;
  return a;
}

}  // namespace floatsph
