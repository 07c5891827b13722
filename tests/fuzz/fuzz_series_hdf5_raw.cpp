// Fuzz target: the HDF5 time-series reader (read_series_hdf5) on the bytes of a file. The
// input is written as a .h5 file and read; a SeriesError is a clean rejection, anything
// accepted must keep the reader's promises (distinct column names, columns of equal non-zero
// length, finite values), and either way every HDF5 object the reader opened must be closed
// again (HDF5 keeps open objects reachable, so LeakSanitizer would not see a handle the reader
// forgot).
//
// Nearly all of what this exercises is HDF5's own parser (Debian's library, not instrumented:
// the coverage feedback comes from our wrappers only), and HDF5 1.10.8 crashes and hangs on
// some corrupt files within minutes (docs/hardening.md#fuzzing). So this target is run by hand
// to look at HDF5, not in the ctest smoke; fuzz_series_hdf5 covers our reader's logic on valid
// files of every layout.
#include <sandpile/series.hpp>

#include "fuzz_input.hpp"
#include "series_promises.hpp"

#include <hdf5.h>

using sandpile::fuzz::contract_broken;

// Two defects of HDF5 1.10.8 (Debian bookworm) on corrupt files are HDF5's whatever the caller
// does, and are not reported (the sanitizers' built-in suppressions, so no option is needed):
//  - it does not free the parts of an object header it read before finding it corrupt
//    (H5O_protect's failed H5AC_protect; HDFGroup/hdf5#2599, fixed in 1.14.1);
//  - reading a variable-length string whose global-heap entry is corrupt, H5HG_read calls
//    memcpy on overlapping ranges (the stack of Unidata/netcdf-c#2667, through the same
//    libhdf5_serial.so.103).
// Every other leak, and every memcpy overlap in our own code, is still reported. The leak
// suppression is matched against the allocation's stack, which goes through libhdf5 (built
// without frame pointers): malloc's stack is unwound the slow way, from the unwind tables, or
// the fast unwinder would stop at HDF5's first frame.
extern "C" const char *__lsan_default_suppressions()
{
  return "leak:H5O_protect\n";
}
extern "C" const char *__asan_default_suppressions()
{
  return "interceptor_via_lib:libhdf5_serial.so\n";
}
extern "C" const char *__asan_default_options()
{
  return "fast_unwind_on_malloc=0";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  const std::string path = sandpile::fuzz::write_input("series.h5", data, size);
  sandpile::Series s;
  bool accepted = true;
  try {
    s = sandpile::read_series_hdf5(path);
  } catch (const sandpile::SeriesError &) {
    accepted = false;
  }
  const ssize_t open_objects = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL);
  if (open_objects != 0)
    contract_broken(std::to_string(open_objects) + " HDF5 objects left open by the reader");
  if (!accepted) return 0;
  sandpile::fuzz::check_series_promises(s);
  return 0;
}
