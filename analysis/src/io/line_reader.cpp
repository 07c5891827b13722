// The lines of a plain (memory-mapped) or gzip-compressed text file, for the dump reader.
#include "io/line_reader.hpp"

#include <algorithm>
#include <sys/stat.h>

namespace sandpile {

namespace {
// Decompressed bytes per gzread. Small enough that corrupt data are reported near their line:
// zlib drops what it decoded in the call that finds the corruption.
constexpr std::size_t read_size = std::size_t(64) << 10;
constexpr std::size_t buffer_size = 4 * read_size;
} // namespace

LineReader::LineReader(const std::string &path) : path_(path)
{
  try {
    if (has_gzip_magic(path)) {
      gzip_.emplace(path);
      struct stat st {};
      if (::stat(path.c_str(), &st) == 0) file_bytes_ = static_cast<std::size_t>(st.st_size);
      buffer_.resize(buffer_size);
      block_ = cur_ = end_ = buffer_.data();
    } else {
      mapped_.emplace(path);
      file_bytes_ = mapped_->size();
      block_ = cur_ = mapped_->view().data();
      end_ = cur_ + mapped_->size();
      at_end_of_data_ = true;
    }
  } catch (const std::runtime_error &e) {
    throw TextReadError(e.what());
  }
}

bool LineReader::empty()
{
  if (cur_ == end_ && !at_end_of_data_) refill();
  return cur_ == end_ && line_ == 0;
}

bool LineReader::refill()
{
  if (at_end_of_data_) return false;
  // Move the partial line to the front and read the next block after it; a line longer than
  // half the buffer doubles the buffer.
  const auto partial = static_cast<std::size_t>(end_ - cur_);
  text_bytes_ += static_cast<std::size_t>(cur_ - block_);
  if (partial > buffer_.size() / 2) {
    std::vector<char> larger(2 * buffer_.size());
    std::copy(cur_, end_, larger.data());
    buffer_.swap(larger);
  } else if (partial > 0) {
    std::memmove(buffer_.data(), cur_, partial);
  }
  std::size_t got = 0;
  try {
    got = gzip_->read(buffer_.data() + partial, std::min(read_size, buffer_.size() - partial));
  } catch (const GzipError &e) {
    throw TextReadError(path_ + ":" + std::to_string(line_ + 1) + ": " + e.what());
  }
  block_ = cur_ = buffer_.data();
  end_ = cur_ + partial + got;
  if (got == 0) at_end_of_data_ = true;
  return got > 0;
}

bool LineReader::next_after_refill(std::string_view &line)
{
  // No '\n' in [cur_, end_): read more until there is one, or the data end.
  while (refill()) {
    const char *eol =
        static_cast<const char *>(std::memchr(cur_, '\n', static_cast<std::size_t>(end_ - cur_)));
    if (eol) {
      line = std::string_view(cur_, static_cast<std::size_t>(eol - cur_));
      cur_ = eol + 1;
      ++line_;
      return true;
    }
  }
  if (cur_ >= end_) return false;
  line = std::string_view(cur_, static_cast<std::size_t>(end_ - cur_)); // last line, no '\n'
  cur_ = end_;
  ++line_;
  return true;
}

} // namespace sandpile
