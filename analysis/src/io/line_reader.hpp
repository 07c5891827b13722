// Lines of a text file that may be gzip-compressed, for the dump reader. A plain file is
// memory-mapped (no copy); a gzip file (recognised by its first two bytes 1f 8b, whatever its
// name: LAMMPS's `dump custom/gz`, or gzip) is decompressed through zlib block by block as
// it is read, never whole and never to disk. Either way next() returns the same lines and
// counts them the same way, so errors carry the same line numbers for both.
#pragma once

#include "io/gzip_file.hpp"

#include <sandpile/io/mapped_file.hpp>

#include <cstddef>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sandpile {

// A file that cannot be opened or read: "<path>: <problem>" or "<path>:<line>: <problem>".
class TextReadError : public std::runtime_error {
public:
  using runtime_error::runtime_error;
};

class LineReader {
public:
  // Throws TextReadError naming the path if it cannot be opened or mapped.
  explicit LineReader(const std::string &path);
  LineReader(const LineReader &) = delete;
  LineReader &operator=(const LineReader &) = delete;

  // The next line without its '\n' (a last line without one is returned too); false at the end.
  // The view stays valid until the next call. Throws TextReadError("<path>:<line>: ...") if the
  // compressed data are corrupt or truncated (<line>: the line being read).
  bool next(std::string_view &line)
  {
    const char *eol = cur_ < end_ ? static_cast<const char *>(std::memchr(
                                        cur_, '\n', static_cast<std::size_t>(end_ - cur_)))
                                  : nullptr;
    if (!eol) return next_after_refill(line);
    line = std::string_view(cur_, static_cast<std::size_t>(eol - cur_));
    cur_ = eol + 1;
    ++line_;
    return true;
  }
  // True if the file holds no text at all (for a gzip file: decompresses to nothing).
  bool empty();
  // Number of the line the last next() returned (1-based; 0 before the first).
  std::size_t line_number() const { return line_; }
  bool compressed() const { return gzip_.has_value(); }
  // Size of the file on disk, and the bytes of text returned so far (equal for a plain file
  // once it has been read to the end).
  std::size_t file_bytes() const { return file_bytes_; }
  std::size_t text_bytes() const { return text_bytes_ + static_cast<std::size_t>(cur_ - block_); }

private:
  bool next_after_refill(std::string_view &line);
  bool refill(); // gzip: keeps the partial line, appends the next block; false at the end

  std::string path_;
  std::optional<MappedFile> mapped_;
  std::optional<GzipFile> gzip_;
  std::vector<char> buffer_; // gzip: decompressed text
  const char *block_ = nullptr, *cur_ = nullptr, *end_ = nullptr;
  bool at_end_of_data_ = false;
  std::size_t line_ = 0, file_bytes_ = 0, text_bytes_ = 0;
};

} // namespace sandpile
