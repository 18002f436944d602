// Just enough body and polygon geometry for checking and completing a scene
// (areas for the mass, centroids, world bounds). The solver's own geometry
// lives in bodies/ and sph/.
#pragma once

#include <vector>

#include "configs/scene_config.h"

namespace floatsph {

// Polygons in the x-z plane (y ignored), positive area when counter-clockwise
// in the x-z view (x right, z up).
Real polygon_signed_area(const std::vector<Vec3>& points);
Vec3 polygon_centroid(const std::vector<Vec3>& points);
bool point_in_polygon(const Vec3& p, const std::vector<Vec3>& points);

// The wedge's corners: keel (0, 0), then (b/2, h), (-b/2, h), h = (b/2) tan(deadrise).
std::vector<Vec3> wedge_points(Real breadth, Real deadrise_deg);

// Area per metre (2D shapes) or volume (3D shapes).
Real shape_measure(const ShapeConfig& shape, int dimension);
// The centroid in shape coordinates.
Vec3 shape_centroid(const ShapeConfig& shape);

// Rotation for a 2D angle, counter-clockwise in the x-z view (about -y).
Quat orientation_from_angle_deg(Real angle_deg);

// A box holding the body at its start pose (world). In 2D y stays 0.
void body_world_bounds(const BodyConfig& body, int dimension, Vec3& lo, Vec3& hi);
// The largest distance from the centre of mass to the body's surface.
Real body_reach(const BodyConfig& body);

}  // namespace floatsph
