// Checkpoint container: magic "SPDEMCKP", format version, payload length, FNV-1a 64 checksum
// of the payload, payload. Written to <path>.tmp.<pid> and renamed over <path> when complete,
// so a crash never leaves a half-written file under the final name.
#pragma once

#include <cstdint>
#include <string>

#include "archive/binary.hpp"

namespace sandpile::dem {

inline constexpr std::uint32_t checkpoint_version = 2;

void write_checkpoint_file(const std::string &path, const std::string &payload);
// Throws CheckpointError naming the file and the problem (missing, not a checkpoint, other
// version, truncated, checksum mismatch).
std::string read_checkpoint_file(const std::string &path);
// True if the file starts with the checkpoint magic.
bool is_checkpoint_file(const std::string &path);

std::uint64_t fnv1a64(const std::string &bytes);

// Atomic text/binary output: write to a temporary name next to `path`, rename when complete.
void write_file_atomically(const std::string &path, const std::string &content);

} // namespace sandpile::dem
