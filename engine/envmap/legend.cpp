#include "envmap/legend.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string>

namespace specula::envmap {

namespace {

struct Glyph {
  char c;
  std::array<unsigned char, 5> rows;  // 3 bits per row, most significant = left
};

// clang-format off
constexpr Glyph kFont[] = {
  {'A',{2,5,7,5,5}},{'B',{6,5,6,5,6}},{'C',{3,4,4,4,3}},{'D',{6,5,5,5,6}},{'E',{7,4,6,4,7}},
  {'F',{7,4,6,4,4}},{'G',{3,4,5,5,3}},{'H',{5,5,7,5,5}},{'I',{7,2,2,2,7}},{'J',{1,1,1,5,2}},
  {'K',{5,5,6,5,5}},{'L',{4,4,4,4,7}},{'M',{5,7,7,5,5}},{'N',{6,5,5,5,5}},{'O',{2,5,5,5,2}},
  {'P',{6,5,6,4,4}},{'Q',{2,5,5,6,3}},{'R',{6,5,6,5,5}},{'S',{3,4,2,1,6}},{'T',{7,2,2,2,2}},
  {'U',{5,5,5,5,7}},{'V',{5,5,5,5,2}},{'W',{5,5,7,7,5}},{'X',{5,5,2,5,5}},{'Y',{5,5,2,2,2}},
  {'Z',{7,1,2,4,7}},{'0',{7,5,5,5,7}},{'1',{2,6,2,2,7}},{'2',{6,1,2,4,7}},{'3',{6,1,2,1,6}},
  {'4',{5,5,7,1,1}},{'5',{7,4,6,1,6}},{'6',{3,4,7,5,7}},{'7',{7,1,2,2,2}},{'8',{7,5,7,5,7}},
  {'9',{7,5,7,1,6}},{'-',{0,0,7,0,0}},{'.',{0,0,0,0,2}},{'(',{1,2,2,2,1}},{')',{4,2,2,2,4}},
  {'/',{1,1,2,4,4}},{':',{0,2,0,2,0}},{'=',{0,7,0,7,0}},{'+',{0,2,7,2,0}},
};
// clang-format on

constexpr int kGlyphAdvance = 4;  // 3 pixels and a gap

void put(Image& image, int x, int y, const glm::vec3& colour) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  float* p = image.at(x, y);
  for (int c = 0; c < std::min(image.channels, 3); ++c) p[c] = colour[c];
  if (image.channels > 3) p[3] = 1.0f;
}

}  // namespace

glm::vec3 error_colour(double t) {
  static constexpr std::array<glm::vec3, 5> kStops = {
      glm::vec3(0.05f, 0.05f, 0.6f), glm::vec3(0.0f, 0.7f, 0.9f), glm::vec3(0.1f, 0.8f, 0.2f),
      glm::vec3(0.95f, 0.9f, 0.1f), glm::vec3(0.9f, 0.05f, 0.05f)};
  const double s = std::clamp(t, 0.0, 1.0) * (kStops.size() - 1);
  const size_t i = std::min(size_t(s), kStops.size() - 2);
  return glm::mix(kStops[i], kStops[i + 1], float(s - double(i)));
}

void fill_rect(Image& image, int x, int y, int w, int h, const glm::vec3& colour) {
  for (int j = y; j < y + h; ++j)
    for (int i = x; i < x + w; ++i) put(image, i, j, colour);
}

void draw_text(Image& image, int x, int y, std::string_view text, int scale, const glm::vec3& colour) {
  for (char raw : text) {
    const char c = char(std::toupper(static_cast<unsigned char>(raw)));
    for (const Glyph& g : kFont) {
      if (g.c != c) continue;
      for (int row = 0; row < 5; ++row)
        for (int col = 0; col < 3; ++col)
          if (g.rows[size_t(row)] & (4 >> col)) fill_rect(image, x + col * scale, y + row * scale, scale, scale, colour);
    }
    x += kGlyphAdvance * scale;
  }
}

void draw_log_colour_bar(Image& image, int x, int y, int w, int h, int log_min, int log_max) {
  for (int i = 0; i < w; ++i) fill_rect(image, x + i, y, 1, h, error_colour(double(i) / (w - 1)));
  const glm::vec3 white(1.0f);
  for (int e = log_min; e <= log_max; ++e) {
    const int tx = x + int(std::lround(double(e - log_min) / (log_max - log_min) * (w - 1)));
    fill_rect(image, tx, y + h, 1, 4, white);
    const std::string label = "1E" + std::to_string(e);
    draw_text(image, tx - int(label.size()) * kGlyphAdvance / 2 * 2, y + h + 6, label, 2, white);
  }
}

}  // namespace specula::envmap
