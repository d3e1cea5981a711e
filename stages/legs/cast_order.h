// The order the legs stage builds a cast in: an actor after every actor it avoids.
#pragma once

#include <vector>

#include "pipeline/scene_model.h"

namespace sp {

// Actor indices by level: level 0 avoids nobody, level n avoids only actors of lower levels
// (at least one of level n - 1). Actors of one level are independent of each other. Within a
// level, scene order. The parser refuses an `avoid` that goes round in a circle; any actor
// still left (a scene not from the parser) comes last, in scene order.
std::vector<std::vector<size_t>> castLevels(const Scene& scene);

}  // namespace sp
