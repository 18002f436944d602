#include "coupling/body_coupling_factory.h"

#include "configs/config_error.h"

namespace floatsph {

template <int Dim>
std::unique_ptr<BodyCoupling<Dim>> make_body_coupling(const SceneConfig& scene, FluidSetup<Dim>&) {
  if (scene.bodies.empty()) return nullptr;
  throw ConfigError(scene.source_file, 0, "bodies", "bodies are not supported yet");
}

template std::unique_ptr<BodyCoupling<2>> make_body_coupling<2>(const SceneConfig&, FluidSetup<2>&);
template std::unique_ptr<BodyCoupling<3>> make_body_coupling<3>(const SceneConfig&, FluidSetup<3>&);

}  // namespace floatsph
