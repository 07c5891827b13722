// PNG plots through gnuplot (Debian gnuplot-nox, pngcairo terminal). Each plot writes its data
// and script to hidden temporary files next to the output, runs `gnuplot` (found on PATH, or
// the SANDPILE_GNUPLOT environment variable), renders to a temporary PNG and renames it into
// place; the temporaries are removed. A failure throws PlotError with gnuplot's own message.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace sandpile {

class PlotError : public std::runtime_error {
public:
  using runtime_error::runtime_error;
};

// One gnuplot job: `data` holds named blocks of whitespace-separated columns; `script` refers
// to block k as the file '$DATA<k>' (the placeholder is replaced by the temporary file name)
// and must not set the terminal or output.
struct PlotJob {
  std::string output_png;
  std::string script;
  std::vector<std::vector<std::vector<double>>> data; // data[k][column][row]
  int width = 900, height = 600;
};

void render_plot(const PlotJob &job);
// All jobs in one gnuplot process; nothing is renamed into place unless all succeed.
void render_plots(const std::vector<PlotJob> &jobs);

// Quote a string for a gnuplot script ('...' with ' doubled).
std::string gnuplot_quote(const std::string &s);

} // namespace sandpile
