// The checked zlib reader under the gzip-compressed dumps.
#include "io/gzip_file.hpp"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <utility>
#include <zlib.h>

namespace sandpile {

namespace {

gzFile handle(void *f)
{
  return static_cast<gzFile>(f);
}

// zlib's reason for the last failure of `f`, or an empty string if there was none. Z_BUF_ERROR
// after reading means the input ended inside the compressed stream.
std::string gzip_problem(gzFile f, const std::string &path)
{
  int code = Z_OK;
  const char *message = gzerror(f, &code);
  if (code == Z_OK) return "";
  std::string reason = message && *message ? message : "error " + std::to_string(code);
  // zlib puts the path in front of its message; the caller's message names the file already.
  if (reason.compare(0, path.size() + 2, path + ": ") == 0) reason.erase(0, path.size() + 2);
  if (code == Z_BUF_ERROR)
    return "the compressed data end unexpectedly (truncated gzip file; zlib: " + reason + ")";
  if (code == Z_ERRNO) return std::string("read error (") + std::strerror(errno) + ")";
  return "corrupt gzip data at or soon after this line (zlib: " + reason + ")";
}

} // namespace

bool has_gzip_magic(const std::string &path)
{
  std::FILE *f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  unsigned char magic[2] = {0, 0};
  const std::size_t got = std::fread(magic, 1, 2, f);
  std::fclose(f);
  return got == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
}

GzipFile::GzipFile(const std::string &path) : path_(path)
{
  errno = 0;
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f)
    throw GzipError(path + ": cannot open (" +
                    (errno ? std::strerror(errno) : "zlib could not allocate its state") + ")");
  // A larger buffer than zlib's 8 kB default, fewer read() calls; not much larger, since the
  // decoded text in zlib's output buffer (twice this size) is lost in the read that finds
  // corrupt data, and the line reported is the last one before it.
  if (gzbuffer(f, 64 * 1024) != 0) {
    gzclose_r(f);
    throw GzipError(path + ": zlib refused the input buffer size");
  }
  file_ = f;
}

GzipFile::~GzipFile()
{
  if (file_) gzclose_r(handle(file_));
}

GzipFile::GzipFile(GzipFile &&other) noexcept
    : path_(std::move(other.path_)), file_(std::exchange(other.file_, nullptr)),
      pending_problem_(std::move(other.pending_problem_))
{}

std::size_t GzipFile::read(char *data, std::size_t size)
{
  if (!pending_problem_.empty()) throw GzipError(pending_problem_);
  const unsigned chunk = size > static_cast<std::size_t>(INT_MAX) ? static_cast<unsigned>(INT_MAX)
                                                                  : static_cast<unsigned>(size);
  const int got = gzread(handle(file_), data, chunk);
  if (got < 0 || static_cast<unsigned>(got) < chunk) {
    // A short read is the end of the data, or an error zlib has recorded. The bytes decoded
    // before an error are returned first and the error is thrown by the next call, so the
    // caller has seen every line that precedes it.
    std::string problem = gzip_problem(handle(file_), path_);
    if (!problem.empty()) {
      if (got <= 0) throw GzipError(problem);
      pending_problem_ = std::move(problem);
    }
  }
  return got < 0 ? 0 : static_cast<std::size_t>(got);
}

} // namespace sandpile
