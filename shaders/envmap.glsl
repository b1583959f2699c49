// envmap.glsl: the GLSL twin of engine/envmap (mapping.h, direction.h, the per-mapping .cpp files
// and map_directions.cpp). Same formulas, same branches, same order of operations, so that the two
// agree to float rounding; any change here must be made there too (and the other way round).
// Include it from a shader (#extension GL_GOOGLE_include_directive) and call
//   EnvCoord envmap_forward(int mapping, vec3 direction_in_map_frame);
//   vec3     envmap_inverse(int mapping, int layer, vec2 uv);
// Conventions (see engine/envmap/mapping.h): uv (0,0) = top-left of the image; cube layers
// +x,-x,+y,-y,+z,-z; dual-paraboloid layer 0 = z >= 0. Zero, subnormal-only, NaN or infinite input
// maps as +z. Texture filtering (seamless cube, octahedral mirrored borders) is not part of this
// file: on the GPU it is the sampler's or the caller's business.
#ifndef SPECULA_ENVMAP_GLSL
#define SPECULA_ENVMAP_GLSL

// Values of specula::envmap::Mapping, in declaration order.
const int ENVMAP_CYLINDRICAL = 0;
const int ENVMAP_CYLINDRICAL_ATAN = 1;
const int ENVMAP_HEMISPHERICAL = 2;
const int ENVMAP_SPHERICAL = 3;
const int ENVMAP_CUBE = 4;
const int ENVMAP_DUAL_PARABOLOID = 5;
const int ENVMAP_EQUIRECT = 6;
const int ENVMAP_OCTAHEDRAL = 7;

const float ENVMAP_PI = 3.14159265358979323846;
const float ENVMAP_FLT_MIN = 1.175494351e-38;  // smallest normal float (direction.h)

struct EnvCoord {
  int layer;
  vec2 uv;
};

bool envmap_is_direction(vec3 v) {
  if (any(isnan(v)) || any(isinf(v))) return false;
  return max(abs(v.x), max(abs(v.y), abs(v.z))) >= ENVMAP_FLT_MIN;
}

vec3 envmap_sanitize(vec3 v) {
  if (!envmap_is_direction(v)) return vec3(0.0, 0.0, 1.0);
  vec3 scaled = v / max(abs(v.x), max(abs(v.y), abs(v.z)));
  return scaled / sqrt(dot(scaled, scaled));
}

vec2 envmap_clamp_uv(vec2 uv) { return clamp(uv, vec2(0.0), vec2(1.0)); }

float envmap_safe_sqrt(float x) { return sqrt(max(0.0, x)); }

// --- cylindrical.cpp ---
EnvCoord envmap_cylindrical_forward(vec3 d) {
  bool pole = d.x == 0.0 && d.z == 0.0;
  float s = pole ? 0.5 : atan(d.x, d.z) / (2.0 * ENVMAP_PI) + 0.5;
  float t = 0.5 - 0.5 * d.y;
  return EnvCoord(0, envmap_clamp_uv(vec2(s, t)));
}

EnvCoord envmap_cylindrical_atan_forward(vec3 d) {
  float s = atan(d.x / d.z) / (2.0 * ENVMAP_PI) + 0.5;
  if (isnan(s)) s = 0.5;
  float t = 0.5 - 0.5 * d.y;
  return EnvCoord(0, envmap_clamp_uv(vec2(s, t)));
}

vec3 envmap_cylindrical_inverse(vec2 uv) {
  float phi = (uv.x - 0.5) * (2.0 * ENVMAP_PI);
  float y = clamp(1.0 - 2.0 * uv.y, -1.0, 1.0);
  float rho = envmap_safe_sqrt((1.0 - y) * (1.0 + y));
  return vec3(rho * sin(phi), y, rho * cos(phi));
}

// --- disc.cpp (hemispherical, spherical) ---
EnvCoord envmap_disc_forward(vec3 d) {
  float q = d.x * d.x + d.y * d.y;
  vec2 st;
  if (d.z >= 0.0) {
    st = vec2(d.x, d.y) / sqrt(2.0 * (1.0 + d.z));
  } else if (q > 0.0) {
    st = vec2(d.x, d.y) * sqrt((1.0 - d.z) / (2.0 * q));
  } else {
    st = vec2(1.0, 0.0);
  }
  float r2 = dot(st, st);
  if (r2 > 1.0) st /= sqrt(r2);
  return EnvCoord(0, envmap_clamp_uv(vec2(0.5 + 0.5 * st.x, 0.5 - 0.5 * st.y)));
}

vec3 envmap_disc_inverse(vec2 uv) {
  vec2 st = vec2(2.0 * uv.x - 1.0, 1.0 - 2.0 * uv.y);
  float r2 = dot(st, st);
  if (r2 > 1.0) {
    st /= sqrt(r2);
    r2 = 1.0;
  }
  float f = 2.0 * envmap_safe_sqrt(1.0 - r2);
  return vec3(st.x * f, st.y * f, 1.0 - 2.0 * r2);
}

// --- cube.cpp ---
EnvCoord envmap_cube_forward(vec3 d) {
  vec3 a = abs(d);
  int face;
  float ma, sc, tc;
  if (a.x >= a.y && a.x >= a.z) {
    face = d.x >= 0.0 ? 0 : 1;
    ma = a.x;
    sc = d.x >= 0.0 ? -d.z : d.z;
    tc = -d.y;
  } else if (a.y >= a.z) {
    face = d.y >= 0.0 ? 2 : 3;
    ma = a.y;
    sc = d.x;
    tc = d.y >= 0.0 ? d.z : -d.z;
  } else {
    face = d.z >= 0.0 ? 4 : 5;
    ma = a.z;
    sc = d.z >= 0.0 ? d.x : -d.x;
    tc = -d.y;
  }
  return EnvCoord(face, envmap_clamp_uv(vec2(0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0))));
}

vec3 envmap_cube_inverse(int face, vec2 uv) {
  float sc = 2.0 * uv.x - 1.0;
  float tc = 2.0 * uv.y - 1.0;
  vec3 d;
  if (face == 0) d = vec3(1.0, -tc, -sc);
  else if (face == 1) d = vec3(-1.0, -tc, sc);
  else if (face == 2) d = vec3(sc, 1.0, tc);
  else if (face == 3) d = vec3(sc, -1.0, -tc);
  else if (face == 4) d = vec3(sc, -tc, 1.0);
  else d = vec3(-sc, -tc, -1.0);
  return normalize(d);
}

// --- dual_paraboloid.cpp ---
EnvCoord envmap_dual_paraboloid_forward(vec3 d) {
  bool front = d.z >= 0.0;
  vec2 st = vec2(d.x, d.y) / (1.0 + abs(d.z));
  float r2 = dot(st, st);
  if (r2 > 1.0) st /= sqrt(r2);
  return EnvCoord(front ? 0 : 1, envmap_clamp_uv(vec2(0.5 + 0.5 * st.x, 0.5 - 0.5 * st.y)));
}

vec3 envmap_dual_paraboloid_inverse(int layer, vec2 uv) {
  vec2 st = vec2(2.0 * uv.x - 1.0, 1.0 - 2.0 * uv.y);
  float r2 = dot(st, st);
  float z = (1.0 - r2) / (1.0 + r2);
  vec3 d = vec3(2.0 * st.x / (1.0 + r2), 2.0 * st.y / (1.0 + r2), layer == 0 ? z : -z);
  return normalize(d);
}

// --- equirect.cpp ---
EnvCoord envmap_equirect_forward(vec3 d) {
  bool pole = d.x == 0.0 && d.z == 0.0;
  float s = pole ? 0.5 : atan(d.x, -d.z) / (2.0 * ENVMAP_PI) + 0.5;
  float t = atan(sqrt(d.x * d.x + d.z * d.z), d.y) / ENVMAP_PI;
  return EnvCoord(0, envmap_clamp_uv(vec2(s, t)));
}

vec3 envmap_equirect_inverse(vec2 uv) {
  float phi = (uv.x - 0.5) * (2.0 * ENVMAP_PI);
  float theta = clamp(uv.y, 0.0, 1.0) * ENVMAP_PI;
  float sin_theta = sin(theta);
  return vec3(sin_theta * sin(phi), cos(theta), -sin_theta * cos(phi));
}

// --- octahedral.cpp ---
float envmap_sign_not_zero(float v) { return v >= 0.0 ? 1.0 : -1.0; }

EnvCoord envmap_octahedral_forward(vec3 d) {
  vec3 p = d / (abs(d.x) + abs(d.y) + abs(d.z));
  vec2 st = p.xy;
  if (p.z < 0.0)
    st = vec2((1.0 - abs(p.y)) * envmap_sign_not_zero(p.x), (1.0 - abs(p.x)) * envmap_sign_not_zero(p.y));
  return EnvCoord(0, envmap_clamp_uv(vec2(0.5 + 0.5 * st.x, 0.5 + 0.5 * st.y)));
}

vec3 envmap_octahedral_inverse(vec2 uv) {
  vec2 st = vec2(2.0 * uv.x - 1.0, 2.0 * uv.y - 1.0);
  float z = 1.0 - abs(st.x) - abs(st.y);
  vec2 xy = st;
  if (z < 0.0)
    xy = vec2((1.0 - abs(st.y)) * envmap_sign_not_zero(st.x), (1.0 - abs(st.x)) * envmap_sign_not_zero(st.y));
  return normalize(vec3(xy, z));
}

// --- map_directions.cpp ---
EnvCoord envmap_forward(int mapping, vec3 direction) {
  vec3 d = envmap_sanitize(direction);
  if (mapping == ENVMAP_CYLINDRICAL) return envmap_cylindrical_forward(d);
  if (mapping == ENVMAP_CYLINDRICAL_ATAN) return envmap_cylindrical_atan_forward(d);
  if (mapping == ENVMAP_HEMISPHERICAL || mapping == ENVMAP_SPHERICAL) return envmap_disc_forward(d);
  if (mapping == ENVMAP_CUBE) return envmap_cube_forward(d);
  if (mapping == ENVMAP_DUAL_PARABOLOID) return envmap_dual_paraboloid_forward(d);
  if (mapping == ENVMAP_EQUIRECT) return envmap_equirect_forward(d);
  return envmap_octahedral_forward(d);
}

vec3 envmap_inverse(int mapping, int layer, vec2 uv) {
  if (mapping == ENVMAP_CYLINDRICAL || mapping == ENVMAP_CYLINDRICAL_ATAN) return envmap_cylindrical_inverse(uv);
  if (mapping == ENVMAP_HEMISPHERICAL || mapping == ENVMAP_SPHERICAL) return envmap_disc_inverse(uv);
  if (mapping == ENVMAP_CUBE) return envmap_cube_inverse(layer, uv);
  if (mapping == ENVMAP_DUAL_PARABOLOID) return envmap_dual_paraboloid_inverse(layer, uv);
  if (mapping == ENVMAP_EQUIRECT) return envmap_equirect_inverse(uv);
  return envmap_octahedral_inverse(uv);
}

#endif  // SPECULA_ENVMAP_GLSL
