#include "support/headless_browser.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace specula::test_support {
namespace {

using Clock = std::chrono::steady_clock;

std::string base64_decoded(const std::string& text) {
  std::array<int, 256> value;
  value.fill(-1);
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (size_t i = 0; i < alphabet.size(); ++i) value[static_cast<unsigned char>(alphabet[i])] = int(i);
  std::string out;
  uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    const int v = value[static_cast<unsigned char>(c)];
    if (v < 0) continue;  // padding
    bits = (bits << 6) | uint32_t(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out += char((bits >> count) & 0xff);
    }
  }
  return out;
}

// A file URL of an absolute path, percent-encoding what a URL may not hold as it is.
std::string file_url(const std::filesystem::path& path) {
  std::string url = "file://";
  for (unsigned char c : std::filesystem::absolute(path).lexically_normal().string()) {
    if (std::isalnum(c) || std::strchr("/-_.~", c)) url += char(c);
    else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      url += hex;
    }
  }
  return url;
}

// One chromium process and its DevTools pipe: messages are JSON texts ended by a NUL byte.
class Browser {
 public:
  Browser(const std::filesystem::path& profile, const std::filesystem::path& log, int width, Clock::time_point deadline)
      : deadline_(deadline) {
    int to_browser[2], from_browser[2];
    if (::pipe2(to_browser, O_CLOEXEC) != 0 || ::pipe2(from_browser, O_CLOEXEC) != 0)
      throw std::runtime_error(std::string("pipe2 failed: ") + std::strerror(errno));
    std::vector<std::string> args = {"chromium", "--headless=new", "--remote-debugging-pipe",
                                     "--user-data-dir=" + profile.string(), "--no-first-run", "--no-default-browser-check",
                                     "--disable-background-networking", "--disable-component-update", "--disable-sync",
                                     "--hide-scrollbars", "--window-size=" + std::to_string(width) + ",900", "about:blank"};
    // Chromium refuses to run as root with its sandbox (containers and CI run tests as root).
    if (::geteuid() == 0) args.insert(args.begin() + 1, "--no-sandbox");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    ::posix_spawn_file_actions_init(&actions);
    ::posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    ::posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    ::posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    // The pipe ends were made above fd 4 or are moved there first, so the dup2s cannot clobber them.
    const int commands = ::fcntl(to_browser[0], F_DUPFD_CLOEXEC, 10), replies = ::fcntl(from_browser[1], F_DUPFD_CLOEXEC, 10);
    ::posix_spawn_file_actions_adddup2(&actions, commands, 3);
    ::posix_spawn_file_actions_adddup2(&actions, replies, 4);
    const int spawned = ::posix_spawnp(&pid_, "chromium", &actions, nullptr, argv.data(), environ);
    ::posix_spawn_file_actions_destroy(&actions);
    for (int fd : {to_browser[0], from_browser[1], commands, replies}) ::close(fd);
    write_fd_ = to_browser[1];
    read_fd_ = from_browser[0];
    if (spawned != 0) {
      pid_ = -1;
      throw std::runtime_error(std::string("cannot run chromium (install it: tools/setup.sh test): ") + std::strerror(spawned));
    }
  }

  ~Browser() {
    ::close(write_fd_);
    ::close(read_fd_);
    if (pid_ <= 0) return;
    // Asked to close by then; give it a moment, then end it (our own child).
    for (int i = 0; i < 100; ++i) {
      if (::waitpid(pid_, nullptr, WNOHANG) == pid_) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }

  int send(const std::string& method, const nlohmann::json& params = nlohmann::json::object(), const std::string& session = {}) {
    nlohmann::json message = {{"id", ++last_id_}, {"method", method}, {"params", params}};
    if (!session.empty()) message["sessionId"] = session;
    const std::string text = message.dump() + '\0';
    for (size_t done = 0; done < text.size();) {
      const ssize_t n = ::write(write_fd_, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw std::runtime_error("chromium closed its DevTools pipe");
      done += size_t(n);
    }
    return last_id_;
  }

  // The next message, or throws when the deadline passes.
  nlohmann::json receive() {
    for (;;) {
      const size_t end = buffer_.find('\0');
      if (end != std::string::npos) {
        nlohmann::json message = nlohmann::json::parse(buffer_.substr(0, end));
        buffer_.erase(0, end + 1);
        return message;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now()).count();
      if (left <= 0) throw std::runtime_error("chromium did not answer in time");
      pollfd p{.fd = read_fd_, .events = POLLIN, .revents = 0};
      if (::poll(&p, 1, int(left)) < 0 && errno != EINTR) throw std::runtime_error("poll failed");
      if (!(p.revents & (POLLIN | POLLHUP))) continue;
      char chunk[65536];
      const ssize_t n = ::read(read_fd_, chunk, sizeof chunk);
      if (n == 0) throw std::runtime_error("chromium closed its DevTools pipe");
      if (n > 0) buffer_.append(chunk, size_t(n));
    }
  }

  // Sends a command and returns its result; every event that arrives meanwhile goes to `on_event`.
  template <typename OnEvent>
  nlohmann::json call(const std::string& method, const nlohmann::json& params, const std::string& session, OnEvent&& on_event) {
    const int id = send(method, params, session);
    for (;;) {
      nlohmann::json m = receive();
      if (m.contains("id") && m["id"] == id) {
        if (m.contains("error")) throw std::runtime_error(method + " failed: " + m["error"].dump());
        return m["result"];
      }
      on_event(m);
    }
  }

 private:
  Clock::time_point deadline_;
  pid_t pid_ = -1;
  int write_fd_ = -1, read_fd_ = -1, last_id_ = 0;
  std::string buffer_;
};

// The first string argument of a console call, for the problem line.
std::string console_text(const nlohmann::json& params) {
  for (const nlohmann::json& a : params.value("args", nlohmann::json::array()))
    if (a.contains("value")) return a["value"].is_string() ? a["value"].get<std::string>() : a["value"].dump();
  return "(no text)";
}

}  // namespace

PageCheck check_page_in_chromium(const std::filesystem::path& page, const std::filesystem::path& screenshot,
                                 const std::vector<std::string>& expressions, int width, std::chrono::seconds limit) {
  const std::filesystem::path work = std::filesystem::temp_directory_path() /
                                     ("specula-chromium-" + std::to_string(::getpid()) + "-" + page.stem().string());
  std::filesystem::remove_all(work);
  std::filesystem::create_directories(work);
  PageCheck check;
  const std::string url = file_url(page);
  // Everything the page may load: files of its own directory (and below), and data: URIs.
  const std::string allowed = file_url(page.parent_path()) + "/";
  bool loaded = false;
  auto on_event = [&](const nlohmann::json& m) {
    const std::string method = m.value("method", "");
    const nlohmann::json& p = m.contains("params") ? m["params"] : nlohmann::json::object();
    if (method == "Page.loadEventFired") loaded = true;
    else if (method == "Runtime.consoleAPICalled" && (p.value("type", "") == "error" || p.value("type", "") == "assert"))
      check.problems.push_back("console " + p.value("type", "") + ": " + console_text(p));
    else if (method == "Runtime.exceptionThrown")
      check.problems.push_back("uncaught exception: " + p["exceptionDetails"].value("text", "") + " " +
                               p["exceptionDetails"].value("exception", nlohmann::json::object()).value("description", ""));
    else if (method == "Log.entryAdded" && p["entry"].value("level", "") == "error")
      check.problems.push_back("log error: " + p["entry"].value("text", "") + " " + p["entry"].value("url", ""));
    else if (method == "Network.loadingFailed")
      check.problems.push_back("failed to load (" + p.value("type", "") + "): " + p.value("errorText", ""));
    else if (method == "Network.requestWillBeSent") {
      const std::string requested = p["request"].value("url", "");
      if (requested != url && !requested.starts_with(allowed) && !requested.starts_with("data:"))
        check.problems.push_back("request outside the page's directory: " + requested.substr(0, 200));
    }
  };
  {
    Browser browser(work / "profile", work / "chromium.log", width, Clock::now() + limit);
    const std::string target = browser.call("Target.createTarget", {{"url", "about:blank"}}, "", on_event)["targetId"];
    const std::string session =
        browser.call("Target.attachToTarget", {{"targetId", target}, {"flatten", true}}, "", on_event)["sessionId"];
    for (const char* domain : {"Page.enable", "Runtime.enable", "Log.enable", "Network.enable"})
      browser.call(domain, nlohmann::json::object(), session, on_event);
    browser.call("Page.navigate", {{"url", url}}, session, on_event);
    while (!loaded) on_event(browser.receive());
    auto evaluate = [&](const std::string& expression) {
      const nlohmann::json r = browser.call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}}, session, on_event);
      if (r.contains("exceptionDetails")) throw std::runtime_error("the expression threw: " + expression);
      return r["result"].value("value", nlohmann::json());
    };
    // An image that failed to load or decode is complete with no natural width.
    const nlohmann::json images = evaluate(
        "(() => { const all = Array.from(document.images); return {total: all.length, broken: all.filter(i => !i.complete || "
        "i.naturalWidth === 0).map(i => (i.getAttribute('src') || '').slice(0, 120))}; })()");
    check.images = images["total"].get<int>();
    check.images_loaded = check.images - int(images["broken"].size());
    for (const nlohmann::json& src : images["broken"]) check.problems.push_back("image does not load: " + src.get<std::string>());
    for (const std::string& e : expressions) check.values.push_back(evaluate(e));
    if (!screenshot.empty()) {
      const nlohmann::json metrics = browser.call("Page.getLayoutMetrics", nlohmann::json::object(), session, on_event);
      const nlohmann::json& size = metrics["cssContentSize"];
      const nlohmann::json shot = browser.call(
          "Page.captureScreenshot",
          {{"format", "png"}, {"captureBeyondViewport", true},
           {"clip", {{"x", 0}, {"y", 0}, {"width", size["width"]}, {"height", size["height"]}, {"scale", 1}}}},
          session, on_event);
      std::ofstream(screenshot, std::ios::binary) << base64_decoded(shot["data"].get<std::string>());
    }
    browser.send("Browser.close");
  }
  std::filesystem::remove_all(work);
  return check;
}

}  // namespace specula::test_support
