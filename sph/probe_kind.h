// What a probe measures (also the scene's `probes[i].type`).
#pragma once

namespace floatsph {

enum class ProbeKind { Pressure, Elevation, Front, KineticEnergy, Mass };

}  // namespace floatsph
