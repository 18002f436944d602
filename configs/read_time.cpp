// The time section.
#include "configs/scene_sections.h"

namespace floatsph {

TimeConfig read_time(const Field& field) {
  MapReader m(field, {"end", "output_interval", "probe_interval", "dt_min", "dt_max", "max_steps"});
  TimeConfig t;
  const Field end = m.required("end");
  t.end = end.real();
  end.require(t.end > 0, "must be > 0");

  t.output_interval = t.end / 50;
  if (auto f = m.find("output_interval")) {
    t.output_interval = f->real();
    f->require(t.output_interval > 0, "must be > 0");
  }
  t.probe_interval = t.output_interval / 10;
  if (auto f = m.find("probe_interval")) {
    t.probe_interval = f->real();
    f->require(t.probe_interval > 0, "must be > 0");
  }
  if (auto f = m.find("dt_min")) {
    t.dt_min = f->real();
    f->require(t.dt_min > 0, "must be > 0");
  }
  if (auto f = m.find("dt_max")) {
    t.dt_max = f->real();
    f->require(t.dt_max == 0 || t.dt_max >= t.dt_min, "must be 0 (no limit) or >= dt_min");
  }
  if (auto f = m.find("max_steps")) {
    t.max_steps = f->integer64();
    f->require(t.max_steps >= 0, "must be >= 0 (0 = no limit)");
  }
  return t;
}

}  // namespace floatsph
