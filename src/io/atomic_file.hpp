#pragma once
// Atomic file writes: data goes to a temporary file beside the target, is flushed to disk, then
// renamed over the target, so a reader (or a crash) never sees a half-written file.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace houle {

/// An I/O failure, with the path and the reason in the message.
class IoError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Writes `data` to `path` atomically (temporary file, fsync, rename). Throws IoError.
void write_file_atomic(const std::filesystem::path& path, std::string_view data);

/// Creates `dir` and its parents if needed. Throws IoError naming the path and the reason.
void ensure_directory(const std::filesystem::path& dir);

} // namespace houle
