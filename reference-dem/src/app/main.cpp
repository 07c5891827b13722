// sandpile-dem: command-line front end of the reference DEM.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <exception>
#include <iostream>
#include <unistd.h>

#include "archive/binary.hpp"
#include "engine/checkpoint.hpp"
#include "engine/run_outputs.hpp"
#include "engine/simulation.hpp"
#include "io/config.hpp"
#include "timing/phase_clock.hpp"

#ifndef SANDPILE_VERSION
#define SANDPILE_VERSION "unknown"
#endif

namespace {

using Clock = std::chrono::steady_clock;

// SIGTERM (a scheduler's time limit, scancel), SIGINT (Ctrl-C) or SIGHUP (the terminal or the
// session closed): the run stops after the step in progress, writes its checkpoint and the series
// so far, and says how to resume.
volatile std::sig_atomic_t stop_signal = 0;

extern "C" void request_stop(int signo)
{
  stop_signal = signo;
}

void catch_stop_signals()
{
  struct sigaction sa {};
  sa.sa_handler = request_stop;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr); // the terminal or the session closed
}

// What a stopped run leaves: the checkpoint (if one is asked for) and the series so far under
// .partial names. Returns the exit status, 128 + the signal, as a shell reports a killed command.
int stopped(const sandpile::dem::Simulation &sim, int signo)
{
  using namespace sandpile::dem;
  const char *name = signo == SIGTERM  ? "SIGTERM"
                     : signo == SIGINT ? "SIGINT"
                     : signo == SIGHUP ? "SIGHUP"
                                       : "a signal";
  const Parameters &p = sim.params();
  char at[160];
  std::snprintf(at, sizeof at, "stopped by %s at t = %.17g (step %ld of %ld)", name, sim.time(),
                sim.steps_done(), sim.total_steps());
  std::fprintf(stderr, "\nsandpile-dem: %s\n", at);
  if (!p.checkpoint.empty()) {
    save_checkpoint(sim, p.checkpoint);
    std::fprintf(stderr,
                 "sandpile-dem: checkpoint written to %s; resume with the same command and "
                 "--restart %s (the workflow does this itself)\n",
                 p.checkpoint.c_str(), p.checkpoint.c_str());
    if (!p.carry.empty()) {
      save_carried_checkpoint(sim, p.carry);
      std::fprintf(stderr,
                   "sandpile-dem: its carried copy written to %s.ckpt, .top.h5 and .energy.h5 "
                   "(to resume elsewhere: --restart %s.ckpt)\n",
                   p.carry.c_str(), p.carry.c_str());
    }
  } else {
    std::fprintf(stderr, "sandpile-dem: no --checkpoint was given: this run cannot be resumed\n");
  }
  for (const auto &f : write_partial_series(sim, at))
    std::fprintf(stderr, "sandpile-dem: the series so far, marked incomplete: %s\n", f.c_str());
  std::fprintf(stderr, "sandpile-dem: no outputs of a finished run were written\n");
  return 128 + signo;
}

std::string hms(double seconds)
{
  if (!(seconds >= 0.0) || seconds > 1e8) return "--:--:--";
  long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

// "\r t=... (..%)  ... steps/s  ETA hh:mm:ss  discs N = initial + fed - removed  pile ..." at
// most twice a second (the disc balance as it stands, for long runs to be watched).
class ProgressLine {
public:
  void operator()(const sandpile::dem::Simulation &sim)
  {
    const auto now = Clock::now();
    const long step = sim.steps_done();
    if (!started_) {
      started_ = true;
      start_ = last_ = now;
      start_step_ = step;
      return;
    }
    const bool done = step >= sim.total_steps();
    if (!done && now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? (step - start_step_) / elapsed : 0.0;
    const double eta = rate > 0 ? (sim.total_steps() - step) / rate : -1.0;
    const double pct = sim.total_steps() > 0 ? 100.0 * step / sim.total_steps() : 100.0;
    const auto &c = sim.counters();
    std::fprintf(stderr,
                 "\rt = %.1f / %.1f (%5.1f%%)  %.0f steps/s  ETA %s  discs %zu = %ld + %ld fed - "
                 "%ld removed  pile %ld   ",
                 sim.time(), sim.total_steps() * sim.params().dt, pct, rate, hms(eta).c_str(),
                 sim.discs().mobile(), c.initial, c.fed, c.removed, sim.last_pile_size());
    if (done) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

private:
  bool started_ = false;
  Clock::time_point start_, last_;
  long start_step_ = 0;
};

// The phase clock's table (a build with SANDPILE_DEM_PHASE_CLOCK=ON): steady-clock time per
// phase, per step and as a share of the steps' time; "rest" is the step's time outside the
// phases (the step's bookkeeping, the clock itself). On a shared core the steady clock also
// counts the time other processes had it; the last column scales each phase by the run's CPU
// time over its wall time (the share of each phase is then the same).
void print_phase_totals(long steps, double cpu_over_wall)
{
  using sandpile::dem::Phase;
  using sandpile::dem::phase_count;
  const sandpile::dem::PhaseTotals &t = sandpile::dem::phase_totals();
  const double step_seconds = t.seconds[static_cast<std::size_t>(Phase::step)];
  if (steps <= 0 || step_seconds <= 0.0) return;
  std::fprintf(stderr, "sandpile-dem: phase clock (steady clock, %ld steps, %.3f s in steps)\n",
               steps, step_seconds);
  std::fprintf(stderr, "  %-12s %10s %12s %10s %14s\n", "phase", "calls", "us/step", "share",
               "CPU us/step");
  double inside = 0.0;
  for (std::size_t k = 1; k < phase_count; ++k) {
    inside += t.seconds[k];
    std::fprintf(stderr, "  %-12s %10llu %12.3f %9.1f%% %14.3f\n",
                 sandpile::dem::phase_name(static_cast<Phase>(k)),
                 static_cast<unsigned long long>(t.calls[k]), 1e6 * t.seconds[k] / steps,
                 100.0 * t.seconds[k] / step_seconds, cpu_over_wall * 1e6 * t.seconds[k] / steps);
  }
  const double rest = step_seconds - inside;
  std::fprintf(stderr, "  %-12s %10s %12.3f %9.1f%% %14.3f\n", "rest", "", 1e6 * rest / steps,
               100.0 * rest / step_seconds, cpu_over_wall * 1e6 * rest / steps);
  std::fprintf(stderr, "  %-12s %10ld %12.3f %9.1f%% %14.3f\n", "step", steps,
               1e6 * step_seconds / steps, 100.0, cpu_over_wall * 1e6 * step_seconds / steps);
}

} // namespace

int main(int argc, char **argv)
{
  using namespace sandpile::dem;
  try {
    CommandLine cl = parse_command_line(std::vector<std::string>(argv + 1, argv + argc));
    if (cl.help) {
      std::cout << usage();
      return 0;
    }
    if (cl.version) {
      std::cout << "sandpile-dem " << SANDPILE_VERSION << '\n';
      return 0;
    }
    cl.params.validate();
    if (cl.print_config) {
      for (const auto &[k, v] : cl.params.to_pairs()) std::cout << k << " = " << v << '\n';
      return 0;
    }
    if (cl.params.mode == Mode::paper && cl.params.coulomb == CoulombRule::freeze)
      std::fprintf(stderr,
                   "sandpile-dem: note: the literal Coulomb rule (--coulomb freeze) does not "
                   "hold a pile together; pile runs use --coulomb truncate (the "
                   "default) or freeze-growth (docs/reference-dem.md)\n");
    check_outputs_writable(cl.params);
    const auto lock = lock_output_prefix(cl.params.output); // held until the outputs are written
    Simulation sim(cl.params);
    const bool progress = cl.params.progress == 1 || (cl.params.progress < 0 && ::isatty(2));
    ProgressLine line;
    const auto t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    const long step0 = sim.steps_done();
    catch_stop_signals();
    const bool finished =
        progress ? sim.run_until(&stop_signal, [&line](const Simulation &s) { line(s); })
                 : sim.run_until(&stop_signal);
    if (!finished) return stopped(sim, stop_signal);
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    const double cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    write_run_outputs(sim);
    const auto &c = sim.counters();
    if (c.overlaps > 0)
      std::fprintf(stderr,
                   "sandpile-dem: warning: %ld fed discs were released overlapping another disc "
                   "(the disc released before falls g T^2/2 = %.3g in T; the top dropped by more "
                   "than that less a diameter between the two releases)\n",
                   c.overlaps,
                   0.5 * sim.params().gravity * sim.params().feed_interval *
                       sim.params().feed_interval);
    std::fprintf(stderr,
                 "sandpile-dem: %ld steps in %.2f s (%.0f steps/s; CPU %.2f s, %.0f steps/s); "
                 "discs: %ld initial + %ld fed = %zu present + %ld removed; %zu listed pairs, "
                 "%ld list builds\n",
                 sim.steps_done() - step0, seconds,
                 seconds > 0 ? (sim.steps_done() - step0) / seconds : 0.0, cpu_seconds,
                 cpu_seconds > 0 ? (sim.steps_done() - step0) / cpu_seconds : 0.0, c.initial, c.fed,
                 sim.discs().mobile(), c.removed, sim.pairs().pairs(), sim.pairs().builds());
    if (phase_clock_enabled)
      print_phase_totals(sim.steps_done() - step0, seconds > 0 ? cpu_seconds / seconds : 0.0);
    return 0;
  } catch (const ConfigError &e) {
    std::fprintf(stderr, "sandpile-dem: configuration error: %s\n", e.what());
    return 2;
  } catch (const CheckpointError &e) {
    std::fprintf(stderr, "sandpile-dem: checkpoint error: %s\n", e.what());
    return 3;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "sandpile-dem: error: %s\n", e.what());
    return 1;
  }
}
