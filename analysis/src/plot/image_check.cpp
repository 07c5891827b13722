// Checks that a PNG or an MP4 written by another program is whole.
#include "plot/image_check.hpp"

#include <sandpile/io/read_file.hpp>

#include <cstdint>
#include <stdexcept>

namespace sandpile {

namespace {

std::uint64_t big_endian(const std::string &bytes, std::size_t at, int n)
{
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

bool read_bytes(const std::string &path, std::string &bytes, std::string &problem)
{
  try {
    bytes = read_whole_file(path);
  } catch (const std::exception &e) {
    problem = e.what();
    return false;
  }
  return true;
}

} // namespace

std::string png_problem(const std::string &path)
{
  std::string bytes, problem;
  if (!read_bytes(path, bytes, problem)) return problem;
  if (bytes.empty()) return "the file is empty";
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  if (bytes.compare(0, signature.size(), signature) != 0) return "not a PNG file";
  // chunks: length (4 bytes), type (4), data, CRC (4)
  std::size_t at = signature.size();
  std::string last;
  while (at + 12 <= bytes.size()) {
    const std::uint64_t length = big_endian(bytes, at, 4);
    last = bytes.substr(at + 4, 4);
    if (length > bytes.size() - at - 12) break;
    at += 12 + length;
    if (last == "IEND") break;
  }
  if (last != "IEND")
    return "cut short (" + std::to_string(bytes.size()) + " bytes, no IEND chunk at the end)";
  if (at != bytes.size()) return "bytes after the IEND chunk";
  return "";
}

std::string mp4_problem(const std::string &path)
{
  std::string bytes, problem;
  if (!read_bytes(path, bytes, problem)) return problem;
  if (bytes.empty()) return "the file is empty";
  // boxes: size (4 bytes, big endian; 1: a 64-bit size follows the type), type (4), data
  std::size_t at = 0;
  bool moov = false;
  while (at < bytes.size()) {
    if (bytes.size() - at < 8) return "cut short inside a box header";
    std::uint64_t size = big_endian(bytes, at, 4);
    const std::string type = bytes.substr(at + 4, 4);
    if (size == 1) {
      if (bytes.size() - at < 16) return "cut short inside a box header";
      size = big_endian(bytes, at + 8, 8);
    } else if (size == 0) {
      size = bytes.size() - at; // the last box, to the end of the file
    }
    if (size < 8 || size > bytes.size() - at)
      return "cut short (box '" + type + "' of " + std::to_string(size) + " bytes, " +
             std::to_string(bytes.size() - at) + " left in the file)";
    moov = moov || type == "moov";
    at += static_cast<std::size_t>(size);
  }
  if (!moov) return "no moov box (the movie's index): cut short";
  return "";
}

} // namespace sandpile
