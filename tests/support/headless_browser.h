#pragma once
// Opening a page in headless Chromium (Debian package chromium, a test dependency in
// tools/setup.sh) and reporting what a reader would see go wrong: console errors, uncaught
// exceptions, resources that fail to load, images that do not decode, and requests for anything
// outside the page's own directory. Driven through the DevTools protocol over
// --remote-debugging-pipe, so nothing listens on a port and no tool beyond chromium is needed.
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace specula::test_support {

struct PageCheck {
  std::vector<std::string> problems;  // one line each; empty: the page is fine
  int images = 0;                     // <img> elements on the page
  int images_loaded = 0;              // of those, complete with a decoded width
  std::vector<nlohmann::json> values;  // each of `expressions` evaluated after the load, by value
};

// Loads `page` (an HTML file) at a viewport of `width` CSS pixels, waits for its load event, then
// evaluates `expressions` (JavaScript, in the page) and saves a screenshot of the whole page as a
// PNG to `screenshot` (none when empty). Throws std::runtime_error when chromium cannot be started
// or does not answer within `limit`.
PageCheck check_page_in_chromium(const std::filesystem::path& page, const std::filesystem::path& screenshot,
                                 const std::vector<std::string>& expressions = {}, int width = 1200,
                                 std::chrono::seconds limit = std::chrono::seconds(60));

}  // namespace specula::test_support
