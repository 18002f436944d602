// Structure-of-arrays particle storage shared by fluid, walls and body shells.
#pragma once

#include <cstdint>
#include <numeric>
#include <vector>

#include "sph/real.h"

namespace floatsph {

enum class ParticleKind : std::uint8_t { Fluid = 0, Wall = 1, Body = 2 };

inline bool is_boundary(ParticleKind k) { return k != ParticleKind::Fluid; }

// One array per field. The order of particles changes when the set is
// re-sorted by cell for cache locality; `id` keeps each particle's original
// index so that body shells and outputs can find their particles again.
template <int Dim>
struct ParticleSet {
  std::vector<Vec<Dim>> position;
  std::vector<Vec<Dim>> velocity;
  std::vector<Real> density;
  std::vector<Real> pressure;
  std::vector<Real> mass;
  std::vector<ParticleKind> kind;
  std::vector<int> body;  // body index for shell particles, -1 otherwise
  std::vector<int> id;    // original index, stable across re-sorting

  // Filled by boundary treatments / coupling for moving boundaries.
  std::vector<Vec<Dim>> boundary_acceleration;  // a_w (Adami); zero for fixed walls
  std::vector<Vec<Dim>> boundary_normal;        // outward normal of the solid (unit or 0)

  // Inverse of `id`: index_of_id[id[i]] == i.
  std::vector<int> index_of_id;

  std::size_t size() const { return position.size(); }

  void add(const Vec<Dim>& x, const Vec<Dim>& v, Real rho, Real m, ParticleKind k, int body_id = -1,
           const Vec<Dim>& normal = Vec<Dim>::Zero()) {
    id.push_back(static_cast<int>(position.size()));
    index_of_id.push_back(static_cast<int>(position.size()));
    position.push_back(x);
    velocity.push_back(v);
    density.push_back(rho);
    pressure.push_back(0.0);
    mass.push_back(m);
    kind.push_back(k);
    body.push_back(body_id);
    boundary_acceleration.push_back(Vec<Dim>::Zero());
    boundary_normal.push_back(normal);
  }

  std::size_t count(ParticleKind k) const {
    std::size_t n = 0;
    for (auto q : kind) n += (q == k);
    return n;
  }

  // Reorder every field so that new[i] = old[order[i]].
  void permute(const std::vector<int>& order) {
    permute_field(position, order);
    permute_field(velocity, order);
    permute_field(density, order);
    permute_field(pressure, order);
    permute_field(mass, order);
    permute_field(kind, order);
    permute_field(body, order);
    permute_field(id, order);
    permute_field(boundary_acceleration, order);
    permute_field(boundary_normal, order);
    for (std::size_t i = 0; i < id.size(); ++i) index_of_id[id[i]] = static_cast<int>(i);
  }

  template <class T>
  static void permute_field(std::vector<T>& field, const std::vector<int>& order) {
    std::vector<T> out(field.size());
    for (std::size_t i = 0; i < order.size(); ++i) out[i] = field[order[i]];
    field.swap(out);
  }
};

}  // namespace floatsph
