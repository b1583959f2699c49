// The --input format: events in frame order with their arguments, and every mistake reported as
// file:line:column with what was expected.
#include <gtest/gtest.h>

#include "core/error.h"
#include "viewer/input_script.h"

namespace specula::viewer {
namespace {

TEST(InputScript, ReadsEventsWithTheirArguments) {
  const auto events = parse_input_script("# a comment\n\n0 key F\n  3 orbit 0.5 -0.25  # turn\n3 resize 320 200\n7 screenshot out.png\n",
                                         "events.txt");
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].frame, 0u);
  EXPECT_EQ(events[0].verb, "key");
  EXPECT_EQ(events[0].words, std::vector<std::string>{"F"});
  EXPECT_EQ(events[1].frame, 3u);
  EXPECT_EQ(events[1].numbers, (std::vector<float>{0.5f, -0.25f}));
  EXPECT_EQ(events[1].where, "events.txt:4:3");
  EXPECT_EQ(events[2].numbers, (std::vector<float>{320.0f, 200.0f}));
  EXPECT_EQ(events[3].words, std::vector<std::string>{"out.png"});
}

std::string error_of(const std::string& text) {
  try {
    parse_input_script(text, "e.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// probe-set mixes a number (the probe) with words (the key and its value); each argument keeps its
// column, so a bad value found later names where it was written.
TEST(InputScript, ProbeSetTakesANumberThenTwoWordsEachWithItsColumn) {
  const auto events = parse_input_script("4 probe-set 1 mapping octahedral\n", "e.txt");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].numbers, std::vector<float>{1.0f});
  EXPECT_EQ(events[0].words, (std::vector<std::string>{"mapping", "octahedral"}));
  EXPECT_EQ(events[0].arg_where, (std::vector<std::string>{"e.txt:1:13", "e.txt:1:15", "e.txt:1:23"}));
  EXPECT_EQ(error_of("4 probe-set mapping octahedral 1\n"), "e.txt:1:13: expected a number, found 'mapping'");
  EXPECT_EQ(error_of("4 probe-set 0 size\n"), "e.txt:1:3: 'probe-set' takes 3 argument(s), found 2");
}

TEST(InputScript, NamesTheLineAndColumnOfEachMistake) {
  EXPECT_EQ(error_of("0 key F\n1 jump\n"), "e.txt:2:3: unknown verb 'jump' (key, orbit, move, zoom, mode, resize, "
                                            "minimise, restore, panel, probe, screenshot, batching, probe-set, boxes, "
                                            "faces, save-faces, compression)");
  EXPECT_EQ(error_of("2 orbit 0.1 x\n"), "e.txt:1:13: expected a number, found 'x'");
  EXPECT_EQ(error_of("2 zoom\n"), "e.txt:1:3: 'zoom' takes 1 argument(s), found 0");
  EXPECT_EQ(error_of("five key F\n"), "e.txt:1:1: expected a frame number, found 'five'");
  EXPECT_EQ(error_of("5 key F\n4 key H\n"), "e.txt:2:1: frame 4 comes after frame 5: events must be in frame order");
}

}  // namespace
}  // namespace specula::viewer
