// Reading an axis-aligned box {min, max} and polygons, shared by fluid
// blocks and the tank. Internal to configs/.
#pragma once

#include <vector>

#include "configs/yaml_reader.h"

namespace floatsph {

// Reads `min` and `max` of `m` (both required) and checks max > min in every
// coordinate the dimension uses.
void read_box(const MapReader& m, int dimension, Vec3& min, Vec3& max);
// The check of read_box on points already read: max > min, else fails at max.
void check_box(const Field& min_field, const Field& max_field, const Vec3& min, const Vec3& max,
               int dimension);

// A polygon in 2D: at least 3 points and a non-zero area. Accepts a list of
// points or a map {points: [...]}.
std::vector<Vec3> read_polygon(const Field& field);

}  // namespace floatsph
