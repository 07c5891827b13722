// One picture of the pile from a dump snapshot (`sandpile-analyze snapshot`, and the frames of
// `movie`). Every disc is drawn to scale: gnuplot `with circles` takes the radius in x-axis
// units and `set size ratio -1` makes the axes equal, so a disc of diameter 0.9 is 0.9 floor
// discs wide. The discs are told apart with the pile rule of sandpile::pile (SPEC section 2):
// floor discs (fixed), pile discs (touching another disc, floor included; coloured by speed or
// kinetic energy with a colour bar, or one colour), discs in flight (touching nothing), and the
// top (the highest pile disc) is ringed and marked by a triangle above it. The central strip
// |x| <= w that K_l and K_r leave out is shaded.
#pragma once

#include "plot/gnuplot.hpp"

#include <sandpile/pile.hpp>

#include <optional>
#include <string>

namespace sandpile {

enum class DiscColouring { none, speed, kinetic_energy };

// "none", "speed", "energy"; nullopt for anything else.
std::optional<DiscColouring> parse_disc_colouring(const std::string &name);

// The colours of a frame (0xRRGGBB), also what the tests look for in the picture.
namespace frame_colours {
constexpr unsigned floor = 0x8c8c8c;
constexpr unsigned pile = 0xe3b866; // pile discs without colouring
constexpr unsigned in_flight = 0x3d8fd1;
constexpr unsigned top_marker = 0xc2188b;
constexpr unsigned strip = 0xdde8f3;
constexpr unsigned palette_low = 0xf6e7c1;  // colour bar: at rest ...
constexpr unsigned palette_high = 0x6b0f1a; // ... and at (or above) the bar's maximum
} // namespace frame_colours

// A colour for a gnuplot script: '#rrggbb' (quoted).
std::string gnuplot_colour(unsigned rgb);

struct PileFrameOptions {
  DiscColouring colouring = DiscColouring::speed;
  double colour_max = 0;       // top of the colour bar; 0: 0.5 for speed, 0.1 for energy
  double strip_half_width = 1; // w of the shaded strip |x| <= w
  double x_min = -42, x_max = 42;
  double y_max = 0; // top of the picture; 0: the highest disc centre + 2
};

// What the title says: time, timestep, T and H when they are known.
struct PileFrameLabel {
  double time = 0;
  long timestep = 0;
  std::optional<double> feed_interval, drop_height;
};

// The pile's discs, split by the pile rule.
struct PileFrameDiscs {
  std::vector<std::size_t> floor, pile, in_flight; // indices into the DiscState
  std::optional<std::size_t> top;                  // the top disc (a pile disc), if any
  double x_top = 0, y_top = 0;
  double highest = 0; // highest disc centre (any disc)
};
PileFrameDiscs classify_discs(const DiscState &discs);

// The top of the picture for these discs: options.y_max if set, else the highest disc centre
// + 2, but at most y_top + H + 2 (H = 20 if unknown: a fed disc is released at y_top + H, so
// only a disc shot up from the pile is higher; it is left out and counted in the title), and
// at least 4, so an empty floor still has room.
double frame_y_max(const PileFrameDiscs &d, const PileFrameOptions &options,
                   std::optional<double> drop_height);

// Appends the pile plot (its data blocks and commands) to `job`, whose size and output the
// caller sets; with `multiplot_area` the plot fills that part of the canvas (origin_y, height
// as fractions) for a picture with more panels.
struct CanvasArea {
  double origin_y = 0, height = 1;
};
void add_pile_plot(PlotJob &job, const DiscState &discs, const PileFrameDiscs &classified,
                   const PileFrameLabel &label, const PileFrameOptions &options,
                   std::optional<CanvasArea> multiplot_area = std::nullopt);

// The whole snapshot picture.
PlotJob pile_snapshot_job(const DiscState &discs, const PileFrameLabel &label,
                          const PileFrameOptions &options, const std::string &output_png, int width,
                          int height);

} // namespace sandpile
