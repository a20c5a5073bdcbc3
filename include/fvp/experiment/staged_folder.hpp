#pragma once
// A folder published whole: it is built under a temporary name beside its
// place and renamed into it once complete, so that a reader (another node
// tabulating over a shared filesystem) sees it either not at all or whole.

#include <filesystem>
#include <functional>

namespace fvp::experiment {

/// Calls `build(partial)` on an empty folder `.<name>.partial` beside
/// `folder`, then replaces `folder` (and whatever it held) with it by a
/// rename. When `build` throws, the partial folder stays for inspection (its
/// logs) and the exception passes on; the next call starts it from nothing.
/// Not safe for two callers on one folder at once: hold its TrialLock.
void buildStaged(const std::filesystem::path& folder,
                 const std::function<void(const std::filesystem::path& partial)>& build);

/// The partial folder of `folder`.
std::filesystem::path partialOf(const std::filesystem::path& folder);

}  // namespace fvp::experiment
