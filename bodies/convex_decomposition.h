// Splits a simple polygon (x-z plane, counter-clockwise) into convex pieces,
// used to build Bullet collision hulls for concave bodies.
#pragma once

#include <array>
#include <vector>

#include "bodies/polygon_2d.h"

namespace floatsph {

// Ear-clipping triangulation; triangles as counter-clockwise vertex indices.
// Collinear vertices are skipped.
std::vector<std::array<std::size_t, 3>> triangulate_polygon(const Polygon2& poly);

// Convex counter-clockwise pieces whose union is poly: the polygon itself
// when it is convex, else the ear-clipping triangles merged pairwise across
// shared diagonals while the union stays convex (Hertel & Mehlhorn 1983).
std::vector<Polygon2> convex_decomposition(const Polygon2& poly);

}  // namespace floatsph
