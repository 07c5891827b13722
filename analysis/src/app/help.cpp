// The --help texts of sandpile-analyze and of each subcommand.
#include "app/help.hpp"

#include "run/analysis_options.hpp"

namespace sandpile {

namespace {

// The options of every analysing command: their declarations' listing, then the outputs.
std::string common_options()
{
  return analysis_options_help() + R"(Output:
  --out DIR                    output directory (created if missing)
  --no-plots                   skip the PNG plots (gnuplot is then not needed)
)";
}

const char *frame_options =
    R"(
Picture options (snapshot and movie):
  --colour none|speed|energy   colour of the pile discs: one colour, the speed |v|, or the
                               kinetic energy m v^2/2 + I w^2/2, with a colour bar  [speed]
  --colour-max V               top of the colour bar (larger values get its last colour)
                                                         [0.5 for speed, 0.1 for energy]
  --strip-half-width W         the shaded strip |x| <= W that K_l and K_r leave out   [1]
  --ymax Y                     top of the picture  [highest disc centre + 2, at most
                               y_top + H + 2 (H = 20 if unknown); movie: the largest of
                               its frames]
  --floor-type TYPE            atom type of the fixed floor discs                   [1]
  --dt DT                      time per timestep, if the dump has no ITEM: TIME [0.001]
  --param KEY=VALUE            run parameter for the title (repeatable): T=2, H=20; without
                               them T and H come from the series beside the dump
                               (PREFIX.top.txt for PREFIX.dump), else they are left out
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
  avalanches FILE    avalanches of K_l + K_r of an energy series: each one's start and end,
                     the lifetime T_a, the quiet time T_c that causes the next, T_c/T_a
  archive PREFIX     a run's two series as a compact HDF5 archive (OUT.top.h5, OUT.energy.h5)
                     that `all OUT` analyses: what results/ keeps of every point
  recompute DUMP...  LAMMPS 'dump custom' files -> PREFIX.top.txt and PREFIX.energy.txt,
                     x_top, y_top, n_pile, K_l, K_r recomputed with the SPEC section 2 rules
  sweep RUN...       several runs (prefixes or top files): table alpha(T) or alpha(H) with the
                     spread over runs (--by T|H)
  snapshot DUMP...   one snapshot of a dump as a PNG: discs to scale, pile / in flight /
                     floor told apart, the top marked, coloured by speed or kinetic energy
  movie DUMP...      an MP4 of the dump's snapshots (ffmpeg), with x_top(t) (and the filtered
                     K(t) with --energy) in a strip under the pile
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
  sandpile-analyze snapshot runs/T2_H20.dump.gz --time 1500 --out pile.png
  sandpile-analyze movie runs/T2_H20.dump --every 2 --energy runs/T2_H20.energy.txt

Dumps may be gzip-compressed (LAMMPS 'dump custom/gz', or gzip): recognised by their first
bytes, read through zlib as they are parsed.
)";
}

// One help text per command, in the order of main_help's list. The function is long because it
// holds the texts themselves, each a raw literal a reader compares with the command's options at
// a glance; the shared options come from common_options() and frame_options, declared once.
std::string command_help(const std::string &command)
{
  if (command == "all")
    return std::string(R"(Usage: sandpile-analyze all PREFIX [options]
       sandpile-analyze all --top TOPFILE --energy ENERGYFILE [options]

Full analysis of one run: spectrum and alpha of x_top; spectra of K_l and K_r with
Lorentzian fits; K(t), its median filter, waiting times, p(tau'), D_lsq, D_mle with its KS
p-value and likelihood-ratio tests, alpha_K (before and after the filter), alpha + D;
P(K = -1 | x_top); the avalanches of K_l + K_r (T_a, T_c, as the avalanches command).
Writes DIR/analysis.h5, DIR/summary.json, DIR/spectrum_x_top.png, spectrum_energy.png,
spectrum_K.png, timeseries.png, waiting_times.png, conditional.png  (DIR = --out,
default PREFIX.analysis).

  --top FILE, --energy FILE    explicit series files instead of PREFIX.{top,energy}.{txt,h5}
  --column NAME                the top-location column                     [x_top]
)"
                       "\n") +
           common_options();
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
           common_options();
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
           common_options();
  if (command == "avalanches")
    return std::string(R"(Usage: sandpile-analyze avalanches ENERGYFILE [options]

Avalanches of the pile's kinetic energy E(t) = K_l + K_r: one starts at the first sample with
E above --avalanche-threshold after a quiet spell and ends at the first sample below
--avalanche-end-fraction times it; quiet spells shorter than --avalanche-merge-gap do not end
it; an avalanche cut by the start or the end of the series is not counted. T_a = its lifetime
(end - start), T_c = the quiet time from its end to the next one's start. Mean, standard
error, SD, median, max and MLE power-law tail of both, T_c/T_a with its error. The means
and T_c/T_a also get a block error: the series is cut into --segments equal blocks (an event
belongs to the block its start lies in) and the delete-one-block jackknife gives the error,
which, unlike SD/sqrt(n), sees the correlation between successive events.
Writes DIR/avalanches.txt (start end T_a peak work, one row per avalanche) and
DIR/avalanches.json (DIR = --out, default ENERGYFILE.avalanches).
)"
                       "\n") +
           common_options();
  if (command == "archive")
    return R"(Usage: sandpile-analyze archive PREFIX --out OUTPREFIX [--energy-bits B] [--energy-floor N]
                                [--energy-columns K]
       sandpile-analyze archive --top TOPFILE --energy ENERGYFILE --out OUTPREFIX

Writes a run's top and energy series as OUTPREFIX.top.h5 and OUTPREFIX.energy.h5: the HDF5
series format every command reads (and any HDF5 reader: each column comes back as doubles),
chunked, with HDF5's shuffle and deflate filters, each column kept as compactly as the
analysis allows:
  time                        float64            exact
  n_pile, top_id, n_removed   int32              exact (each value checked to be an integer)
  x_top, y_top                float32            relative error <= 6e-8
  K_l, K_r                    float32, B bits,   to the nearest multiple of the step
                              floor step F       max(2^(E-B), F) of a value 2^E..2^(E+1):
                                                 relative error <= 2^-(B+1) above 2^B F,
                                                 at most F/2 below (B = 12, F = 2^-19:
                                                 1.2e-4 above 0.0078, 9.5e-7 below)
  K                           int8               exact (--energy-columns K)
  other columns               float64            exact
K(t) (+1 where K_l < K_r) stays exact: in a row where rounding would make K_l and K_r equal,
the larger is raised by one step (its error then <= 5/2 of its step). With --energy-floor
none, K_l and K_r keep the relative bound down to float32's smallest normal value, and such
a row keeps 23 bits instead.
The root attribute 'archive' says so in the file. Both files are read back and every value
checked against its bound before they take their names, both or neither. Prints each file's
size beside its source's and the largest relative error found per column (of K_l and K_r,
above 2^B F, and the largest absolute error below).
`sandpile-analyze all OUTPREFIX` then analyses the archive; docs/archive.md shows that the
reductions change no number the report prints.

  --top FILE, --energy FILE    explicit series files instead of PREFIX.{top,energy}.{txt,h5}
  --out OUTPREFIX              where to write (required)
  --energy-bits B              mantissa bits kept of K_l and K_r, 1 to 23        [12]
  --energy-floor N             the floor step F = 2^N of K_l and K_r, N = -126 to 0,
                               or none                                          [-19]
  --energy-columns C           K_l,K_r: the energies; K: K(t) alone, +1 where K_l < K_r,
                               else -1, in their place (a switching archive, a
                               twentieth of the size or less: `all` gives the switching
                               statistics, the spectra of x_top, K and filtered K and
                               P(K = -1 | x_top), and no K_l, K_r spectra or avalanches)
                                                                                [K_l,K_r]
)";
  if (command == "recompute")
    return R"(Usage: sandpile-analyze recompute DUMP... --prefix PREFIX [options]

Reads LAMMPS 'dump custom' text files, plain or gzip-compressed (several snapshots per
file, several files in time order; columns from the ITEM: ATOMS header: id type x y vx vy
omegaz radius|diameter [mass]) and recomputes for every snapshot, with the rules of SPEC section 2 (the same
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
  if (command == "snapshot")
    return std::string(R"(Usage: sandpile-analyze snapshot DUMP... [--step N | --time T] [options]

Draws one snapshot of LAMMPS 'dump custom' files (either engine writes them; plain or
gzip; several files in time order; columns by name: id type x y vx vy omegaz
radius|diameter [mass]) as a PNG. Every disc is drawn to scale with equal axes; with the
pile rule of SPEC section 2 (the engines' code) floor discs (grey), pile discs (touching
another disc, floor included), discs in flight (blue) and the top (ringed, marked by a
triangle) are told apart; the central strip |x| <= W is shaded. The title gives t, the
timestep, T, H, x_top and the disc counts. The picture shows x in [-42, 42] and y from -1
to the highest disc + 2, at most y_top + H + 2 (a disc shot higher is counted in the title).

  --step N                     the snapshot at timestep N
  --time T                     the snapshot at time T (within 1e-6 max(1, |T|))
                               (neither: the last snapshot)
  --out FILE                   the PNG (its directory is created if missing)
                                                                [DUMP without .gz + .png]
  --size WxH                   picture size in pixels                         [1600x600]
)") + frame_options;
  if (command == "movie")
    return std::string(R"(Usage: sandpile-analyze movie DUMP... [options]

Makes an MP4 (H.264, yuv420p) of the snapshots of LAMMPS dump files (plain or gzip,
several files in time order): every K-th snapshot becomes a frame drawn like 'snapshot',
with a strip under the pile that shows x_top(t) up to the frame's time, recomputed from the
dump with the rules 'recompute' uses, and with --energy the median-filtered K(t) (K = +1 if
K_l < K_r, else -1; the switching analysis' filter), so the switching between the left and
right modes can be followed. Frames are rendered by gnuplot into a temporary directory
($TMPDIR or /tmp; removed afterwards) and encoded by ffmpeg (Debian package ffmpeg; or the
SANDPILE_FFMPEG environment variable); the movie is written under a temporary name and
renamed when complete.

  --every K                    one frame per K snapshots (snapshots 1, K+1, 2K+1, ...)  [1]
  --fps F                      frames per second of the movie                      [25]
  --energy FILE                energy series of the run (time K_l K_r): filtered K(t) in
                               the strip
  --median-width W             filter width of K(t), time units                     [60]
  --progress                   progress on stderr also when it is not a terminal (one
                               line per 5% of the frames) [a line updated in place, only
                               if stderr is a terminal]
  --out FILE                   the MP4 (its directory is created if missing)
                                                                [DUMP without .gz + .mp4]
  --size WxH                   frame size in pixels, both even               [1600x800]
)") + frame_options;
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
           common_options();
  return "";
}

} // namespace sandpile
