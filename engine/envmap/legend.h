#pragma once
// Just enough drawing for the error maps' legends: a 3×5 pixel font (A-Z, 0-9, - . ( ) / : = + and
// space; lower case is drawn as upper case), a colour ramp and a labelled logarithmic colour bar.
#include <string_view>

#include <glm/glm.hpp>

#include "core/image.h"

namespace specula::envmap {

// Blue → cyan → green → yellow → red for t in [0,1] (clamped).
glm::vec3 error_colour(double t);

void draw_text(Image& image, int x, int y, std::string_view text, int scale, const glm::vec3& colour);
void fill_rect(Image& image, int x, int y, int w, int h, const glm::vec3& colour);

// A horizontal bar from 10^log_min (left) to 10^log_max (right) with a tick label per decade.
void draw_log_colour_bar(Image& image, int x, int y, int w, int h, int log_min, int log_max);

}  // namespace specula::envmap
