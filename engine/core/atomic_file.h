#pragma once
// Outputs are written to a temporary name beside the target and renamed into place, so an
// interrupted or failed write never leaves a half-written file under the real name.
#include <filesystem>
#include <functional>
#include <string>

namespace specula {

// Calls write(temp_path) and renames temp_path to `path` if it returns without throwing.
// On any exception the temporary file is removed and the exception propagates.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& temp_path)>& write);

// write_atomically of a whole text file; InputError naming `path` when it cannot be written.
void write_text_atomically(const std::filesystem::path& path, const std::string& text);

// Temporary files of writes in progress; a SIGINT handler may remove them before exiting.
void remove_pending_temporary_files() noexcept;

}  // namespace specula
