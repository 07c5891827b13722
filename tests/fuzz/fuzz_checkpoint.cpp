// Fuzz target: the reference DEM's checkpoint reader, through the two ways a run reads one:
// --restart (the whole run: state, counters, random numbers, series) and --initial (a saved
// pile; a file without the checkpoint magic is read as a text state file instead). Each is
// tried in both modes on a 10-disc floor (the seeds are written with --floor-discs 10). An
// input is either refused with an error naming the file (CheckpointError, or the
// std::runtime_error of the text state reader), or it gives a run that takes a few steps and
// measures its pile without a sanitizer report.
//
// The container's FNV-1a checksum would make nearly every mutation a "checksum mismatch":
// when the input has the magic and a whole header, the length and checksum fields are set to
// those of the payload before the file is written, so the fuzzer explores the payload. (The
// container checks themselves are tested in tests/reference-dem/test_checkpoint.cpp.)
#include "engine/simulation.hpp"
#include "io/checkpoint_file.hpp"

#include "fuzz_input.hpp"

#include <cstring>

namespace {

using namespace sandpile::dem;

constexpr std::size_t header_size = 8 + 4 + 8 + 8; // magic, version, length, checksum

std::string with_valid_checksum(const std::uint8_t *data, std::size_t size)
{
  std::string file(reinterpret_cast<const char *>(data), size);
  if (size < header_size || std::memcmp(data, "SPDEMCKP", 8) != 0) return file;
  const std::string payload = file.substr(header_size);
  const std::uint64_t length = payload.size(), checksum = fnv1a64(payload);
  std::memcpy(file.data() + 12, &length, sizeof length);
  std::memcpy(file.data() + 20, &checksum, sizeof checksum);
  return file;
}

void run_from(const std::string &path, Mode mode, bool restart)
{
  Parameters p;
  p.mode = mode;
  p.floor_discs = 10;
  p.duration = 1000.0;
  p.output = sandpile::fuzz::input_dir() + "/unused";
  (restart ? p.restart : p.initial) = path;
  try {
    Simulation sim(p);
    for (int k = 0; k < 3; ++k) sim.step();
    sim.observe();
  } catch (const std::runtime_error &) {
    // CheckpointError, ConfigError, or the text state reader's error: refused with a message
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  const std::string file = with_valid_checksum(data, size);
  const std::string path = sandpile::fuzz::write_input("run.ckpt", file.data(), file.size());
  for (Mode mode : {Mode::paper, Mode::lammps})
    for (bool restart : {true, false}) run_from(path, mode, restart);
  return 0;
}
