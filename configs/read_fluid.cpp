// The fluid section: material, spacing, sound speed and the initial blocks.
#include "configs/box_reader.h"
#include "configs/read_options.h"
#include "configs/scene_sections.h"

namespace floatsph {
namespace {

FluidBlock read_block(const Field& field, int dimension) {
  MapReader m(field, {"box", "polygon", "velocity"});
  m.exclusive("box", "polygon");
  FluidBlock b;
  if (auto f = m.find("box")) {
    MapReader box(*f, {"min", "max"});
    b.kind = FluidBlockKind::Box;
    read_box(box, dimension, b.min, b.max);
  } else if (auto p = m.find("polygon")) {
    if (dimension != 2) p->fail("polygon blocks are 2D only; use box in 3D");
    b.kind = FluidBlockKind::Polygon;
    b.points = read_polygon(*p);
    b.min = b.max = b.points.front();
    for (const auto& q : b.points) {
      b.min = b.min.cwiseMin(q);
      b.max = b.max.cwiseMax(q);
    }
  } else {
    m.required("box");
  }
  b.velocity = m.point("velocity", dimension, Vec3::Zero());
  return b;
}

}  // namespace

FluidConfig read_fluid(const Field& field, int dimension) {
  // The keys, and density, dp, gamma: configs/scene_options.cpp; sound_speed
  // and blocks below.
  SceneConfig scene;
  scene.dimension = dimension;
  read_options(field, "fluid", scene);
  FluidConfig fluid = scene.fluid;
  const MapReader m(field, option_keys("fluid"));
  if (auto f = m.find("sound_speed")) {
    if (f->is_scalar() && f->node().Scalar() == "auto") {
      fluid.sound_speed_auto = true;
    } else {
      Real c0 = 0;
      if (!f->is_scalar() || !YAML::convert<Real>::decode(f->node(), c0)) {
        f->fail("expected a number (m/s) or auto (got " + f->shown() + ")");
      }
      fluid.sound_speed = f->real();
      fluid.sound_speed_auto = false;
      f->require(fluid.sound_speed > 0, "must be > 0 (or auto)");
    }
  }
  const Field blocks = m.required("blocks");
  fluid.blocks_line = blocks.line();
  for (const auto& item : blocks.items()) fluid.blocks.push_back(read_block(item, dimension));
  blocks.require(!fluid.blocks.empty(), "needs at least one fluid block");
  return fluid;
}

}  // namespace floatsph
