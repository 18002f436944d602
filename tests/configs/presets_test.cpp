// The modern and paper presets, and explicit keys over them.
#include <cmath>

#include "configs/scene_loader.h"
#include "configs/scheme_presets.h"
#include "scene_test_support.h"

namespace floatsph::test {
namespace {

TEST(Presets, ModernDefaults) {
  const SceneConfig s = load_scene_from_string(kMinimal2d, {"scheme.preset=modern"});
  const SchemeConfig& c = s.scheme;
  EXPECT_EQ(c.preset, Preset::Modern);
  EXPECT_EQ(c.kernel, KernelType::WendlandC2);
  EXPECT_DOUBLE_EQ(c.h_over_dp, 1.5);
  EXPECT_EQ(c.viscosity, ViscosityType::Artificial);
  EXPECT_DOUBLE_EQ(c.alpha, 0.01);
  EXPECT_DOUBLE_EQ(c.boundary_viscosity_factor, 0.0);  // free-slip solids
  EXPECT_DOUBLE_EQ(c.nu, 1e-6);
  EXPECT_DOUBLE_EQ(c.sps_cs, 0.12);
  EXPECT_DOUBLE_EQ(c.sps_ci, 0.0066);
  EXPECT_EQ(c.diffusion, DiffusionType::Fourtakas);
  EXPECT_DOUBLE_EQ(c.delta, 0.1);
  EXPECT_EQ(c.boundary, BoundaryType::Adami);
  EXPECT_EQ(c.integrator, IntegratorType::Symplectic);
  EXPECT_DOUBLE_EQ(c.cfl, 0.2);
  EXPECT_FALSE(c.xsph);
  EXPECT_EQ(c.shepard_every, 0);
  EXPECT_FALSE(c.tensile_correction);
  EXPECT_FALSE(c.shifting);
  EXPECT_EQ(s.coupling.interval_steps, 1);
  EXPECT_EQ(s.coupling.force, WrenchMethod::Pairwise);
  EXPECT_EQ(s.coupling.body_substeps, 1);
}

TEST(Presets, ModernIsTheDefault) {
  const SceneConfig a = load_scene_from_string(kMinimal2d);
  EXPECT_EQ(a.scheme.preset, Preset::Modern);
  EXPECT_EQ(a.scheme.kernel, KernelType::WendlandC2);
}

TEST(Presets, PaperDefaults2d) {
  const SceneConfig s = load_scene_from_string(kMinimal2d, {"scheme.preset=paper"});
  const SchemeConfig& c = s.scheme;
  EXPECT_EQ(c.preset, Preset::Paper);
  EXPECT_EQ(c.kernel, KernelType::CubicSpline);
  EXPECT_DOUBLE_EQ(c.h_over_dp, 0.92 * std::sqrt(2.0));
  EXPECT_EQ(c.viscosity, ViscosityType::Artificial);
  EXPECT_DOUBLE_EQ(c.alpha, 0.1);
  EXPECT_DOUBLE_EQ(c.boundary_viscosity_factor, 1.0);
  EXPECT_EQ(c.diffusion, DiffusionType::None);
  EXPECT_EQ(c.boundary, BoundaryType::Dbc);
  EXPECT_EQ(c.integrator, IntegratorType::PredictorCorrector);
  EXPECT_DOUBLE_EQ(c.cfl, 0.2);
  EXPECT_TRUE(c.xsph);
  EXPECT_DOUBLE_EQ(c.xsph_epsilon, 0.5);
  EXPECT_EQ(c.shepard_every, 30);
  EXPECT_TRUE(c.tensile_correction);
  EXPECT_DOUBLE_EQ(c.tensile_epsilon, 0.2);
  EXPECT_EQ(s.coupling.added_mass, AddedMassModel::Auto);
  EXPECT_DOUBLE_EQ(s.coupling.added_mass_coefficient, 1.0);
  EXPECT_EQ(s.coupling.interval_steps, 10);
  EXPECT_EQ(s.coupling.force, WrenchMethod::PressureIntegration);
  EXPECT_EQ(s.domain.tank.layers, 3);  // ceil(2 * 1.301)
}

TEST(Presets, PaperCoefhIn3d) {
  EXPECT_DOUBLE_EQ(scheme_preset(Preset::Paper, 3).h_over_dp, 1.3);
}

TEST(Presets, ExplicitKeysOverridePreset) {
  const SceneConfig s = load_scene_from_string(R"(dimension: 2
time: {end: 1}
fluid:
  dp: 0.02
  blocks:
    - box: {min: [0, 0], max: [1, 1]}
domain:
  tank: {min: [0, 0], max: [4, 3]}
scheme:
  preset: paper
  kernel: wendland_c2
  viscosity: {model: laminar_sps, nu: 8e-7}
  shepard_every: 0
  xsph: false
  boundary: adami
coupling: {interval_steps: 1}
)");
  const SchemeConfig& c = s.scheme;
  EXPECT_EQ(c.preset, Preset::Paper);
  EXPECT_EQ(c.kernel, KernelType::WendlandC2);
  EXPECT_EQ(c.viscosity, ViscosityType::LaminarSps);
  EXPECT_DOUBLE_EQ(c.nu, 8e-7);
  EXPECT_DOUBLE_EQ(c.alpha, 0.1);  // still the preset's
  EXPECT_EQ(c.shepard_every, 0);
  EXPECT_FALSE(c.xsph);
  EXPECT_EQ(c.boundary, BoundaryType::Adami);
  EXPECT_EQ(c.integrator, IntegratorType::PredictorCorrector);  // preset
  EXPECT_TRUE(c.tensile_correction);                            // preset
  EXPECT_EQ(s.coupling.interval_steps, 1);
  EXPECT_EQ(s.coupling.force, WrenchMethod::PressureIntegration);  // preset
}

TEST(Presets, PresetOrderInMapDoesNotMatter) {
  // The preset is applied first even when written after other keys.
  const SceneConfig s = load_scene_from_string(kMinimal2d, {"scheme={cfl: 0.1, preset: paper}"});
  EXPECT_DOUBLE_EQ(s.scheme.cfl, 0.1);
  EXPECT_EQ(s.scheme.kernel, KernelType::CubicSpline);
}

TEST(Presets, CoefhResolvesToHOverDp) {
  const SceneConfig s2 = load_scene_from_string(kMinimal2d, {"scheme.coefh=0.92"});
  EXPECT_DOUBLE_EQ(s2.scheme.h_over_dp, 0.92 * std::sqrt(2.0));
  EXPECT_NEAR(smoothing_length(s2), 0.92 * std::sqrt(2.0) * 0.02, 1e-15);
  const SceneConfig p =
      load_scene_from_string(kMinimal2d, {"scheme.preset=paper", "scheme.coefh=0.84"});
  EXPECT_DOUBLE_EQ(p.scheme.h_over_dp, 0.84 * std::sqrt(2.0));
}

TEST(Presets, CoefhAndHOverDpTogetherIsAnError) {
  const ConfigError e = load_error(kMinimal2d, {"scheme.coefh=0.92", "scheme.h_over_dp=1.3"});
  EXPECT_CONTAINS(e.what(), "give 'h_over_dp' or 'coefh', not both");
}

TEST(Presets, ShellPlacementFollowsPreset) {
  const std::vector<std::string> bodies{
      "bodies=[{shape: {type: circle, radius: 0.1}, position: [2, 1], density: 500}]"};
  const SceneConfig modern = load_scene_from_string(kMinimal2d, bodies);
  EXPECT_EQ(modern.bodies[0].shell.placement, ShellLayout::Surface);
  auto with_paper = bodies;
  with_paper.push_back("scheme.preset=paper");
  const SceneConfig paper = load_scene_from_string(kMinimal2d, with_paper);
  EXPECT_EQ(paper.bodies[0].shell.placement, ShellLayout::Lattice);
}

TEST(Presets, ShiftingAsSwitchOrMap) {
  const SceneConfig on = load_scene_from_string(kMinimal2d, {"scheme.shifting=true"});
  EXPECT_TRUE(on.scheme.shifting);
  EXPECT_DOUBLE_EQ(on.scheme.shifting_settings.coefficient, 2.0);
  const SceneConfig map = load_scene_from_string(
      std::string(kMinimal2d) + "scheme: {shifting: {coefficient: 1.5, surface_threshold: 1.2}}\n");
  EXPECT_TRUE(map.scheme.shifting);  // a map without `enabled` turns it on
  EXPECT_DOUBLE_EQ(map.scheme.shifting_settings.coefficient, 1.5);
  EXPECT_DOUBLE_EQ(map.scheme.shifting_settings.surface_threshold, 1.2);
}

}  // namespace
}  // namespace floatsph::test
