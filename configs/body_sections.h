// Readers for the parts of a body entry (shape, motion, orientation, ...).
// Internal to configs/.
#pragma once

#include "configs/scene_config.h"
#include "configs/yaml_reader.h"

namespace floatsph {

ShapeConfig read_shape(const Field& field, int dimension);

// An angular velocity: in 2D a number, counter-clockwise positive in the x-z
// view, stored as (0, -w, 0); in 3D [wx, wy, wz].
Vec3 read_angular_velocity(const Field& field, int dimension);

// 3D orientation: [rx, ry, rz] in degrees (R = Rz Ry Rx: about x first, then
// y, then z, world axes) or {quaternion: [w, x, y, z]}.
Quat read_orientation(const Field& field);

// 2D: a number (I_yy per metre). 3D: [Ixx, Iyy, Izz] or a 3x3 list of rows.
Mat3 read_inertia(const Field& field, int dimension);

// The `prescribed` map of a body.
PrescribedMotionConfig read_prescribed(const Field& field, int dimension);

DofMask default_dofs(int dimension);
DofMask read_dofs(const Field& field, int dimension);

}  // namespace floatsph
