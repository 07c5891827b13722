// A read-only memory map of a whole file (move-only; unmapped on destruction). Used by the
// text-series and dump readers: no copy of the file into a buffer, pages come in on demand.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace sandpile {

class MappedFile {
public:
  // Throws std::runtime_error("<path>: ...") if the file does not exist, is a directory or
  // cannot be mapped. An empty file maps to an empty view.
  explicit MappedFile(const std::string &path);
  ~MappedFile();
  MappedFile(MappedFile &&other) noexcept;
  MappedFile &operator=(MappedFile &&) = delete;
  MappedFile(const MappedFile &) = delete;
  MappedFile &operator=(const MappedFile &) = delete;

  std::string_view view() const { return {data_, size_}; }
  std::size_t size() const { return size_; }

private:
  const char *data_ = nullptr;
  std::size_t size_ = 0;
};

} // namespace sandpile
