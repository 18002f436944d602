// A scene's body entry turned into what the body engine and the shell
// builder take: the body's description (shape, mass, pose, motion, degrees
// of freedom, contact) and its shell placement.
#pragma once

#include "bodies/body_description.h"
#include "configs/scene_config.h"
#include "coupling/body_shell.h"

namespace floatsph {

// Throws ConfigError (key bodies.NAME) where the body cannot be described.
BodyDescription body_description_from(const SceneConfig& scene, const BodyConfig& body);

// Where body's shell particles go, for fluid spacing dp and smoothing length h.
ShellPlacement shell_placement_from(const SceneConfig& scene, const BodyConfig& body, Real dp,
                                    Real h);

}  // namespace floatsph
