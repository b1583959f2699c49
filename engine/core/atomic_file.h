#pragma once
// Outputs are written to a temporary name beside the target and renamed into place, so an
// interrupted or failed write never leaves a half-written file under the real name.
#include <filesystem>
#include <functional>

namespace specula {

// Calls write(temp_path) and renames temp_path to `path` if it returns without throwing.
// On any exception the temporary file is removed and the exception propagates.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& temp_path)>& write);

// Temporary files of writes in progress; a SIGINT handler may remove them before exiting.
void remove_pending_temporary_files() noexcept;

}  // namespace specula
