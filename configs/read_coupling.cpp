// The coupling and collisions sections.
#include "configs/scene_sections.h"

namespace floatsph {

CouplingConfig read_coupling(const Field& field, const CouplingConfig& defaults) {
  MapReader m(field, {"interval_steps", "force", "body_substeps", "engine"});
  CouplingConfig c = defaults;
  if (auto f = m.find("interval_steps")) {
    c.interval_steps = f->integer();
    f->require(c.interval_steps >= 1, "must be >= 1");
  }
  c.force = m.choice("force", c.force);
  if (auto f = m.find("body_substeps")) {
    c.body_substeps = f->integer();
    f->require(c.body_substeps >= 1, "must be >= 1");
  }
  c.engine = m.choice("engine", c.engine);
  return c;
}

CollisionsConfig read_collisions(const Field& field) {
  CollisionsConfig c;
  if (field.is_scalar()) {
    c.enabled = field.boolean();
    return c;
  }
  MapReader m(field, {"enabled"});
  c.enabled = m.boolean("enabled", c.enabled);
  return c;
}

}  // namespace floatsph
