// The phase clock of a benchmark build (cmake -DSANDPILE_DEM_PHASE_CLOCK=ON): the steady-clock
// time each phase of a step takes, summed over the run, which sandpile-dem prints at its end.
// A PhaseTimer measures the scope it lives in. In an ordinary build it is an empty object and
// the phases cost nothing; the results are the same in both builds (the clock reads no state).
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>

namespace sandpile::dem {

enum class Phase : std::size_t {
  step,        // the whole step (Simulation::step, with what follows it)
  insert,      // insertion of a queued fed disc
  list_check,  // whether the pair list needs a rebuild
  list_build,  // the rebuild: cell binning, pair search, touching-first order, history carry
  differences, // the pair differences of the disc states and the per-block flags
  contact_law, // the contact law's pass over the live blocks (geometry, law, history)
  accumulate,  // zeroing the disc forces, the sums of the pair forces into the discs
  integrate,   // AB2 or velocity Verlet of the mobile discs
  observe,     // removal below the floor, the pile rule and the samples (every 0.1)
  count
};

inline constexpr std::size_t phase_count = static_cast<std::size_t>(Phase::count);

inline const char *phase_name(Phase p)
{
  constexpr std::array<const char *, phase_count> names = {
      "step",        "insert",     "list_check", "list_build", "differences",
      "contact_law", "accumulate", "integrate",  "observe"};
  return names[static_cast<std::size_t>(p)];
}

struct PhaseTotals {
  std::array<double, phase_count> seconds{};
  std::array<std::uint64_t, phase_count> calls{};
};

// the totals of this process (the engine is single-threaded)
inline PhaseTotals &phase_totals()
{
  static PhaseTotals totals;
  return totals;
}

#if defined(SANDPILE_DEM_PHASE_CLOCK)
inline constexpr bool phase_clock_enabled = true;

class PhaseTimer {
public:
  explicit PhaseTimer(Phase phase) : phase_(phase), start_(std::chrono::steady_clock::now()) {}
  ~PhaseTimer()
  {
    const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - start_;
    PhaseTotals &t = phase_totals();
    t.seconds[static_cast<std::size_t>(phase_)] += spent.count();
    ++t.calls[static_cast<std::size_t>(phase_)];
  }
  PhaseTimer(const PhaseTimer &) = delete;
  PhaseTimer &operator=(const PhaseTimer &) = delete;

private:
  Phase phase_;
  std::chrono::steady_clock::time_point start_;
};
#else
inline constexpr bool phase_clock_enabled = false;

class PhaseTimer {
public:
  explicit PhaseTimer(Phase) {}
  PhaseTimer(const PhaseTimer &) = delete;
  PhaseTimer &operator=(const PhaseTimer &) = delete;
};
#endif

} // namespace sandpile::dem
