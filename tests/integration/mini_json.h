// The strict mini JSON parser of the configs tests, shared here.
#pragma once

#include "tests/configs/mini_json.h"

namespace floatsph::integration {
using namespace floatsph::test;
}  // namespace floatsph::integration
