// Write-then-rename: a half-written file never carries its final name.
#include <sandpile/io/atomic_output.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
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

void write_file_atomically(const std::string &path, const std::string &contents)
{
  AtomicOutput out(path);
  {
    std::ofstream os(out.temporary_path(), std::ios::binary | std::ios::trunc);
    if (!os)
      throw std::runtime_error(path + ": cannot open for writing (" + std::strerror(errno) + ")");
    os.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    os.flush();
    if (!os) throw std::runtime_error(path + ": write failed (disk full?)");
  }
  out.commit();
}

} // namespace sandpile
