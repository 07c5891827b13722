// Little binary buffer for checkpoints: PODs and vectors appended to / read from a byte
// string, every read bounds-checked (a truncated payload is an error, never a crash).
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace sandpile::dem {

class CheckpointError : public std::runtime_error {
public:
  using runtime_error::runtime_error;
};

class BinaryWriter {
public:
  template <class T> void put(const T &v)
  {
    static_assert(std::is_trivially_copyable_v<T>);
    const char *p = reinterpret_cast<const char *>(&v);
    bytes.append(p, sizeof(T));
  }
  template <class T> void put(const std::vector<T> &v)
  {
    put<std::uint64_t>(v.size());
    if (!v.empty()) bytes.append(reinterpret_cast<const char *>(v.data()), v.size() * sizeof(T));
  }
  void put(const std::string &s)
  {
    put<std::uint64_t>(s.size());
    bytes.append(s);
  }
  std::string bytes;
};

class BinaryReader {
public:
  BinaryReader(const std::string &data, std::string what) : data_(data), what_(std::move(what)) {}

  template <class T> T get()
  {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <class T> void get(std::vector<T> &v)
  {
    std::uint64_t n = get<std::uint64_t>();
    if (n > (data_.size() - pos_) / sizeof(T)) fail("array length beyond the end of the data");
    v.resize(n);
    if (n) std::memcpy(v.data(), data_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }
  std::string get_string()
  {
    std::uint64_t n = get<std::uint64_t>();
    need(n);
    std::string s = data_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  bool at_end() const { return pos_ == data_.size(); }
  [[noreturn]] void fail(const std::string &why) const
  {
    throw CheckpointError(what_ + ": " + why);
  }

private:
  void need(std::uint64_t n) const
  {
    if (n > data_.size() - pos_) fail("truncated data");
  }
  const std::string &data_;
  std::string what_;
  std::size_t pos_ = 0;
};

} // namespace sandpile::dem
