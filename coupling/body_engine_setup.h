// The body engine of a scene: the engine the scene chooses, with its gravity
// and (collisions on) the tank's walls, and the bodies added to it.
#pragma once

#include <memory>

#include "bodies/body_engine.h"
#include "configs/scene_config.h"

namespace floatsph {

std::unique_ptr<BodyEngine> make_body_engine(const SceneConfig& scene);

// Adds the body described by d (the scene's entry `body`); returns its
// index in the engine. Throws ConfigError (key bodies.NAME) if refused.
int add_body_to_engine(const SceneConfig& scene, const BodyConfig& body, const BodyDescription& d,
                       BodyEngine& engine);

}  // namespace floatsph
