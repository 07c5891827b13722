// Whole-file reads with errors that name the file.
#include <sandpile/io/read_file.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <sys/stat.h>

namespace sandpile {

std::string read_whole_file(const std::string &path)
{
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode)) throw std::runtime_error(path + ": is a directory, not a file");
  std::unique_ptr<std::FILE, int (*)(std::FILE *)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  std::string contents;
  contents.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = contents.empty() ? 0 : std::fread(contents.data(), 1, contents.size(), f.get());
  // The file may grow while we read (a running engine): read whatever follows too.
  char buf[1 << 16];
  while (true) {
    const std::size_t n = std::fread(buf, 1, sizeof buf, f.get());
    if (n == 0) break;
    contents.resize(got);
    contents.append(buf, n);
    got += n;
  }
  if (std::ferror(f.get())) throw std::runtime_error(path + ": read error");
  contents.resize(got);
  return contents;
}

} // namespace sandpile
