// Helpers shared by the body-engine tests.
#pragma once

#include <memory>

#include "bodies/analytic_engine.h"
#include "bodies/bullet_engine.h"

namespace floatsph::test {

enum class EngineKind { Analytic, Bullet };

inline std::unique_ptr<BodyEngine> make_engine(EngineKind kind, EngineOptions options = {}) {
  if (kind == EngineKind::Analytic) return std::make_unique<AnalyticEngine>(options);
  return std::make_unique<BulletEngine>(options);
}

inline const char* engine_name(EngineKind kind) {
  return kind == EngineKind::Analytic ? "Analytic" : "Bullet";
}

}  // namespace floatsph::test
