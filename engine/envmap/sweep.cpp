#include "envmap/sweep.h"

#include <cmath>
#include <limits>

#include "core/safe_math.h"
#include "envmap/direction.h"
#include "envmap/map_directions.h"

namespace specula::envmap {

namespace {

uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double unit_interval(uint64_t& state) { return double(splitmix64(state) >> 11) * 0x1.0p-53; }

}  // namespace

std::vector<glm::vec3> random_directions(size_t count, uint64_t seed) {
  std::vector<glm::vec3> out;
  out.reserve(count);
  uint64_t state = seed;
  for (size_t i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * unit_interval(state);
    const double phi = 2.0 * 3.14159265358979323846 * unit_interval(state);
    const double rho = safe_sqrt(1.0 - z * z);
    out.emplace_back(float(rho * std::cos(phi)), float(rho * std::sin(phi)), float(z));
  }
  return out;
}

std::vector<SpecialDirection> special_directions() {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float denorm = std::numeric_limits<float>::denorm_min();
  const float tiny = 1e-7f;  // one step off a seam at float resolution
  const float big = std::numeric_limits<float>::max();
  const float r = 1.0f / std::sqrt(2.0f), c = 1.0f / std::sqrt(3.0f);
  std::vector<SpecialDirection> s = {
      {"+x", {1, 0, 0}}, {"-x", {-1, 0, 0}}, {"+y (pole)", {0, 1, 0}}, {"-y (pole)", {0, -1, 0}},
      {"+z", {0, 0, 1}}, {"-z (disc-map back pole)", {0, 0, -1}},
      {"z=+0, x>0", {0.6f, 0.8f, 0.0f}}, {"z=-0, x>0", {0.6f, 0.8f, -0.0f}},
      {"z=+0, x<0", {-0.6f, 0.0f, 0.0f}}, {"z=-0, x<0", {-0.6f, 0.0f, -0.0f}},
      {"z=-0, x=+1", {1, 0, -0.0f}}, {"z=-0, x=-1", {-1, 0, -0.0f}},
      {"x=-0, z<0 (equirect centre)", {-0.0f, 0.0f, -1.0f}}, {"x=-0, z>0 (equirect seam)", {-0.0f, 0.3f, 1.0f}},
      {"x=+0, z>0 (equirect seam)", {0.0f, 0.3f, 1.0f}}, {"x=-0, z<0 (cylindrical seam)", {-0.0f, 0.3f, -1.0f}},
      {"near -z", {tiny, 0, -1}}, {"near -z (1e-4)", {1e-4f, 1e-4f, -1}}, {"near -z (1e-3)", {1e-3f, 0, -1}},
      {"near +y pole", {tiny, 1, 0}}, {"near +y pole behind", {0, 1, -tiny}}, {"near -y pole", {-tiny, -1, tiny}},
      {"-0 pole", {-0.0f, 1.0f, -0.0f}}, {"-0 -z", {-0.0f, -0.0f, -1.0f}}, {"-0 +z", {-0.0f, -0.0f, 1.0f}},
      {"paraboloid rim +x", {1, 0, 0}}, {"paraboloid rim diag", {r, r, 0}}, {"paraboloid rim -0", {-r, r, -0.0f}},
      {"paraboloid rim +eps", {0.6f, 0.8f, tiny}}, {"paraboloid rim -eps", {0.6f, 0.8f, -tiny}},
      {"octahedral fold x=0, z<0", {0.0f, 0.6f, -0.8f}}, {"octahedral fold x=-0, z<0", {-0.0f, 0.6f, -0.8f}},
      {"octahedral fold y=-0, z<0", {0.8f, -0.0f, -0.6f}}, {"octahedral fold equator", {0.5f, 0.5f, 0.0f}},
      {"octahedral fold equator -0", {-0.5f, 0.5f, -0.0f}}, {"octahedral fold below equator", {0.5f, -0.5f, -tiny}},
      {"subnormal x", {denorm, 0, 0}}, {"unit with subnormal", {1, denorm, -denorm}},
      {"non-unit (3,4,0)", {3, 4, 0}}, {"non-unit huge", {big, big, -big}}, {"non-unit 1e30", {1e30f, -1e30f, 1e30f}},
      {"non-unit tiny", {1e-30f, 0, -1e-30f}}, {"non-unit smallest normal", {std::numeric_limits<float>::min(), 0, 0}},
      {"zero", {0, 0, 0}}, {"negative zero", {-0.0f, -0.0f, -0.0f}}, {"subnormal only", {denorm, -denorm, denorm}},
      {"NaN x", {nan, 0, 0}}, {"NaN all", {nan, nan, nan}}, {"NaN with unit", {1, nan, 0}},
      {"+inf", {inf, 0, 0}}, {"-inf mixed", {1, -inf, 0}},
  };
  // Cube edges (12) and corners (8), exactly on them and one float step off.
  const float sgn[2] = {1.0f, -1.0f};
  for (float a : sgn)
    for (float b : sgn) {
      s.push_back({"cube edge xy", {a * r, b * r, 0}});
      s.push_back({"cube edge yz", {0, a * r, b * r}});
      s.push_back({"cube edge zx", {b * r, 0, a * r}});
      s.push_back({"cube edge xy off", {a, b * (1 - tiny), 0.3f}});
      for (float d : sgn) {
        s.push_back({"cube corner", {a * c, b * c, d * c}});
        s.push_back({"cube corner off", {a, b * (1 - tiny), d * (1 - 2 * tiny)}});
      }
    }
  return s;
}

double roundtrip_error_rad(Mapping mapping, const glm::vec3& vector) {
  const glm::vec3 d = sanitize_direction(vector);
  const MapCoord c = forward(mapping, d);
  const glm::vec3 back = inverse(mapping, c.layer, c.uv);
  return angle_between(glm::dvec3(d), glm::dvec3(back));
}

bool in_documented_singular_set(Mapping mapping, const glm::vec3& vector) {
  if (mapping != Mapping::CylindricalAtan || !is_direction(vector)) return false;
  const glm::dvec3 d(sanitize_direction(vector));
  const double rho = std::sqrt(d.x * d.x + d.z * d.z);
  return std::signbit(d.z) && 2.0 * safe_asin(std::min(rho, 1.0)) > kRoundtripFailureRad;
}

}  // namespace specula::envmap
