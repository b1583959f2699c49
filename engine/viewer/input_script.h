#pragma once
// Scripted input for `specula view --input EVENTS` (docs/commands/view.md has the format): one
// event a line, `FRAME VERB ARGS...`, applied before the viewer draws frame FRAME (counted from
// 0 since start). Tests drive camera moves, panel changes, resizes and key presses with it.
//
//   10 key F            # a key press, as if typed (F: frame-to-fit)
//   12 orbit 0.3 -0.1   # yaw and pitch in radians
//   14 resize 320 200
//   16 probe-set 0 mapping octahedral   # probe 0's mapping, as the panel sets it
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace specula::viewer {

struct InputEvent {
  uint64_t frame = 0;
  std::string verb;                    // key, orbit, move, ... probe-set, boxes, faces, save-faces
  std::vector<std::string> words;      // the arguments as written (key names, mode names, paths)
  std::vector<float> numbers;          // the arguments that are numbers, in order
  std::string where;                   // "file:line:column" of the event, for errors at run time
  std::vector<std::string> arg_where;  // "file:line:column" of each argument, in order
};

// Throws InputError naming file:line:column for an unknown verb, a wrong argument count or a
// bad number, or frames that go backwards.
std::vector<InputEvent> parse_input_script(std::string_view text, const std::filesystem::path& path);
std::vector<InputEvent> load_input_script(const std::filesystem::path& path);

}  // namespace specula::viewer
