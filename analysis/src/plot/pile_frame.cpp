// One picture of the pile from a dump snapshot, every disc to scale.
#include "plot/pile_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sandpile {

namespace {

std::string num(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// The value a pile disc is coloured by.
double colour_value(const DiscState &s, std::size_t i, DiscColouring c)
{
  if (c == DiscColouring::kinetic_energy) return kinetic_energy(s, i);
  return std::hypot(s.vx[i], s.vy[i]);
}

} // namespace

std::string gnuplot_colour(unsigned rgb)
{
  char buf[16];
  std::snprintf(buf, sizeof buf, "'#%06x'", rgb & 0xffffffu);
  return buf;
}

std::optional<DiscColouring> parse_disc_colouring(const std::string &name)
{
  if (name == "none") return DiscColouring::none;
  if (name == "speed") return DiscColouring::speed;
  if (name == "energy") return DiscColouring::kinetic_energy;
  return std::nullopt;
}

PileFrameDiscs classify_discs(const DiscState &discs)
{
  const std::vector<char> in_pile = pile_membership(discs);
  const PileObservables obs = pile_observables(discs, in_pile);
  PileFrameDiscs d;
  d.x_top = obs.x_top;
  d.y_top = obs.y_top;
  d.highest = discs.x.empty() ? 0.0 : -1e300;
  for (std::size_t i = 0; i < discs.x.size(); ++i) {
    const bool fixed = !discs.fixed.empty() && discs.fixed[i];
    (fixed ? d.floor : in_pile[i] ? d.pile : d.in_flight).push_back(i);
    d.highest = std::max(d.highest, discs.y[i]);
    const long id = discs.id.empty() ? static_cast<long>(i) + 1 : discs.id[i];
    if (obs.n_pile > 0 && in_pile[i] && id == obs.top_id) d.top = i;
  }
  return d;
}

double frame_y_max(const PileFrameDiscs &d, const PileFrameOptions &options,
                   std::optional<double> drop_height)
{
  if (options.y_max > 0) return options.y_max;
  const double release = d.y_top + drop_height.value_or(20.0) + 2.0;
  return std::max(4.0, std::min(d.highest + 2.0, release));
}

void add_pile_plot(PlotJob &job, const DiscState &s, const PileFrameDiscs &d,
                   const PileFrameLabel &label, const PileFrameOptions &o,
                   std::optional<CanvasArea> area)
{
  const double y_max = frame_y_max(d, o, label.drop_height);
  std::size_t above = 0; // discs whose centre is above the picture
  for (std::size_t i = 0; i < s.y.size(); ++i) above += s.y[i] > y_max ? 1 : 0;
  auto block = [&](const std::vector<std::size_t> &which, bool with_value) {
    std::vector<std::vector<double>> b(with_value ? 4 : 3);
    for (std::size_t i : which) {
      b[0].push_back(s.x[i]);
      b[1].push_back(s.y[i]);
      b[2].push_back(s.radius[i]);
      if (with_value) b[3].push_back(colour_value(s, i, o.colouring));
    }
    job.data.push_back(std::move(b));
    return "$DATA" + std::to_string(job.data.size() - 1);
  };
  const bool coloured = o.colouring != DiscColouring::none;
  const std::string floor = block(d.floor, false);
  const std::string pile = block(d.pile, coloured);
  const std::string flight = block(d.in_flight, false);
  std::string ring, marker;
  if (d.top) {
    const double r = s.radius[*d.top];
    job.data.push_back({{d.x_top}, {d.y_top}, {r + 0.2}});
    ring = "$DATA" + std::to_string(job.data.size() - 1);
    job.data.push_back({{d.x_top}, {d.y_top + r + 0.9}});
    marker = "$DATA" + std::to_string(job.data.size() - 1);
  }

  std::string t;
  if (area)
    t +=
        "set origin 0," + num(area->origin_y) + "\nset size ratio -1 1," + num(area->height) + "\n";
  else
    t += "set size ratio -1\n";
  t += "set xrange [" + num(o.x_min) + ":" + num(o.x_max) + "]\nset yrange [-1:" + num(y_max) +
       "]\nset xtics 10 nomirror\nset mxtics 2\nset ytics 5 nomirror\nset xlabel 'x'\n"
       "set ylabel 'y'\nset key top left samplen 1.5 spacing 1.1\n";
  // The strip |x| <= w left out of K_l and K_r.
  const double w = o.strip_half_width;
  t += "set object 1 rect from " + num(-w) + ",-1 to " + num(w) + "," + num(y_max) +
       " behind fillcolor rgb " + gnuplot_colour(frame_colours::strip) +
       " fillstyle solid 1.0 noborder\n";
  std::string title = "t = " + num(label.time) + " (step " + std::to_string(label.timestep) + ")";
  if (label.feed_interval) title += "    T = " + num(*label.feed_interval);
  if (label.drop_height) title += "    H = " + num(*label.drop_height);
  char x_top[32];
  std::snprintf(x_top, sizeof x_top, "%.2f", d.x_top);
  title += d.top ? std::string("    x_{top} = ") + x_top : std::string("    no pile");
  title += "    pile " + std::to_string(d.pile.size()) + " discs, " +
           std::to_string(d.in_flight.size()) + " in flight";
  if (above) title += " (" + std::to_string(above) + " above the picture)";
  t += "set title " + gnuplot_quote(title) + "\n";
  t += "set style fill solid 1.0 border lc rgb '#3a3a3a'\n";
  if (coloured) {
    const bool speed = o.colouring == DiscColouring::speed;
    const double cmax = o.colour_max > 0 ? o.colour_max : speed ? 0.5 : 0.1;
    t += "set palette defined (0 " + gnuplot_colour(frame_colours::palette_low) +
         ", 1 '#f0b650', 2 " + "'#d9512c', 3 " + gnuplot_colour(frame_colours::palette_high) +
         ")\nset cbrange [0:" + num(cmax) + "]\nset cblabel " +
         gnuplot_quote(speed ? "speed |v| of pile discs  [(g d)^{1/2}]"
                             : "kinetic energy of pile discs  [m g d]") +
         "\nset colorbox\n";
  } else {
    t += "unset colorbox\n";
  }
  std::vector<std::string> clauses;
  if (!d.floor.empty())
    clauses.push_back(floor + " using 1:2:3 with circles lc rgb " +
                      gnuplot_colour(frame_colours::floor) + " title 'floor'");
  if (!d.pile.empty())
    clauses.push_back(
        pile +
        (coloured ? " using 1:2:3:4 with circles lc palette"
                  : " using 1:2:3 with circles lc rgb " + gnuplot_colour(frame_colours::pile)) +
        " title 'pile'");
  if (!d.in_flight.empty())
    clauses.push_back(flight + " using 1:2:3 with circles lc rgb " +
                      gnuplot_colour(frame_colours::in_flight) + " title 'in flight'");
  if (d.top) {
    clauses.push_back(ring + " using 1:2:3 with circles fillstyle empty border lc rgb " +
                      gnuplot_colour(frame_colours::top_marker) + " lw 3 notitle");
    clauses.push_back(marker + " using 1:2 with points pt 11 ps 2.5 lc rgb " +
                      gnuplot_colour(frame_colours::top_marker) + " title 'top'");
  }
  if (clauses.empty()) clauses.push_back("-1e9 notitle"); // no discs at all: axes only
  t += "plot ";
  for (std::size_t k = 0; k < clauses.size(); ++k) t += (k ? ", \\\n     " : "") + clauses[k];
  t += "\n";
  if (area) t += "unset object 1\nunset colorbox\nunset title\nunset key\n";
  job.script += t;
}

PlotJob pile_snapshot_job(const DiscState &discs, const PileFrameLabel &label,
                          const PileFrameOptions &options, const std::string &output_png, int width,
                          int height)
{
  PlotJob job;
  job.output_png = output_png;
  job.width = width;
  job.height = height;
  add_pile_plot(job, discs, classify_discs(discs), label, options);
  return job;
}

} // namespace sandpile
