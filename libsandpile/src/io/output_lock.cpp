// An exclusive lock on a file for the time a process writes its outputs.
#include <sandpile/io/output_lock.hpp>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace sandpile {

OutputLock::OutputLock(std::string lock_path, const std::string &who, const std::string &advice)
    : path_(std::move(lock_path))
{
  // The holder removes the file when it is done; a process that opened it just before may then
  // lock a file no longer at the path, so a lock counts only while the path still names the
  // locked file (else it is taken again).
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw std::runtime_error(path_ + ": cannot create the lock file (" + std::strerror(errno) +
                               ")");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      char holder[32] = "";
      const ssize_t n = ::pread(fd, holder, sizeof holder - 1, 0);
      holder[n > 0 ? n : 0] = '\0';
      ::close(fd);
      if (err != EWOULDBLOCK)
        throw std::runtime_error(path_ + ": cannot lock (" + std::strerror(err) + ")");
      std::string pid(holder);
      while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
      throw std::runtime_error(who + (pid.empty() ? "" : " (process " + pid + ")") +
                               " is writing to it (it holds " + path_ + "); " + advice);
    }
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) == 0 && ::stat(path_.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
      fd_ = fd;
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd_, 0) == 0 &&
          ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
        // the holder's id is for the message of a refused process only: a full disk is no
        // reason to refuse the lock
      }
      return;
    }
    ::close(fd);
  }
  throw std::runtime_error(path_ + ": cannot lock (the lock file keeps changing)");
}

OutputLock::OutputLock(OutputLock &&other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1))
{}

OutputLock::~OutputLock()
{
  if (fd_ < 0) return;
  ::unlink(path_.c_str()); // while still held: a process waiting on it then sees another file
  ::close(fd_);
}

} // namespace sandpile
