// Contact material of a body or a static wall.
#pragma once

#include "sph/real.h"

namespace floatsph {

// Bullet combines the two sides of a contact by multiplying their
// coefficients: a body with restitution 0.5 hitting a wall with restitution
// 1 rebounds with 0.5.
struct ContactParams {
  Real restitution = 0.0;
  Real friction = 0.5;
};

}  // namespace floatsph
