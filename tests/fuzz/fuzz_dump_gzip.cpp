// Fuzz target: the LAMMPS dump reader on gzip-compressed input. An input that starts with the
// gzip magic is written as it is (damaged, truncated or foreign compressed data must give a
// DumpError naming the file and the line); any other input is dump text, written both plain
// and gzip-compressed (zlib, gzip wrapper), and the two files must give the same snapshots,
// series, warnings and errors (same message, same line number).
#include "dump_outcome.hpp"

#include <zlib.h>

#include <cstring>

using sandpile::fuzz::contract_broken;

namespace {

std::string gzip_compress(const std::uint8_t *data, std::size_t size)
{
  z_stream z;
  std::memset(&z, 0, sizeof z);
  // windowBits 15 + 16: a gzip header and trailer, as gzip and LAMMPS's dump custom/gz write
  if (deflateInit2(&z, 1, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    contract_broken("deflateInit2 failed");
  std::string out(deflateBound(&z, static_cast<uLong>(size)), '\0');
  z.next_in = const_cast<Bytef *>(data);
  z.avail_in = static_cast<uInt>(size);
  z.next_out = reinterpret_cast<Bytef *>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  if (deflate(&z, Z_FINISH) != Z_STREAM_END) contract_broken("deflate did not finish");
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  using namespace sandpile::fuzz;
  if (size >= 2 && data[0] == 0x1f && data[1] == 0x8b) {
    read_dump(write_input("run.dump.gz", data, size));
    return 0;
  }
  const DumpOutcome plain = read_dump(write_input("run.dump", data, size));
  const std::string compressed = gzip_compress(data, size);
  const DumpOutcome gzip =
      read_dump(write_input("run.dump.gz", compressed.data(), compressed.size()));
  if (!(plain == gzip))
    contract_broken("plain and gzip-compressed copies of the same dump differ: plain '" +
                    plain.error + "', gzip '" + gzip.error + "'");
  return 0;
}
