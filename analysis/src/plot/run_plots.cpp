// The PNG figures of one run and of a sweep.
#include "plot/run_plots.hpp"

#include "fit/log_bins.hpp"
#include "plot/gnuplot.hpp"
#include "sweep/sweep.hpp"
#include "switching/binary_series.hpp"

#include <cmath>

#include <sandpile/series_schema.hpp>

namespace sandpile {

namespace {

// Spectrum points for display: raw if short, else log-bin averaged (100 per decade).
std::vector<std::vector<double>> display_spectrum(const Spectrum &s)
{
  std::vector<double> f(s.frequency.begin() + 1, s.frequency.end());
  std::vector<double> p(s.power.begin() + 1, s.power.end());
  if (f.size() <= 5000) return {f, p};
  std::vector<double> bf, bp;
  log_bin_average(f, p, 100, bf, bp);
  return {bf, bp};
}

std::vector<std::vector<double>> fitted_line(const SpectrumFit &fit)
{
  return {{fit.f_min, fit.f_max},
          {std::pow(10.0, fit.intercept) * std::pow(fit.f_min, fit.alpha),
           std::pow(10.0, fit.intercept) * std::pow(fit.f_max, fit.alpha)}};
}

std::string fmt(double v, int digits = 3)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Every k-th sample so a plot has at most `limit` points.
std::vector<std::vector<double>> thin(const std::vector<double> &t, const std::vector<double> &x,
                                      std::size_t limit)
{
  const std::size_t stride = std::max<std::size_t>(1, t.size() / limit);
  std::vector<double> tt, xx;
  for (std::size_t i = 0; i < t.size(); i += stride) {
    tt.push_back(t[i]);
    xx.push_back(x[i]);
  }
  return {tt, xx};
}

// Column names for gnuplot's enhanced text: x_top -> x_{top}, K_filtered -> K_{filtered}.
std::string label(const std::string &name)
{
  const auto u = name.find('_');
  if (u == std::string::npos) return name;
  return name.substr(0, u) + "_{" + name.substr(u + 1) + "}";
}

} // namespace

PlotJob spectrum_job(const SpectrumResult &x, const std::string &title, const std::string &path)
{
  PlotJob job;
  job.output_png = path;
  job.data = {display_spectrum(x.spectrum), fitted_line(x.fit)};
  job.script =
      "set logscale xy\nset format y '10^{%L}'\nset format x '10^{%L}'\n"
      "set xlabel 'f'\nset ylabel 'S(f)'\nset grid\nset key top right\n"
      "set title " +
      gnuplot_quote("Power spectrum of " + label(x.name) + "  " + title) +
      "\nplot $DATA0 using 1:2 with lines lc rgb '#1f77b4' title 'S(f)', "
      "$DATA1 using 1:2 with lines lw 3 lc rgb '#d62728' title " +
      gnuplot_quote("fit: alpha = " + fmt(x.fit.alpha) + " +- " + fmt(x.fit.alpha_stderr)) + "\n";
  return job;
}

void plot_spectrum(const SpectrumResult &x, const std::string &title, const std::string &path)
{
  render_plot(spectrum_job(x, title, path));
}

std::string run_title(const RunResults &r)
{
  std::string t;
  if (r.feed_interval) t += "T = " + fmt(*r.feed_interval, 3);
  if (r.drop_height) t += std::string(t.empty() ? "" : ", ") + "H = " + fmt(*r.drop_height, 3);
  return t;
}

std::vector<std::string> plot_run(const RunInput &in, const RunResults &r, const std::string &dir)
{
  std::vector<std::string> written;
  std::vector<PlotJob> jobs;
  const std::string title = run_title(r);
  if (in.top.rows() > 0 && !r.spectra.empty())
    jobs.push_back(spectrum_job(r.spectra.front(), title, dir + "/spectrum_x_top.png"));
  const SpectrumResult *kl = r.find(column_name(EnergyColumn::K_l)),
                       *kr = r.find(column_name(EnergyColumn::K_r));
  if (kl && kr) {
    PlotJob job;
    job.output_png = dir + "/spectrum_energy.png";
    auto lorentz = [](const SpectrumResult &s) {
      std::vector<double> f, p;
      const auto &l = *s.lorentzian;
      for (int k = 0; k <= 200; ++k) {
        const double v = l.f_min * std::pow(l.f_max / l.f_min, k / 200.0);
        f.push_back(v);
        p.push_back(l.amplitude / (1 + (v / l.corner_frequency) * (v / l.corner_frequency)));
      }
      return std::vector<std::vector<double>>{f, p};
    };
    job.data = {display_spectrum(kl->spectrum), display_spectrum(kr->spectrum), lorentz(*kl),
                lorentz(*kr)};
    job.script = "set logscale xy\nset format y '10^{%L}'\nset format x '10^{%L}'\n"
                 "set xlabel 'f'\nset ylabel 'S(f)'\nset grid\nset key bottom left\n"
                 "set title " +
                 gnuplot_quote("Spectra of K_l, K_r with Lorentzian fits  " + title) +
                 "\nplot $DATA0 using 1:2 with lines lc rgb '#1f77b4' title 'K_l', "
                 "$DATA1 using 1:2 with lines lc rgb '#2ca02c' title 'K_r', "
                 "$DATA2 using 1:2 with lines lw 2 dt 2 lc rgb '#000080' title " +
                 gnuplot_quote("K_l fit: f_c = " + fmt(kl->lorentzian->corner_frequency, 4)) +
                 ", $DATA3 using 1:2 with lines lw 2 dt 2 lc rgb '#006400' title " +
                 gnuplot_quote("K_r fit: f_c = " + fmt(kr->lorentzian->corner_frequency, 4)) + "\n";
    jobs.push_back(std::move(job));
  }
  const SpectrumResult *k = r.find("K"), *kf = r.find("K_filtered");
  if (k && kf && std::isfinite(k->fit.alpha)) { // no plot if K(t) never switches
    PlotJob job;
    job.output_png = dir + "/spectrum_K.png";
    job.data = {display_spectrum(k->spectrum), display_spectrum(kf->spectrum), fitted_line(k->fit),
                fitted_line(kf->fit)};
    job.script = "set logscale xy\nset format y '10^{%L}'\nset format x '10^{%L}'\n"
                 "set xlabel 'f'\nset ylabel 'S(f)'\nset grid\nset key bottom left\n"
                 "set title " +
                 gnuplot_quote("Spectra of the binarized K(t)  " + title) +
                 "\nplot $DATA0 using 1:2 with lines lc rgb '#1f77b4' title 'K(t)', "
                 "$DATA1 using 1:2 with lines lc rgb '#ff7f0e' title 'median-filtered K(t)', "
                 "$DATA2 using 1:2 with lines lw 3 lc rgb '#000080' title " +
                 gnuplot_quote("alpha_K = " + fmt(k->fit.alpha)) +
                 ", $DATA3 using 1:2 with lines lw 3 lc rgb '#8b4500' title " +
                 gnuplot_quote("alpha_K filtered = " + fmt(kf->fit.alpha)) + "\n";
    jobs.push_back(std::move(job));
  }
  if (in.top.rows() > 0) {
    PlotJob job;
    job.output_png = dir + "/timeseries.png";
    job.height = r.switching ? 800 : 500;
    const std::string xname = r.spectra.front().name;
    job.data = {thin(read_column(in.top, TopColumn::time), in.top.column(xname), 20000)};
    std::string script = "set grid\nset xlabel 't'\n";
    if (r.switching) {
      job.data.push_back(thin(r.switching->time, to_double(r.switching->K_filtered), 20000));
      script += "set multiplot layout 2,1 title " + gnuplot_quote(title) + "\n";
    } else {
      script += "set title " + gnuplot_quote(title) + "\n";
    }
    script += "set ylabel " + gnuplot_quote(label(xname)) +
              "\nplot $DATA0 using 1:2 with lines lc rgb "
              "'#1f77b4' notitle\n";
    if (r.switching)
      script += "set ylabel 'filtered K(t)'\nset yrange [-1.3:1.3]\nset ytics (-1, 1)\n"
                "plot $DATA1 using 1:2 with steps lc rgb '#d62728' notitle\nunset multiplot\n";
    job.script = script;
    jobs.push_back(std::move(job));
  }
  if (r.switching && !r.switching->waiting_times.empty()) {
    const auto &w = *r.switching;
    PlotJob job;
    job.output_png = dir + "/waiting_times.png";
    std::vector<double> c, d;
    for (std::size_t b = 0; b < w.density.bin_centre.size(); ++b)
      if (w.density.count[b] > 0) {
        c.push_back(w.density.bin_centre[b]);
        d.push_back(w.density.density[b]);
      }
    job.data = {{c, d}};
    std::string plots = "$DATA0 using 1:2 with points pt 7 ps 1.3 lc rgb '#1f77b4' title "
                        "'p(tau'') on log bins'";
    if (c.size() >= 2 && std::isfinite(w.density.D_lsq)) {
      // Least-squares line through the bins: log p = a + D log tau at the mean point.
      double mx = 0, my = 0;
      for (std::size_t i = 0; i < c.size(); ++i) {
        mx += std::log10(c[i]);
        my += std::log10(d[i]);
      }
      mx /= static_cast<double>(c.size());
      my /= static_cast<double>(c.size());
      job.data.push_back({{c.front(), c.back()},
                          {std::pow(10.0, my + w.density.D_lsq * (std::log10(c.front()) - mx)),
                           std::pow(10.0, my + w.density.D_lsq * (std::log10(c.back()) - mx))}});
      plots += ", $DATA1 using 1:2 with lines lw 2 lc rgb '#d62728' title " +
               gnuplot_quote("least squares: D = " + fmt(w.density.D_lsq, 2));
    }
    if (w.mle) {
      // Tail density scaled to the whole sample: (n_tail/n) (a-1)/x_min (tau/x_min)^-a.
      const double a = w.mle->exponent, xm = w.mle->x_min;
      const double frac =
          static_cast<double>(w.mle->n_tail) / static_cast<double>(w.waiting_times.size());
      const double hi = c.empty() ? xm * 10 : c.back();
      job.data.push_back(
          {{xm, hi}, {frac * (a - 1) / xm, frac * (a - 1) / xm * std::pow(hi / xm, -a)}});
      std::string label = "MLE: D = " + fmt(-a, 2) + ", tau_{min} = " + fmt(xm, 1);
      if (w.mle_bootstrap && std::isfinite(w.mle_bootstrap->p_value))
        label += ", KS p = " + fmt(w.mle_bootstrap->p_value, 3);
      plots += ", $DATA" + std::to_string(job.data.size() - 1) +
               " using 1:2 with lines lw 2 dt 2 lc rgb '#2ca02c' title " + gnuplot_quote(label);
    }
    job.script = "set logscale xy\nset format y '10^{%L}'\nset grid\nset xlabel \"tau' (filtered "
                 "K, median width " +
                 fmt(w.median_width, 0) +
                 ")\"\nset ylabel \"p(tau')\"\nset key top right\nset title " +
                 gnuplot_quote("Waiting times: " + std::to_string(w.waiting_times.size()) +
                               " intervals  " + title) +
                 "\nplot " + plots + "\n";
    jobs.push_back(std::move(job));
  }
  if (r.conditional) {
    const auto &c = *r.conditional;
    PlotJob job;
    job.output_png = dir + "/conditional.png";
    job.data = {{c.bin_centre, c.probability, c.stderr_}};
    job.script = "set grid\nset xlabel 'x_{top}'\nset ylabel 'P(K = -1 | x_{top})'\n"
                 "set yrange [0:1]\nset title " +
                 gnuplot_quote("P(K = -1 | x_{top})  " + title) +
                 "\nplot $DATA0 using 1:2:3 with yerrorbars pt 7 lc rgb '#1f77b4' notitle, "
                 "$DATA0 using 1:2 with lines lc rgb '#1f77b4' notitle\n";
    jobs.push_back(std::move(job));
  }
  render_plots(jobs);
  for (const auto &job : jobs) written.push_back(job.output_png);
  return written;
}

std::string plot_sweep(const std::vector<SweepRow> &rows, const std::string &by,
                       const std::string &dir)
{
  PlotJob job;
  job.output_png = dir + "/alpha_vs_" + by + ".png";
  std::vector<double> v, a, e;
  for (const auto &r : rows) {
    v.push_back(r.value);
    a.push_back(r.alpha_mean);
    e.push_back(r.runs > 1 ? r.alpha_run_sd : r.alpha_segment_sd);
  }
  job.data = {{v, a, e}};
  job.script = "set grid\nset xlabel " + gnuplot_quote(by) + "\nset ylabel 'alpha'\n" +
               (by == "T" ? "set logscale x\n" : "") + "set title " +
               gnuplot_quote("alpha against " + by +
                             " (error bars: SD over runs, or over segments for a "
                             "single run)") +
               "\nset offsets graph 0.05, graph 0.05, graph 0.1, graph 0.1\n"
               "plot $DATA0 using 1:2:3 with yerrorlines pt 7 lc rgb '#1f77b4' notitle\n";
  render_plot(job);
  return job.output_png;
}

} // namespace sandpile
