#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fvp/core/error.hpp>
#include <fvp/experiment/trial_lock.hpp>
#include <string>

namespace fvp::experiment {
namespace fs = std::filesystem;

namespace {

// "host pid": who holds the lock, for a person looking at a busy trial.
void writeHolder(int fd) {
  char host[256] = "?";
  ::gethostname(host, sizeof host - 1);
  const std::string holder = std::string(host) + " " + std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) == 0) {
    [[maybe_unused]] const ssize_t written = ::pwrite(fd, holder.data(), holder.size(), 0);
  }
}

}  // namespace

fs::path TrialLock::fileOf(const fs::path& folder) {
  return folder.parent_path() / ("." + folder.filename().string() + ".lock");
}

std::optional<TrialLock> TrialLock::tryTake(const fs::path& folder) {
  const fs::path file = fileOf(folder);
  fs::create_directories(file.parent_path());
  // O_CLOEXEC: a trial's child process must not keep another trial's lock.
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(file, std::string("cannot open lock file: ") + std::strerror(errno));
  int rc;
  while ((rc = ::flock(fd, LOCK_EX | LOCK_NB)) != 0 && errno == EINTR) {
  }
  if (rc != 0) {
    const int error = errno;
    ::close(fd);
    if (error == EWOULDBLOCK) return std::nullopt;
    throw Error(file, std::string("cannot lock: ") + std::strerror(error));
  }
  writeHolder(fd);
  return TrialLock(fd);
}

TrialLock::TrialLock(TrialLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

TrialLock& TrialLock::operator=(TrialLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

// Closing the descriptor releases the lock.
TrialLock::~TrialLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace fvp::experiment
