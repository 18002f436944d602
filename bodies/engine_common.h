// Small pieces shared by the BodyEngine implementations.
#pragma once

#include "bodies/body_description.h"
#include "bodies/body_engine.h"
#include "bodies/mooring_law.h"

#include <optional>

namespace floatsph {

struct Substeps {
  int count = 1;
  Real length = 0;
};

// Fewest equal steps of at most max_substep that make up dt (> 0).
Substeps plan_substeps(Real dt, Real max_substep);

// A line's tension, stretch and force from its body's current state.
MooringState evaluate_mooring_state(const MooringLine& line, const BodyDescription& body,
                                    const BodyState& state);

// The state of a fixed or prescribed body at time t; empty for a free body,
// whose state only its engine knows.
std::optional<BodyState> kinematic_state(const BodyDescription& body, Real t);

}  // namespace floatsph
