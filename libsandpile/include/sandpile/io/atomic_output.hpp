// Write-then-rename: output goes to a hidden temporary file next to the final path and is
// renamed over it only by commit(), so a half-written file never carries the final name.
#pragma once

#include <string>

namespace sandpile {

class AtomicOutput {
public:
  explicit AtomicOutput(std::string final_path);
  ~AtomicOutput(); // removes the temporary file unless commit() succeeded; never throws
  AtomicOutput(const AtomicOutput &) = delete;
  AtomicOutput &operator=(const AtomicOutput &) = delete;

  const std::string &temporary_path() const { return temporary_path_; }
  const std::string &final_path() const { return final_path_; }
  // Renames the temporary file to the final path; throws std::runtime_error on failure.
  void commit();
  // A message about the output with the temporary file's name replaced by the final one, and
  // starting "<final path>: " (prepended if it does not already).
  std::string named(std::string message) const;

private:
  std::string final_path_;
  std::string temporary_path_;
  bool committed_ = false;
};

// Writes `contents` to `path` atomically; throws std::runtime_error naming the path.
void write_file_atomically(const std::string &path, const std::string &contents);

} // namespace sandpile
