// Write-then-rename: a half-written file never carries its final name.
#include <sandpile/io/atomic_output.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <unistd.h>

namespace sandpile {

namespace {
std::string temporary_name_for(const std::string &final_path)
{
  const auto slash = final_path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : final_path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? final_path : final_path.substr(slash + 1);
  return dir + "." + base + ".partial." + std::to_string(::getpid());
}
} // namespace

AtomicOutput::AtomicOutput(std::string final_path)
    : final_path_(std::move(final_path)), temporary_path_(temporary_name_for(final_path_))
{}

AtomicOutput::~AtomicOutput()
{
  if (!committed_) std::remove(temporary_path_.c_str());
}

void AtomicOutput::commit()
{
  if (std::rename(temporary_path_.c_str(), final_path_.c_str()) != 0) {
    const int err = errno;
    std::remove(temporary_path_.c_str());
    throw std::runtime_error(final_path_ +
                             ": cannot rename the finished temporary file into place (" +
                             std::strerror(err) + ")");
  }
  committed_ = true;
}

std::string AtomicOutput::named(std::string message) const
{
  for (auto at = message.find(temporary_path_); at != std::string::npos;
       at = message.find(temporary_path_, at + final_path_.size()))
    message.replace(at, temporary_path_.size(), final_path_);
  const std::string head = final_path_ + ": ";
  while (message.compare(0, 2 * head.size(), head + head) == 0) message.erase(0, head.size());
  return message.compare(0, head.size(), head) == 0 ? message : head + message;
}

void write_file_atomically(const std::string &path, const std::string &contents)
{
  AtomicOutput out(path);
  std::FILE *f = std::fopen(out.temporary_path().c_str(), "wb");
  if (!f)
    throw std::runtime_error(path + ": cannot open for writing (" + std::strerror(errno) + ")");
  bool ok = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size();
  int err = ok ? 0 : errno;
  // flushed and closed, checked: a full disk may show only here
  if (std::fflush(f) != 0 && ok) ok = false, err = errno;
  if (std::fclose(f) != 0 && ok) ok = false, err = errno;
  if (!ok) throw std::runtime_error(path + ": write failed (" + std::strerror(err) + ")");
  out.commit();
}

} // namespace sandpile
