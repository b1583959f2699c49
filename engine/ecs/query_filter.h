#pragma once
// Filters for World::each: visit only the entities whose component T was changed, or added, after
// a given tick. The entity must have T, whether or not T is among the components the query fetches.
#include "ecs/component_type.h"
#include "ecs/entity.h"

namespace specula::ecs {

// Passes entities whose T has changed tick > since. An insert stamps changed too, so a newly
// added T also passes.
template <class T>
struct Changed {
  using Component = ComponentOf<T>;
  Tick since = 0;
};

// Passes entities whose T has added tick > since (inserted onto the entity after `since`).
template <class T>
struct Added {
  using Component = ComponentOf<T>;
  Tick since = 0;
};

}  // namespace specula::ecs
