// printable_line and the UTF-8 check it relies on. UTF-8 validity is compared with glibc's iconv
// decoder (UTF-8 to UTF-32) on random byte strings, so our RFC 3629 rules are checked against an
// implementation we did not write.
#include <gtest/gtest.h>
#include <iconv.h>

#include <random>
#include <string>

#include "core/printable_line.h"

namespace specula {
namespace {

bool valid_utf8(std::string_view text) {
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t n = utf8_sequence_length(text, at);
    if (n == 0) return false;
    at += n;
  }
  return true;
}

// glibc's verdict: the whole string converts to UTF-32.
bool iconv_accepts(std::string_view text) {
  iconv_t cd = iconv_open("UTF-32LE", "UTF-8");
  EXPECT_NE(cd, iconv_t(-1));
  std::string in(text);
  std::string out(4 * in.size() + 4, '\0');
  char* in_ptr = in.data();
  char* out_ptr = out.data();
  std::size_t in_left = in.size(), out_left = out.size();
  const std::size_t result = iconv(cd, &in_ptr, &in_left, &out_ptr, &out_left);
  iconv_close(cd);
  return result != std::size_t(-1) && in_left == 0;
}

TEST(CoreUtf8, AgreesWithGlibcIconvOnRandomBytes) {
  std::mt19937 rng(7);
  // Bytes drawn mostly from the ranges where UTF-8's rules live: leads, continuations, the edges
  // of the overlong, surrogate and U+10FFFF limits.
  const unsigned char interesting[] = {0x00, 0x41, 0x7F, 0x80, 0x8F, 0x90, 0x9F, 0xA0, 0xBF, 0xC0, 0xC1, 0xC2,
                                       0xDF, 0xE0, 0xE1, 0xEC, 0xED, 0xEE, 0xEF, 0xF0, 0xF1, 0xF3, 0xF4, 0xF5, 0xFF};
  std::uniform_int_distribution<int> pick(0, int(sizeof(interesting)) - 1), length(1, 6);
  int valid = 0;
  for (int i = 0; i < 100000; ++i) {
    std::string s;
    for (int k = length(rng); k > 0; --k) s += char(interesting[pick(rng)]);
    const bool ours = valid_utf8(s), theirs = iconv_accepts(s);
    valid += ours;
    ASSERT_EQ(ours, theirs) << "bytes: " << printable_line(s);
  }
  EXPECT_GT(valid, 1000);  // both verdicts were exercised
}

TEST(CorePrintableLine, LineBreaksBecomeSpacesAndOtherControlsAndBadBytesAreEscaped) {
  EXPECT_EQ(printable_line("one\ntwo\r\nthree\tfour"), "one two  three four");
  EXPECT_EQ(printable_line(std::string("bell\a nul") + '\0' + "!"), "bell\\x07 nul\\x00!");
  EXPECT_EQ(printable_line("name \xFF\xFE end"), "name \\xFF\\xFE end");
  EXPECT_EQ(printable_line("caf\xC3\xA9"), "caf\xC3\xA9");  // valid UTF-8 stays as it is
}

TEST(CorePrintableLine, LongTextIsCutAtACharacterBoundary) {
  const std::string long_text = std::string(1000, 'a');
  const std::string cut = printable_line(long_text, 100);
  EXPECT_EQ(cut.size(), 100u);
  EXPECT_EQ(cut.substr(97), "...");
  // "é" is two bytes: a cut must not split it.
  const std::string accents = printable_line(std::string(200, 'x') + std::string(100, '\0') , 50);
  EXPECT_LE(accents.size(), 50u);
  std::string e_acute;
  for (int i = 0; i < 100; ++i) e_acute += "\xC3\xA9";
  EXPECT_TRUE(valid_utf8(printable_line(e_acute, 51)));
  EXPECT_EQ(printable_line("short", 100), "short");
}

}  // namespace
}  // namespace specula
