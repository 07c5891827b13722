// Thin checked wrappers around the HDF5 C API: every call that can fail is checked and a
// failure throws Hdf5Error naming the file, the object and HDF5's own reason (the cause at
// the bottom of its error stack, e.g. "[HDF5: truncated file: eof = 800, ...]"); handles are
// move-only RAII owners whose destructors never throw. HDF5's automatic error printer is off
// inside every call of these wrappers (and restored after it), so the only report a user sees
// is the exception message.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sandpile::hdf5 {

class Hdf5Error : public std::runtime_error {
public:
  using runtime_error::runtime_error;
};

// Owns one reference to an hid_t (file, group, dataset, dataspace, datatype, attribute or
// property list) and releases it with H5Idec_ref: the object closes with its last reference.
class Handle {
public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle() { close(); }
  Handle(Handle &&other) noexcept : id_(std::exchange(other.id_, -1)) {}
  Handle &operator=(Handle &&other) noexcept
  {
    if (this != &other) {
      close();
      id_ = std::exchange(other.id_, -1);
    }
    return *this;
  }
  Handle(const Handle &) = delete;
  Handle &operator=(const Handle &) = delete;
  hid_t id() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Releases the reference now and returns HDF5's status (negative: the release failed, and
  // HDF5's reason is on its error stack); the handle is empty afterwards either way.
  herr_t release();

private:
  void close() noexcept;
  hid_t id_ = -1;
};

// The type a column of doubles is stored as by Location::write_compressed. HDF5 converts it
// back to double on every read (read_doubles), so readers need not know which was chosen.
enum class StoredType { float64, float32, int32, int8 };

// A file or a group: something that holds datasets, groups and attributes.
class Location {
public:
  Location(Handle handle, std::string file, std::string path)
      : handle_(std::move(handle)), file_(std::move(file)), path_(std::move(path))
  {}
  hid_t id() const { return handle_.id(); }
  const std::string &file() const { return file_; }
  const std::string &path() const { return path_; }

  Location create_group(const std::string &name) const;
  Location open_group(const std::string &name) const;
  void write(const std::string &name, const std::vector<double> &values) const;
  void write(const std::string &name, const std::vector<long> &values) const;
  void write(const std::string &name, const std::vector<std::int8_t> &values) const;
  // A 2-D dataset of doubles, one row per element (all of one length; throws Hdf5Error else).
  void write(const std::string &name, const std::vector<std::vector<double>> &rows) const;
  // A chunked dataset with HDF5's shuffle and deflate (level 9) filters, stored as `type`.
  // The values must already be exact in that type (the caller rounds, and checks integers):
  // HDF5's own conversion would clamp an out-of-range integer without a word.
  void write_compressed(const std::string &name, const std::vector<double> &values,
                        StoredType type) const;
  void write_attribute(const std::string &name, const std::string &value) const;
  void write_attribute(const std::string &name, double value) const;

  std::vector<double> read_doubles(const std::string &name) const;
  bool has_attribute(const std::string &name) const;
  // Reads a string attribute (fixed or variable length); numeric scalars are converted.
  std::string read_attribute(const std::string &name) const;
  std::vector<std::string> attribute_names() const;
  std::vector<std::string> dataset_names() const;

  // Closes a file made by create_file and writes it, checked: the file is built in memory and
  // its image written to its path here, in one write; a failure (a full disk) removes what was
  // written and throws Hdf5Error naming the file. Nothing is on disk before close(); a file
  // whose Location is destroyed without close() is never written. Every group and dataset
  // opened in the file must be closed first (they are, at the end of each call of this class).
  // For a group: releases it, checked.
  void close();

private:
  std::string where(const std::string &name) const;
  Handle handle_;
  std::string file_;
  std::string path_;
};

// A new file, in memory until close() writes it to `path` (replacing what is there).
Location create_file(const std::string &path);
Location open_file(const std::string &path); // read-only

} // namespace sandpile::hdf5
