// Exact state of a prescribed body at time t.
#pragma once

#include "bodies/body_description.h"
#include "bodies/body_engine.h"

namespace floatsph {

// body.position / body.orientation are the pose at t = 0.
BodyState prescribed_state(const BodyDescription& body, Real t);

}  // namespace floatsph
