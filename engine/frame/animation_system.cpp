#include "frame/animation_system.h"

#include <cassert>
#include <cmath>
#include <utility>
#include <vector>

#include "scene/transform.h"

namespace specula::frame {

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
  // Read first and write only what moves: a Transform stamped changed makes on_change probes
  // re-render (frame/probe_schedule.h), so a finished or paused track must not stamp it.
  std::vector<std::pair<ecs::Entity, AnimationSample>> moved;
  std::size_t animated = 0;
  world.each<const scene::Animation, const scene::Transform>(
      [&](ecs::Entity e, const scene::Animation& animation, const scene::Transform& transform) {
        if (animation.keyframes.empty()) return;
        ++animated;
        const AnimationSample s = sample_animation(animation, time_seconds);
        if (s.translation != transform.translation || s.rotation != transform.rotation) moved.emplace_back(e, s);
      });
  for (const auto& [e, s] : moved) {
    scene::Transform& transform = world.get_mut<scene::Transform>(e);
    transform.translation = s.translation;
    transform.rotation = s.rotation;
  }
  return animated;
}

}  // namespace specula::frame
