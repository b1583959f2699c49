#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <fstream>
#include <mutex>
#include <set>
#include <string>
#include <system_error>

#include "core/error.h"

namespace specula {
namespace {

std::mutex g_pending_mutex;
// Numbers each write of this process, so two threads writing the same path at once (two textures
// of one asset with the same cache key) never share a temporary file.
std::atomic<uint64_t> g_write_serial{0};
std::set<std::string>& pending() {
  static std::set<std::string> files;
  return files;
}

}  // namespace

void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path&)>& write) {
  // Keep the extension last: image writers pick the format from it.
  std::filesystem::path temp = path;
  temp.replace_filename("." + path.stem().string() + ".tmp" + std::to_string(::getpid()) + "-" +
                        std::to_string(g_write_serial.fetch_add(1, std::memory_order_relaxed)) +
                        path.extension().string());
  {
    std::lock_guard lock(g_pending_mutex);
    pending().insert(temp.string());
  }
  auto forget = [&] {
    std::lock_guard lock(g_pending_mutex);
    pending().erase(temp.string());
  };
  try {
    write(temp);
    std::filesystem::rename(temp, path);
    forget();
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    forget();
    throw;
  }
}

void write_text_atomically(const std::filesystem::path& path, const std::string& text) {
  write_atomically(path, [&](const std::filesystem::path& temp) {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw InputError(path.string(), "cannot write the file");
  });
}

void remove_pending_temporary_files() noexcept {
  // Called from a signal handler: unlink is async-signal-safe; a lost race only leaves a temp file.
  std::unique_lock lock(g_pending_mutex, std::try_to_lock);
  if (!lock.owns_lock()) return;
  for (const auto& f : pending()) ::unlink(f.c_str());
}

}  // namespace specula
