// An exclusive lock (flock) on a lock file, for the time one process writes a set of outputs:
// a second process asking for the same lock is refused at once, with a message naming the
// holder's process id, instead of writing over the first's outputs. The lock goes with the
// process (a killed one leaves no stale lock, at most the empty file); the holder removes the
// file when it is done.
#pragma once

#include <string>

namespace sandpile {

class OutputLock {
public:
  // Takes the lock at lock_path (created if need be). When another process holds it, throws
  // std::runtime_error "<who> (process N) is writing to it (it holds <lock_path>); <advice>".
  OutputLock(std::string lock_path, const std::string &who, const std::string &advice);
  ~OutputLock(); // removes the file and releases the lock; never throws
  OutputLock(OutputLock &&other) noexcept;
  OutputLock &operator=(OutputLock &&) = delete;
  OutputLock(const OutputLock &) = delete;
  OutputLock &operator=(const OutputLock &) = delete;

private:
  std::string path_;
  int fd_ = -1;
};

} // namespace sandpile
