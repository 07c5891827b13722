// A movie of the pile from LAMMPS dumps (`sandpile-analyze movie`): every `every`-th snapshot
// becomes a frame (pile_frame.hpp), with a strip under the pile showing x_top(t) up to the
// frame's time, recomputed from the dump itself with the rules `recompute` uses, and, with an
// energy series, the median-filtered K(t) of the switching analysis, so the switching between
// the left and right modes can be followed. Frames are rendered by one gnuplot process into a
// temporary directory (removed afterwards) and encoded by ffmpeg (libx264, yuv420p); the movie
// is written under a temporary name and renamed when complete.
#pragma once

#include "plot/pile_frame.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace sandpile {

class MovieError : public std::runtime_error {
public:
  using runtime_error::runtime_error;
};

struct MovieOptions {
  PileFrameOptions frame; // y_max 0: the highest disc of the whole dump + 2
  PileFrameLabel label;   // T and H (the time is each frame's)
  std::size_t every = 1;  // one frame per `every` snapshots (snapshots 0, every, 2 every, ...)
  double fps = 25;        // frames per second of the movie
  int width = 1600, height = 800;
  double timestep_size = 1e-3; // for dumps without ITEM: TIME
  int floor_type = 1;
  std::string energy_path;          // energy series (time K_l K_r): filtered K(t) in the strip
  double median_width = 60;         // filter width of K(t), time units
  bool progress = false;            // a progress line on stderr while frames render
  bool progress_on_terminal = true; // '\r'-updated line (else one line per frame)
};

struct MovieSummary {
  std::size_t snapshots = 0, frames = 0;
  double first_time = 0, last_time = 0;
  std::size_t bytes = 0; // of the movie file
};

// Throws MovieError if ffmpeg is missing (before anything is read) or fails, DumpError for a
// bad dump, SeriesError for a bad energy series, PlotError if gnuplot fails.
MovieSummary make_pile_movie(const std::vector<std::string> &dumps, const std::string &output,
                             const MovieOptions &options);

// The ffmpeg that make_pile_movie runs: SANDPILE_FFMPEG or `ffmpeg` on PATH.
std::string ffmpeg_program();

} // namespace sandpile
