// The closed choices of a scene (kernel, viscosity model, body motion, ...)
// and the YAML spelling of each value.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "bodies/body_description.h"
#include "bodies/mooring_law.h"
#include "bodies/prescribed_motion.h"
#include "sph/kernel_dispatch.h"
#include "sph/outflow.h"
#include "sph/probe_kind.h"
#include "sph/scheme_options.h"
#include "sph/viscosity_dispatch.h"
#include "waves/wavemaker_theory.h"

namespace floatsph {

// One enum per concept: those the solver or the body side act on are defined
// there (sph/, bodies/) and only spelled here.
enum class Preset { Modern, Paper };
enum class FluidBlockKind { Box, Polygon };
enum class ShapeType { Box, Circle, Wedge, Polygon, Sphere, Cylinder };
enum class JointType { Hinge };
enum class BodyEngineKind { Bullet, Analytic };
// Coupling choices (coupling/ acts on them; defined here, below coupling/).
enum class WrenchMethod { Pairwise, PressureIntegration };  // coupling.force
enum class AddedMassModel { None, Displaced, Auto };        // coupling.added_mass.model
enum class ShellLayout { Lattice, Surface };                // bodies[i].shell.placement
enum class WaveAbsorption { None, Active };                 // waves.absorption

// EnumNames<E>::entries lists every value of E with its YAML spelling.
template <class E>
struct EnumNames;

#define FLOATSPH_ENUM_NAMES(E, ...)                   \
  template <>                                         \
  struct EnumNames<E> {                               \
    static constexpr std::array entries{__VA_ARGS__}; \
  };

using EnumText = std::string_view;

FLOATSPH_ENUM_NAMES(Preset, std::pair{Preset::Modern, EnumText("modern")},
                    std::pair{Preset::Paper, EnumText("paper")})
// Kernels and viscosity models are spelled by their own lists
// (sph/kernel_list.def, sph/viscosity_list.def): a new one needs no line here.
template <>
struct EnumNames<KernelType> {
  static constexpr const auto& entries = kernel_names;
};
template <>
struct EnumNames<ViscosityType> {
  static constexpr const auto& entries = viscosity_names;
};
FLOATSPH_ENUM_NAMES(DiffusionType, std::pair{DiffusionType::Fourtakas, EnumText("fourtakas")},
                    std::pair{DiffusionType::Molteni, EnumText("molteni")},
                    std::pair{DiffusionType::None, EnumText("none")})
FLOATSPH_ENUM_NAMES(BoundaryType, std::pair{BoundaryType::Dbc, EnumText("dbc")},
                    std::pair{BoundaryType::Adami, EnumText("adami")})
FLOATSPH_ENUM_NAMES(IntegratorType, std::pair{IntegratorType::Symplectic, EnumText("symplectic")},
                    std::pair{IntegratorType::PredictorCorrector, EnumText("predictor_corrector")})
FLOATSPH_ENUM_NAMES(Precision, std::pair{Precision::Double, EnumText("double")},
                    std::pair{Precision::Single, EnumText("single")})
FLOATSPH_ENUM_NAMES(FluidBlockKind, std::pair{FluidBlockKind::Box, EnumText("box")},
                    std::pair{FluidBlockKind::Polygon, EnumText("polygon")})
FLOATSPH_ENUM_NAMES(ProbeKind, std::pair{ProbeKind::Pressure, EnumText("pressure")},
                    std::pair{ProbeKind::Elevation, EnumText("elevation")},
                    std::pair{ProbeKind::Front, EnumText("front")},
                    std::pair{ProbeKind::KineticEnergy, EnumText("kinetic_energy")},
                    std::pair{ProbeKind::Mass, EnumText("mass")})
FLOATSPH_ENUM_NAMES(ShapeType, std::pair{ShapeType::Box, EnumText("box")},
                    std::pair{ShapeType::Circle, EnumText("circle")},
                    std::pair{ShapeType::Wedge, EnumText("wedge")},
                    std::pair{ShapeType::Polygon, EnumText("polygon")},
                    std::pair{ShapeType::Sphere, EnumText("sphere")},
                    std::pair{ShapeType::Cylinder, EnumText("cylinder")})
FLOATSPH_ENUM_NAMES(MotionKind, std::pair{MotionKind::Fixed, EnumText("fixed")},
                    std::pair{MotionKind::Prescribed, EnumText("prescribed")},
                    std::pair{MotionKind::Free, EnumText("free")})
FLOATSPH_ENUM_NAMES(PrescribedKind,
                    std::pair{PrescribedKind::ConstantVelocity, EnumText("constant")},
                    std::pair{PrescribedKind::Sinusoid, EnumText("sinusoid")},
                    std::pair{PrescribedKind::VelocityTable, EnumText("table")})
FLOATSPH_ENUM_NAMES(ShellLayout, std::pair{ShellLayout::Lattice, EnumText("lattice")},
                    std::pair{ShellLayout::Surface, EnumText("surface")})
FLOATSPH_ENUM_NAMES(MooringLaw, std::pair{MooringLaw::Study, EnumText("study")},
                    std::pair{MooringLaw::Bilinear, EnumText("bilinear")},
                    std::pair{MooringLaw::Linear, EnumText("linear")},
                    std::pair{MooringLaw::Lumped, EnumText("lumped")})
FLOATSPH_ENUM_NAMES(LineStart, std::pair{LineStart::Catenary, EnumText("catenary")},
                    std::pair{LineStart::Straight, EnumText("straight")})
FLOATSPH_ENUM_NAMES(JointType, std::pair{JointType::Hinge, EnumText("hinge")})
FLOATSPH_ENUM_NAMES(WrenchMethod, std::pair{WrenchMethod::Pairwise, EnumText("pairwise")},
                    std::pair{WrenchMethod::PressureIntegration, EnumText("pressure_integration")})
FLOATSPH_ENUM_NAMES(AddedMassModel, std::pair{AddedMassModel::None, EnumText("none")},
                    std::pair{AddedMassModel::Displaced, EnumText("displaced")},
                    std::pair{AddedMassModel::Auto, EnumText("auto")})
FLOATSPH_ENUM_NAMES(OutflowMode, std::pair{OutflowMode::Remove, EnumText("remove")},
                    std::pair{OutflowMode::Fail, EnumText("fail")})
FLOATSPH_ENUM_NAMES(PaddleKind, std::pair{PaddleKind::Piston, EnumText("piston")},
                    std::pair{PaddleKind::Flap, EnumText("flap")})
FLOATSPH_ENUM_NAMES(WaveAbsorption, std::pair{WaveAbsorption::None, EnumText("none")},
                    std::pair{WaveAbsorption::Active, EnumText("active")})
FLOATSPH_ENUM_NAMES(BodyEngineKind, std::pair{BodyEngineKind::Bullet, EnumText("bullet")},
                    std::pair{BodyEngineKind::Analytic, EnumText("analytic")})

#undef FLOATSPH_ENUM_NAMES

// The YAML spelling of a value, e.g. enum_name(KernelType::WendlandC2) == "wendland_c2".
template <class E>
std::string_view enum_name(E value) {
  for (const auto& [v, name] : EnumNames<E>::entries) {
    if (v == value) return name;
  }
  return "?";
}

// The value spelled `text`, or nothing.
template <class E>
std::optional<E> enum_from_name(std::string_view text) {
  for (const auto& [v, name] : EnumNames<E>::entries) {
    if (name == text) return v;
  }
  return std::nullopt;
}

// Every spelling of E, in declaration order.
template <class E>
std::vector<std::string> enum_names() {
  std::vector<std::string> out;
  for (const auto& entry : EnumNames<E>::entries) out.emplace_back(entry.second);
  return out;
}

}  // namespace floatsph
