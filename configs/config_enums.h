// The closed choices of a scene (kernel, viscosity model, body motion, ...)
// and the YAML spelling of each value.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace floatsph {

enum class Preset { Modern, Paper };
enum class KernelKind { WendlandC2, CubicSpline };
enum class ViscosityModel { Artificial, Laminar, LaminarSps, None };
enum class DensityDiffusionModel { Fourtakas, Molteni, None };
enum class BoundaryKind { Dbc, Adami };
enum class IntegratorKind { Symplectic, PredictorCorrector };
enum class FluidBlockKind { Box, Polygon };
enum class ProbeType { Pressure, Elevation, Front, KineticEnergy, Mass };
enum class ShapeType { Box, Circle, Wedge, Polygon, Sphere, Cylinder };
enum class MotionChoice { Fixed, Prescribed, Free };
enum class PrescribedType { Constant, Sinusoid, Table };
enum class ShellPlacementKind { Lattice, Surface };
enum class MooringLawChoice { Study, Bilinear, Linear };
enum class JointType { Hinge };
enum class ForceMethod { Pairwise, PressureIntegration };
enum class BodyEngineKind { Bullet, Analytic };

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
FLOATSPH_ENUM_NAMES(KernelKind, std::pair{KernelKind::WendlandC2, EnumText("wendland_c2")},
                    std::pair{KernelKind::CubicSpline, EnumText("cubic_spline")})
FLOATSPH_ENUM_NAMES(ViscosityModel, std::pair{ViscosityModel::Artificial, EnumText("artificial")},
                    std::pair{ViscosityModel::Laminar, EnumText("laminar")},
                    std::pair{ViscosityModel::LaminarSps, EnumText("laminar_sps")},
                    std::pair{ViscosityModel::None, EnumText("none")})
FLOATSPH_ENUM_NAMES(DensityDiffusionModel,
                    std::pair{DensityDiffusionModel::Fourtakas, EnumText("fourtakas")},
                    std::pair{DensityDiffusionModel::Molteni, EnumText("molteni")},
                    std::pair{DensityDiffusionModel::None, EnumText("none")})
FLOATSPH_ENUM_NAMES(BoundaryKind, std::pair{BoundaryKind::Dbc, EnumText("dbc")},
                    std::pair{BoundaryKind::Adami, EnumText("adami")})
FLOATSPH_ENUM_NAMES(IntegratorKind, std::pair{IntegratorKind::Symplectic, EnumText("symplectic")},
                    std::pair{IntegratorKind::PredictorCorrector, EnumText("predictor_corrector")})
FLOATSPH_ENUM_NAMES(FluidBlockKind, std::pair{FluidBlockKind::Box, EnumText("box")},
                    std::pair{FluidBlockKind::Polygon, EnumText("polygon")})
FLOATSPH_ENUM_NAMES(ProbeType, std::pair{ProbeType::Pressure, EnumText("pressure")},
                    std::pair{ProbeType::Elevation, EnumText("elevation")},
                    std::pair{ProbeType::Front, EnumText("front")},
                    std::pair{ProbeType::KineticEnergy, EnumText("kinetic_energy")},
                    std::pair{ProbeType::Mass, EnumText("mass")})
FLOATSPH_ENUM_NAMES(ShapeType, std::pair{ShapeType::Box, EnumText("box")},
                    std::pair{ShapeType::Circle, EnumText("circle")},
                    std::pair{ShapeType::Wedge, EnumText("wedge")},
                    std::pair{ShapeType::Polygon, EnumText("polygon")},
                    std::pair{ShapeType::Sphere, EnumText("sphere")},
                    std::pair{ShapeType::Cylinder, EnumText("cylinder")})
FLOATSPH_ENUM_NAMES(MotionChoice, std::pair{MotionChoice::Fixed, EnumText("fixed")},
                    std::pair{MotionChoice::Prescribed, EnumText("prescribed")},
                    std::pair{MotionChoice::Free, EnumText("free")})
FLOATSPH_ENUM_NAMES(PrescribedType, std::pair{PrescribedType::Constant, EnumText("constant")},
                    std::pair{PrescribedType::Sinusoid, EnumText("sinusoid")},
                    std::pair{PrescribedType::Table, EnumText("table")})
FLOATSPH_ENUM_NAMES(ShellPlacementKind, std::pair{ShellPlacementKind::Lattice, EnumText("lattice")},
                    std::pair{ShellPlacementKind::Surface, EnumText("surface")})
FLOATSPH_ENUM_NAMES(MooringLawChoice, std::pair{MooringLawChoice::Study, EnumText("study")},
                    std::pair{MooringLawChoice::Bilinear, EnumText("bilinear")},
                    std::pair{MooringLawChoice::Linear, EnumText("linear")})
FLOATSPH_ENUM_NAMES(JointType, std::pair{JointType::Hinge, EnumText("hinge")})
FLOATSPH_ENUM_NAMES(ForceMethod, std::pair{ForceMethod::Pairwise, EnumText("pairwise")},
                    std::pair{ForceMethod::PressureIntegration, EnumText("pressure_integration")})
FLOATSPH_ENUM_NAMES(BodyEngineKind, std::pair{BodyEngineKind::Bullet, EnumText("bullet")},
                    std::pair{BodyEngineKind::Analytic, EnumText("analytic")})

#undef FLOATSPH_ENUM_NAMES

// The YAML spelling of a value, e.g. enum_name(KernelKind::WendlandC2) == "wendland_c2".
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
