// Fuzz target: the LAMMPS dump reader on plain text (DumpReader through its memory map, and
// recompute_from_dumps, which runs the pile rule on every snapshot). Every input must be read
// or rejected with a DumpError that names the file; see dump_outcome.hpp for what is checked.
#include "dump_outcome.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  // A plain file: an input that starts with the gzip magic goes to fuzz_dump_gzip instead.
  if (size >= 2 && data[0] == 0x1f && data[1] == 0x8b) return -1; // not added to the corpus
  sandpile::fuzz::read_dump(sandpile::fuzz::write_input("run.dump", data, size));
  return 0;
}
