#pragma once
// An exclusive lock on one trial's folder, so that two processes (two shards
// run by mistake, the same array job submitted twice) never run one trial at
// once. It is flock(2) on a lock file beside the folder: the kernel releases
// it when the holder exits or dies, however it dies, so a stale lock never
// blocks. On NFS, Linux turns flock into a POSIX byte-range lock held by the
// server's lock manager, which drops it when the holder's client goes away
// (NFSv4: after the client's lease, about 90 s).

#include <filesystem>
#include <optional>

namespace fvp::experiment {

class TrialLock {
 public:
  /// Takes the lock of `folder`, the file `.<name>.lock` beside it (created
  /// with its parent folders when missing; it is never deleted, as deleting a
  /// lock file lets two processes lock two different files of one name).
  /// Does not wait: nullopt when another process holds it. fvp::Error when
  /// the file cannot be opened or locked for another reason.
  static std::optional<TrialLock> tryTake(const std::filesystem::path& folder);

  TrialLock(TrialLock&& other) noexcept;
  TrialLock& operator=(TrialLock&& other) noexcept;
  TrialLock(const TrialLock&) = delete;
  TrialLock& operator=(const TrialLock&) = delete;
  ~TrialLock();

  /// The lock file of `folder`.
  static std::filesystem::path fileOf(const std::filesystem::path& folder);

 private:
  explicit TrialLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace fvp::experiment
