#include <gtest/gtest.h>
#include <cstdio>
#include "sph/lattice.h"
#include "sph/kernels.h"
#include "tests/sph/sph_test_util.h"
namespace floatsph {
TEST(Explore, Hydro) {
  const Real H = 0.3, c0 = 20.0, g = 9.81, dp=0.01;
  ParticleSet<2> base = test::fluid_block<2>(Vec<2>(0.0, 0.0), Vec<2>(0.4, H), dp);
  TaitEquationOfState eos; eos.c0 = c0;
  set_hydrostatic_density(base, eos, Vec<2>(0.0, -g), dp);
  SchemeOptions<2> opt; opt.viscosity = ViscosityType::None; opt.diffusion = DiffusionType::Molteni; opt.c0 = c0; opt.h=0.015; opt.dp=dp;
  opt.gravity = Vec<2>(0.0, -g);
  ParticleSet<2> pm = base, pf = base;
  auto dm = test::evaluate(opt, pm);
  opt.diffusion = DiffusionType::Fourtakas;
  auto df = test::evaluate(opt, pf);
  WendlandC2<2> W(opt.h); NeighborGrid<2> grid(2*opt.h); grid.build(base.position);
  const Real k = eos.rho0*g/eos.B(), C = 2*opt.delta*opt.h*c0, eta2 = 0.01*opt.h*opt.h;
  double sv_code=0, sv_pub=0, sabs=0;
  for (std::size_t a = 0; a < base.size(); ++a) {
    Real code=0, pub=0;
    grid.for_each_neighbor(a, base.position, [&](int b, const Vec<2>& r, Real r2){
      const Real F = W.grad_factor(std::sqrt(r2)); const Real zab = r[1];
      const Real Kv = C*r2*F/(r2+eta2)*base.mass[b]/base.density[b];
      const Real h_code = eos.rho0*(std::pow(1 - k*zab, 1/7.) - 1);
      const Real h_pub = -eos.rho0*(std::pow(1 + k*zab, 1/7.) - 1);
      code += (base.density[a]-base.density[b]-h_code)*Kv;
      pub += (base.density[a]-base.density[b]-h_pub)*Kv;
    });
    const Real V = base.mass[a]/base.density[a];
    sv_code += V*df.density_rate[a]; sv_pub += V*pub; sabs += V*std::abs(df.density_rate[a]);
    const auto& x = base.position[a];
    int i = std::lround(x[0]/dp - 0.5), j = std::lround(x[1]/dp-0.5);
    if (i == 20 ) printf("i %2d j %2d M %10.4g F %10.4g code-ref %10.4g published %10.4g\n", i, j, dm.density_rate[a], df.density_rate[a], code, pub);
  }
  printf("sum V rate: code %g pub %g (abs %g)\n", sv_code, sv_pub, sabs);
}
}
