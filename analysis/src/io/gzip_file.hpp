// A thin owner of a zlib gzFile opened for reading (Debian's zlib1g-dev). Every call's result is
// checked: a file that cannot be opened, corrupt data or data that end in the middle of the
// compressed stream (a truncated file) throw GzipError with zlib's own reason. Move-only; the
// destructor closes the file and never throws.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace sandpile {

class GzipError : public std::runtime_error {
public:
  using runtime_error::runtime_error;
};

// True if the file starts with the gzip magic bytes 1f 8b (whatever its name); false if it does
// not, is shorter, or cannot be read (opening it then reports the problem).
bool has_gzip_magic(const std::string &path);

class GzipFile {
public:
  // Throws GzipError("<path>: cannot open (...)").
  explicit GzipFile(const std::string &path);
  ~GzipFile();
  GzipFile(GzipFile &&other) noexcept;
  GzipFile &operator=(GzipFile &&) = delete;
  GzipFile(const GzipFile &) = delete;
  GzipFile &operator=(const GzipFile &) = delete;

  // Decompresses up to `size` bytes into `data`; returns how many, 0 at the end of the data.
  // Throws GzipError (without the path: the caller knows where it is in the file) if the data
  // are corrupt or end before the compressed stream does; the bytes decoded before the problem
  // are returned first, the error comes with the next call.
  std::size_t read(char *data, std::size_t size);

private:
  std::string path_;
  void *file_ = nullptr;        // gzFile
  std::string pending_problem_; // an error found after the bytes the last read returned
};

} // namespace sandpile
