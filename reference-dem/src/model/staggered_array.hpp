// Arrays that the hot loops stream side by side, each starting at an offset of its own modulo
// 4 KiB. A load whose address matches an earlier, still pending store in its low 12 bits waits
// for that store on x86 CPUs (4K aliasing), although the two touch different arrays; the pair
// loops read and write up to 17 per-pair arrays at the same index, so where malloc happens to put
// them decides how often they wait (docs/performance-log.md). StaggeredArray<T> is a std::vector
// whose storage starts `lane * stagger_bytes` bytes past a 4 KiB boundary: arrays given different
// lanes never alias at the same index. The lane travels with the storage (swap, move), so arrays
// that exchange buffers keep distinct offsets.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>
#include <vector>

namespace sandpile::dem {

inline constexpr std::size_t stagger_page = 4096;
// 16 lanes of 256 bytes (4 cache lines) each
inline constexpr std::size_t stagger_bytes = 256;
inline constexpr std::size_t stagger_lanes = stagger_page / stagger_bytes;

template <class T> struct StaggeredAllocator {
  using value_type = T;
  using propagate_on_container_copy_assignment = std::true_type;
  using propagate_on_container_move_assignment = std::true_type;
  using propagate_on_container_swap = std::true_type;
  // any allocator frees any storage: the page start is found from the pointer
  using is_always_equal = std::false_type;

  std::size_t lane = 0;

  StaggeredAllocator() = default;
  explicit StaggeredAllocator(std::size_t lane_index) : lane(lane_index % stagger_lanes) {}
  template <class U> StaggeredAllocator(const StaggeredAllocator<U> &other) : lane(other.lane) {}

  T *allocate(std::size_t n)
  {
    const std::size_t offset = lane * stagger_bytes;
    char *page = static_cast<char *>(
        ::operator new (n * sizeof(T) + offset, std::align_val_t{stagger_page}));
    return reinterpret_cast<T *>(page + offset);
  }
  void deallocate(T *p, std::size_t) noexcept
  {
    const auto address = reinterpret_cast<std::uintptr_t>(p);
    ::operator delete (reinterpret_cast<void *>(address - address % stagger_page),
                       std::align_val_t{stagger_page});
  }

  template <class U> bool operator==(const StaggeredAllocator<U> &) const { return true; }
  template <class U> bool operator!=(const StaggeredAllocator<U> &) const { return false; }
};

template <class T> using StaggeredArray = std::vector<T, StaggeredAllocator<T>>;

// An empty array on the given lane.
template <class T> StaggeredArray<T> staggered(std::size_t lane)
{
  return StaggeredArray<T>(StaggeredAllocator<T>(lane));
}

} // namespace sandpile::dem
