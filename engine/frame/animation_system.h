#pragma once
// Keyframed animation (scene/animation.h): sample a track at a time and write the result into
// the entity's Transform, before extract reads the world.
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "ecs/world.h"
#include "scene/animation.h"

namespace specula::frame {

struct AnimationSample {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
};

// Linear in translation, slerp (shortest arc) in rotation. Before the first key: the first key;
// after the last: the last key, or the time wrapped into [first, last] when the track loops.
// Precondition: at least one keyframe.
AnimationSample sample_animation(const scene::Animation& animation, float time_seconds);

// Writes every animated entity's sampled translation and rotation into its Transform; scale and
// parent stay. Only Transforms whose value changes are stamped changed. Returns how many
// entities have an animation.
std::size_t apply_animation(ecs::World& world, float time_seconds);

}  // namespace specula::frame
