// The packet kernel behind shade_surface_packet (packet_shading.h), between packet_kernel_begin.h
// and packet_kernel_end.h: every lane performs shade_surface's operations in its order
// (lambert.cpp, frame/shading_model.h), the scalar code's branches turned into selects.
//
// No include guard: one inclusion per translation unit, by packet_kernels_*.cpp.
namespace specula::raytrace::packet_kernel::SPECULA_PACKET_KERNEL_NAMESPACE {
namespace {

// The light-independent part of brdf_response for kWidth points.
struct BrdfLanes {
  V3 n, v;
  Lanes n_dot_v, alpha2, one_minus_alpha2, n_dot_v_term;  // n_dot_v_term: sqrt(n.v^2 (1 - alpha^2) + alpha^2)
  V3 c_diff, f0;
};

[[gnu::always_inline]] inline BrdfLanes brdf_lanes(const V3& n, const V3& v, const V3& base, Lanes metallic, Lanes roughness_in) {
  BrdfLanes b;
  b.n = n;
  b.v = v;
  b.n_dot_v = max_of(dot(n, v), splat(frame::kMinCosine));
  const Lanes roughness = max_of(roughness_in, splat(frame::kMinRoughness));
  const Lanes alpha = roughness * roughness;
  b.alpha2 = alpha * alpha;
  b.one_minus_alpha2 = splat(1.0f) - b.alpha2;
  b.n_dot_v_term = sqrt_lanes(b.n_dot_v * b.n_dot_v * b.one_minus_alpha2 + b.alpha2);
  b.c_diff = base * (splat(1.0f) - metallic);
  // glm::mix(x, y, a) = x * (1 - a) + y * a
  b.f0 = splat3(glm::vec3(frame::kDielectricF0)) * (splat(1.0f) - metallic) + base * metallic;
  return b;
}

// frame::brdf_response for unit l with n_dot_l = dot(n, l); lanes with n_dot_l <= 0 (or NaN) are
// the caller's to zero.
[[gnu::always_inline]] inline V3 brdf_response(const BrdfLanes& b, const V3& l, Lanes n_dot_l) {
  const V3 half = l + b.v;
  const V3 h = half * (splat(1.0f) / sqrt_lanes(dot(half, half)));  // glm::normalize: v * (1 / sqrt(v.v))
  const Lanes n_dot_h = max_of(dot(b.n, h), splat(0.0f));
  const Lanes v_dot_h = max_of(dot(b.v, h), splat(0.0f));
  const Lanes m = splat(1.0f) - v_dot_h;
  const Lanes m2 = m * m;
  const Lanes schlick = m2 * m2 * m;
  const V3 fresnel = b.f0 + (splat3(glm::vec3(1.0f)) - b.f0) * schlick;
  const Lanes d_term = n_dot_h * n_dot_h * (b.alpha2 - splat(1.0f)) + splat(1.0f);
  const Lanes distribution = b.alpha2 / (splat(frame::kPi) * d_term * d_term);
  const Lanes visibility =
      splat(0.5f) / (n_dot_l * b.n_dot_v_term + b.n_dot_v * sqrt_lanes(n_dot_l * n_dot_l * b.one_minus_alpha2 + b.alpha2));
  const V3 f = (splat3(glm::vec3(1.0f)) - fresnel) * b.c_diff * splat(1.0f / frame::kPi) + fresnel * (distribution * visibility);
  return f * (splat(frame::kPi) * n_dot_l);
}

// light_contribution (lambert.cpp) for kWidth points.
[[gnu::always_inline]] inline V3 light_lanes(const ShadingLight& light, const V3& position, const BrdfLanes& b) {
  const V3 zero = splat3(glm::vec3(0.0f));
  if (light.type == scene::LightType::Directional) {
    const V3 l = splat3(-light.direction);
    const Lanes n_dot_l = dot(b.n, l);
    return select3(n_dot_l > splat(0.0f), splat3(light.radiant) * brdf_response(b, l, n_dot_l), zero);
  }
  const V3 to_light = splat3(light.position) - position;
  const Lanes distance = max_of(sqrt_lanes(dot(to_light, to_light)), splat(kMinLightDistance));
  const Lanes inverse = splat(1.0f) / distance;
  const V3 l = to_light * inverse;
  const Lanes n_dot_l = dot(b.n, l);
  Lanes falloff = inverse * inverse;
  if (light.range > 0.0f) {
    // frame::range_window_ratio
    const Lanes r = distance * splat(light.inverse_range);
    const Lanes w = clamp_of(splat(1.0f) - r * r * r * r, splat(0.0f), splat(1.0f));
    falloff = (w * w) * falloff;
  }
  if (light.type == scene::LightType::Spot) {
    // frame::spot_factor of dot(-l, direction)
    const Lanes cos_angle = dot(V3{-l.x, -l.y, -l.z}, splat3(light.direction));
    Lanes spot;
    if (light.cos_inner <= light.cos_outer) {
      spot = select(cos_angle >= splat(light.cos_outer), splat(1.0f), splat(0.0f));
    } else {
      const Lanes t = clamp_of((cos_angle - splat(light.cos_outer)) / splat(light.cos_inner - light.cos_outer), splat(0.0f),
                               splat(1.0f));
      spot = t * t * (splat(3.0f) - splat(2.0f) * t);
    }
    falloff = falloff * spot;
  }
  return select3(n_dot_l > splat(0.0f), (splat3(light.radiant) * falloff) * brdf_response(b, l, n_dot_l), zero);
}

}  // namespace

void shade_packet(const SurfacePacket& p, std::span<const ShadingLight> lights, const glm::vec3& scene_ambient,
                  std::span<glm::vec3> out) {
  for (size_t first = 0; first < p.count; first += kWidth) {
    const V3 position{load(p.px + first), load(p.py + first), load(p.pz + first)};
    const V3 base{load(p.br + first), load(p.bg + first), load(p.bb + first)};
    const BrdfLanes b = brdf_lanes({load(p.nx + first), load(p.ny + first), load(p.nz + first)},
                                   {load(p.vx + first), load(p.vy + first), load(p.vz + first)}, base,
                                   load(p.metallic + first), load(p.roughness + first));
    V3 direct = splat3(glm::vec3(0.0f));
    for (const ShadingLight& light : lights) direct = direct + light_lanes(light, position, b);
    // emissive + base * (ambient * occlusion) + direct, shade_surface's order
    const V3 emissive{load(p.er + first), load(p.eg + first), load(p.eb + first)};
    const V3 radiance = emissive + base * (splat3(scene_ambient) * load(p.occlusion + first)) + direct;
    alignas(sizeof(Lanes)) float r[kWidth], g[kWidth], bl[kWidth];
    store(r, radiance.x);
    store(g, radiance.y);
    store(bl, radiance.z);
    for (size_t i = 0; i < kWidth && first + i < p.count; ++i) out[first + i] = glm::vec3(r[i], g[i], bl[i]);
  }
}

}  // namespace specula::raytrace::packet_kernel::SPECULA_PACKET_KERNEL_NAMESPACE

