#pragma once
// Atomic file writes: write to a temporary file beside the target, then
// rename it over the target, so an interrupted tool never leaves a
// half-written output behind.

#include <filesystem>
#include <functional>
#include <string>

namespace fvp {

/// Calls `write(temporary_path)`, which must create that file, then renames it
/// to `path` (creating parent folders). On any exception the temporary file is
/// removed and `path` is left as it was.
void writeAtomic(const std::filesystem::path& path,
                 const std::function<void(const std::filesystem::path&)>& write);

/// Atomically replaces `path` with `contents`.
void writeTextAtomic(const std::filesystem::path& path, const std::string& contents);

/// The whole contents of a text file; fvp::Error if it cannot be read.
std::string readText(const std::filesystem::path& path);

}  // namespace fvp
