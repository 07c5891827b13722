// The checkpoint container: magic, version, length, checksum, atomic write.
#include "io/checkpoint_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace sandpile::dem {

namespace {
constexpr char magic[8] = {'S', 'P', 'D', 'E', 'M', 'C', 'K', 'P'};
} // namespace

std::uint64_t fnv1a64(const std::string &bytes)
{
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

void write_file_atomically(const std::string &path, const std::string &content)
{
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  std::FILE *f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot create " + tmp + ": " + std::strerror(errno));
  bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  ok = (std::fflush(f) == 0) && ok;
  ok = (::fsync(::fileno(f)) == 0) && ok;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": write failed: " + std::strerror(errno));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    int e = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename " + tmp + ": " + std::strerror(e));
  }
}

void write_checkpoint_file(const std::string &path, const std::string &payload)
{
  BinaryWriter w;
  w.bytes.append(magic, sizeof magic);
  w.put<std::uint32_t>(checkpoint_version);
  w.put<std::uint64_t>(payload.size());
  w.put<std::uint64_t>(fnv1a64(payload));
  w.bytes.append(payload);
  write_file_atomically(path, w.bytes);
}

bool is_checkpoint_file(const std::string &path)
{
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  in.read(head, sizeof head);
  return in.gcount() == sizeof head && std::memcmp(head, magic, sizeof magic) == 0;
}

std::string read_checkpoint_file(const std::string &path)
{
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw CheckpointError(path + ": is a directory, not a checkpoint");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path + ": cannot open checkpoint: " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string data = ss.str();
  const std::size_t header = sizeof magic + 4 + 8 + 8;
  if (data.size() < sizeof magic || std::memcmp(data.data(), magic, sizeof magic) != 0)
    throw CheckpointError(path + ": not a sandpile-dem checkpoint (bad magic)");
  if (data.size() < header) throw CheckpointError(path + ": truncated checkpoint header");
  BinaryReader r(data, path);
  for (std::size_t k = 0; k < sizeof magic; ++k) r.get<char>();
  const auto version = r.get<std::uint32_t>();
  if (version != checkpoint_version)
    throw CheckpointError(path + ": checkpoint format version " + std::to_string(version) +
                          ", this program reads version " + std::to_string(checkpoint_version));
  const auto length = r.get<std::uint64_t>();
  const auto checksum = r.get<std::uint64_t>();
  if (data.size() - header != length)
    throw CheckpointError(path + ": checkpoint is truncated or has trailing bytes (payload " +
                          std::to_string(data.size() - header) + " bytes, header says " +
                          std::to_string(length) + ")");
  std::string payload = data.substr(header);
  if (fnv1a64(payload) != checksum)
    throw CheckpointError(path + ": checkpoint checksum mismatch (file is corrupt)");
  return payload;
}

} // namespace sandpile::dem
