#include "render/animation_system.h"

#include <cassert>
#include <cmath>

#include "scene/transform.h"

namespace specula::render {

AnimationSample sample_animation(const scene::Animation& animation, float time_seconds) {
  const auto& keys = animation.keyframes;
  assert(!keys.empty());
  const float first = keys.front().time_seconds, last = keys.back().time_seconds;
  float t = time_seconds;
  if (animation.loop && last > first) t = first + std::fmod(std::fmod(t - first, last - first) + (last - first), last - first);
  if (t <= first) return {keys.front().translation, keys.front().rotation};
  if (t >= last) return {keys.back().translation, keys.back().rotation};
  std::size_t i = 1;
  while (keys[i].time_seconds < t) ++i;
  const scene::Keyframe& a = keys[i - 1];
  const scene::Keyframe& b = keys[i];
  const float u = (t - a.time_seconds) / (b.time_seconds - a.time_seconds);
  return {glm::mix(a.translation, b.translation, u),
          glm::slerp(glm::normalize(a.rotation), glm::normalize(b.rotation), u)};
}

std::size_t apply_animation(ecs::World& world, float time_seconds) {
  std::size_t animated = 0;
  world.each<const scene::Animation, scene::Transform>([&](const scene::Animation& animation, scene::Transform& transform) {
    if (animation.keyframes.empty()) return;
    const AnimationSample s = sample_animation(animation, time_seconds);
    transform.translation = s.translation;
    transform.rotation = s.rotation;
    ++animated;
  });
  return animated;
}

}  // namespace specula::render
