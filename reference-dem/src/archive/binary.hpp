// The byte buffer of checkpoints: PODs and vectors appended to / read from a byte string, every
// read bounds-checked (a truncated payload is an error, never a crash). Each component of a run
// writes its own state into a BinaryWriter and reads it back from a BinaryReader, checking what
// it reads (engine/checkpoint.cpp lists the components in the order of the format).
#pragma once

#include <cstdint>
#include <cstdio>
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

// A double as a message shows it ("%g").
inline std::string number_text(double v)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

class BinaryWriter {
public:
  template <class T> void put(const T &v)
  {
    static_assert(std::is_trivially_copyable_v<T>);
    const char *p = reinterpret_cast<const char *>(&v);
    bytes.append(p, sizeof(T));
  }
  template <class T, class A> void put(const std::vector<T, A> &v)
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
  template <class T, class A> void get(std::vector<T, A> &v)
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
  // Every value in [low, high] (NaN is in no range), else fail with "<entry> <k>: <name> = <value>
  // is not a finite number in [low, high]".
  void check_range(const std::vector<double> &values, const char *entry, const char *name,
                   double low, double high) const
  {
    for (std::size_t k = 0; k < values.size(); ++k)
      if (!(values[k] >= low && values[k] <= high))
        fail(std::string(entry) + " " + std::to_string(k) + ": " + name + " = " +
             number_text(values[k]) + " is not a finite number in [" + number_text(low) + ", " +
             number_text(high) + "]");
  }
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
