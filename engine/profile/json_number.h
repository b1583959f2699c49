#pragma once
// A number as the JSON the tools write it: null where it is not finite (the infinite PSNR of
// identical images, a time not measured), which is all JSON can say.
#include <nlohmann/json.hpp>

#include <cmath>

namespace specula::profile {

inline nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace specula::profile
