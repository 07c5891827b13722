#include "app/help.hpp"

namespace sandpile {

namespace {

const char *common_options =
    R"(Input:
  --skip TIME                  drop the samples with time < (first time + TIME) of every
                               series read, before segmenting: for series recorded without
                               discarding the transient                           [0]
Spectrum options (S(f) of SPEC section 4, eqs. Sm and S of the paper):
  --segments M                 number of segments M                      [10]
  --segment-samples N          samples per segment N of x_top            [rows / M]
  --energy-segment-samples N   samples per segment of K_l, K_r, K        [rows / M]
  --hann                       apply a Hann window (S rescaled by 1/mean(w^2))   [off]
  --remove-mean                subtract each segment's mean                     [off]
  --T VALUE                    feed interval T (else the files' '# T:' parameter)
  --H VALUE                    drop height H  (else the files' '# H:' parameter)
  --fmin F, --fmax F           alpha fit range                    [5/T_s, 1/(2T)]
  --log-bins B                 also fit on B log bins per decade (0 = off)      [10]
Switching options:
  --median-width W             median filter width in time units             [60]
  --density-bins B             log bins per decade of p(tau')                 [5]
  --tau-fit-min TAU            least-squares D on bins with tau' >= TAU [median width]
  --tau-min TAU                fix x_min of the MLE instead of the KS scan
  --mle-min-tail N             smallest tail the KS scan may choose          [10]
  --bootstrap N                synthetic sets for the KS p-value of the MLE power law
                               (semi-parametric bootstrap, x_min rescanned per set;
                               p resolution 1/N, MC error <= 0.5/sqrt(N); 0 = off)   [500]
  --bootstrap-seed S           seed of the bootstrap (same seed, same p-value)    [1]
  --x-bins B                   bins of x_top for P(K=-1|x_top)               [20]
  --lorentz-fmin F, --lorentz-fmax F   Lorentzian fit range   [first f, Nyquist]
Output:
  --out DIR                    output directory (created if missing)
  --no-plots                   skip the PNG plots (gnuplot is then not needed)
)";

} // namespace

std::string main_help()
{
  return R"(sandpile-analyze: spectra, exponents and switching statistics of sandpile runs
(C. Urabe, J. Phys. Soc. Jpn. 74, 2475 (2005); SPEC section 4).

Usage: sandpile-analyze <command> [arguments] [options]
       sandpile-analyze <command> --help      (options of one command)

Commands:
  all PREFIX         full analysis of one run: reads PREFIX.top.txt (x_top every 1 t.u.) and
                     PREFIX.energy.txt (K_l, K_r every 0.1 t.u.), or their .h5 versions;
                     writes analysis.h5, summary.json and PNG plots to --out [PREFIX.analysis]
  spectrum FILE      power spectrum and alpha of one column of any series file [x_top]
  switching FILE     K(t), median filter, waiting times, D (least squares and MLE), alpha_K;
                     with --top TOPFILE also P(K = -1 | x_top)
  recompute DUMP...  LAMMPS 'dump custom' files -> PREFIX.top.txt and PREFIX.energy.txt,
                     x_top, y_top, n_pile, K_l, K_r recomputed with the SPEC section 2 rules
  sweep RUN...       several runs (prefixes or top files): table alpha(T) or alpha(H) with the
                     spread over runs (--by T|H)
  help [COMMAND]     this text, or a command's options

Runs come from either engine: sandpile-dem -o PREFIX, or LAMMPS with inputs/sandpile.in
(-var prefix PREFIX); both write PREFIX.top.txt and PREFIX.energy.txt.
Input series (text): '# key: value' parameter lines, then a '#' line naming the columns,
then one row per sample; columns are found by name. HDF5: one dataset per column.
Every output file is written under a temporary name and renamed when complete;
summary.json is written last. Exit status: 0 success, 1 bad input or failed analysis
(the message names the file, the line and the problem), 2 bad command line.

Example:
  sandpile-analyze all runs/T2_H20 --out results/T2_H20
  sandpile-analyze recompute dump.*.txt --prefix runs/from_dump --param T=2 --param H=20
  sandpile-analyze sweep runs/T*_H20 --by T --out results/sweep_T
)";
}

std::string command_help(const std::string &command)
{
  if (command == "all")
    return std::string(R"(Usage: sandpile-analyze all PREFIX [options]
       sandpile-analyze all --top TOPFILE --energy ENERGYFILE [options]

Full analysis of one run: spectrum and alpha of x_top; spectra of K_l and K_r with
Lorentzian fits; K(t), its median filter, waiting times, p(tau'), D_lsq, D_mle with its KS
p-value and likelihood-ratio tests, alpha_K (before and after the filter), alpha + D;
P(K = -1 | x_top).
Writes DIR/analysis.h5, DIR/summary.json, DIR/spectrum_x_top.png, spectrum_energy.png,
spectrum_K.png, timeseries.png, waiting_times.png, conditional.png  (DIR = --out,
default PREFIX.analysis).

  --top FILE, --energy FILE    explicit series files instead of PREFIX.{top,energy}.{txt,h5}
  --column NAME                the top-location column                     [x_top]
)"
                       "\n") +
           common_options;
  if (command == "spectrum")
    return std::string(R"(Usage: sandpile-analyze spectrum FILE [--column NAME] [options]

S(f) of one column (default x_top) of a series file, alpha by least squares over
[--fmin, --fmax] (default [5/T_s, 1/(2T)]; without T up to the Nyquist frequency),
with its standard error and the SD over single-segment fits.
Writes DIR/analysis.h5, DIR/summary.json, DIR/spectrum_<NAME>.png (DIR = --out,
default FILE.analysis).

  --column NAME                column to analyse                           [x_top]
  --lorentzian                 also fit A / (1 + (f/f_c)^2)
)"
                       "\n") +
           common_options;
  if (command == "switching")
    return std::string(R"(Usage: sandpile-analyze switching ENERGYFILE [--top TOPFILE] [options]

K(t) = +1 if K_l < K_r else -1; median filter of --median-width time units (odd window:
centred; even window of w samples: i-w/2 .. i+w/2-1; edges: window cut to the samples
that exist; tie: keep the previous filtered value); waiting times between successive
switchings (incomplete first and last dropped); p(tau') on log bins; D by least squares
and by MLE with x_min from the KS distance, the KS p-value of the MLE fit (--bootstrap),
likelihood-ratio tests of the power-law tail against exponential and log-normal tails;
spectra of K, filtered K, K_l, K_r; alpha + D. With --top also P(K = -1 | x_top).
Writes DIR/analysis.h5, DIR/summary.json and the plots (DIR = --out, default
ENERGYFILE.analysis).
)"
                       "\n") +
           common_options;
  if (command == "recompute")
    return R"(Usage: sandpile-analyze recompute DUMP... --prefix PREFIX [options]

Reads LAMMPS 'dump custom' text files (several snapshots per file, several files in time
order; columns from the ITEM: ATOMS header: id type x y vx vy omegaz radius|diameter
[mass]) and recomputes for every snapshot, with the rules of SPEC section 2 (the same
code as the engines), x_top y_top n_pile top_id and K_l K_r. Writes PREFIX.top.txt and
PREFIX.energy.txt (or .h5 with --format h5).

  --prefix PREFIX              output prefix (required)
  --dt DT                      time per timestep, if the dump has no ITEM: TIME [0.001]
  --floor-type TYPE            atom type of the fixed floor discs                   [1]
  --strip-half-width W         K_l: x < -W, K_r: x > W                              [1]
  --top-interval DT            keep top rows at multiples of DT time units  [every snapshot]
  --energy-interval DT         keep energy rows at multiples of DT          [every snapshot]
  --format txt|h5              output format                                      [txt]
  --param KEY=VALUE            add a run parameter to both series (repeatable), e.g. T=2
)";
  if (command == "sweep")
    return std::string(R"(Usage: sandpile-analyze sweep RUN... --by T|H [options]

RUN is a run prefix (PREFIX.top.txt/.h5 is read) or a top series file. Computes alpha of
x_top for every run and groups runs with equal T (or H): mean alpha, SD over runs
(alpha_run_sd), mean fit stderr, mean single-segment SD.
Writes DIR/sweep.tsv, DIR/sweep.json, DIR/sweep.h5 and DIR/alpha_vs_<T|H>.png
(DIR = --out, default sweep.analysis).

  --by T|H                     the swept parameter (required)
)"
                       "\n") +
           common_options;
  return "";
}

} // namespace sandpile
