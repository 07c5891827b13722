// `sandpile-analyze snapshot` and `movie`: a hand-built dump with discs at known positions (two
// pile discs stacked on the floor, one resting on the floor elsewhere, one in flight) is drawn,
// the PNG is decoded with libpng and the pixels at the known disc centres must have the colours
// of their kind; the top is marked and only the top; the strip |x| <= w is shaded. The picture's
// scale and origin are found from the floor itself (80 discs of diameter 1 centred at
// x = -39.5 .. 39.5, y = 0), so the test does not depend on gnuplot's margins. The movie of a
// few snapshots has the number of frames ffprobe counts, and leaves no temporary files.
#include "io/dump_sequence.hpp"
#include "io/lammps_dump.hpp"
#include "plot/pile_frame.hpp"

#include "run_analyze.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstring>
#include <filesystem>

using namespace sandpile;
using sandpile::test::fresh_dir;
using sandpile::test::run_analyze;
using sandpile::test::slurp_file;
using sandpile::test::write_text;
namespace fs = std::filesystem;

namespace {

struct Disc {
  long id, type;
  double x, y, vx, vy, radius;
};

// The discs of the test picture: the floor (type 1); disc 101 right above the floor disc at
// x = -10.5 (centre distance 0.9 < 0.5 + 0.45); disc 102 on it (0.85 < 0.9), the top; disc 103
// on the floor disc at x = 15.5, moving at speed 2; disc 104 touching nothing, in flight.
// `lift` raises 102 and 104 (102 leaves the pile once lift >= 0.05).
std::vector<Disc> test_discs(double lift = 0)
{
  std::vector<Disc> d;
  for (int i = 0; i < 80; ++i) d.push_back({i + 1, 1, -39.5 + i, 0, 0, 0, 0.5});
  d.push_back({101, 2, -10.5, 0.9, 0, 0, 0.45});
  d.push_back({102, 2, -10.5, 1.75 + lift, 0, 0, 0.45});
  d.push_back({103, 2, 15.5, 0.9, 2.0, 0, 0.45});
  d.push_back({104, 2, 0.0, 12.0 + lift, 0, -3, 0.45});
  return d;
}

std::string snapshot_text(long step, const std::vector<Disc> &discs)
{
  std::string s = "ITEM: TIMESTEP\n" + std::to_string(step) + "\nITEM: NUMBER OF ATOMS\n" +
                  std::to_string(discs.size()) +
                  "\nITEM: BOX BOUNDS mm mm pp\n-45 45\n-3 30\n-0.5 0.5\n"
                  "ITEM: ATOMS id type x y vx vy omegaz radius mass\n";
  char line[200];
  for (const auto &d : discs) {
    std::snprintf(line, sizeof line, "%ld %ld %.10g %.10g %.10g %.10g 0 %.10g %.10g\n", d.id,
                  d.type, d.x, d.y, d.vx, d.vy, d.radius, 4 * d.radius * d.radius);
    s += line;
  }
  return s;
}

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  unsigned at(int x, int y) const
  {
    if (x < 0 || y < 0 || x >= width || y >= height) return 0xffffffffu;
    const auto *p = &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
    return (unsigned(p[0]) << 16) | (unsigned(p[1]) << 8) | p[2];
  }
};

Image read_png(const std::string &path)
{
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  Image out;
  if (!png_image_begin_read_from_file(&img, path.c_str())) {
    ADD_FAILURE() << path << ": " << img.message;
    return out;
  }
  img.format = PNG_FORMAT_RGB;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.rgb.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.rgb.data(), 0, nullptr))
    ADD_FAILURE() << path << ": " << img.message;
  return out;
}

bool close_to(unsigned a, unsigned b, int tolerance = 6)
{
  for (int shift : {16, 8, 0})
    if (std::abs(int((a >> shift) & 0xff) - int((b >> shift) & 0xff)) > tolerance) return false;
  return true;
}

std::string hex(unsigned c)
{
  char b[16];
  std::snprintf(b, sizeof b, "#%06x", c);
  return b;
}

// Pixel coordinates of a point in floor units, found from the floor discs in the picture.
struct Frame {
  double x0 = 0, y0 = 0, scale = 0; // pixel of (0, 0), pixels per unit
  int px(double x) const { return static_cast<int>(std::lround(x0 + scale * x)); }
  int py(double y) const { return static_cast<int>(std::lround(y0 - scale * y)); }
};

Frame find_floor(const Image &img)
{
  Frame f;
  // The row crossing the most floor-coloured pixels runs through the floor discs' centres.
  int best_row = -1, best = 0;
  for (int y = 0; y < img.height; ++y) {
    int n = 0;
    for (int x = 0; x < img.width; ++x) n += img.at(x, y) == frame_colours::floor;
    if (n > best) best = n, best_row = y;
  }
  // Its runs of floor colour are the 80 disc interiors (their borders separate them).
  std::vector<double> mids;
  for (int x = 0; x < img.width;) {
    if (img.at(x, best_row) != frame_colours::floor) {
      ++x;
      continue;
    }
    const int start = x;
    while (x < img.width && img.at(x, best_row) == frame_colours::floor) ++x;
    mids.push_back(0.5 * (start + x - 1));
  }
  EXPECT_EQ(mids.size(), 80u) << "floor discs found in row " << best_row;
  if (mids.size() < 2) return f;
  f.scale = (mids.back() - mids.front()) / 79.0;
  f.x0 = mids.front() + 39.5 * f.scale;
  // Vertical extent of the floor disc at x = 30.5 (nothing else is near it).
  const int column = static_cast<int>(std::lround(f.x0 + 30.5 * f.scale));
  int top = best_row, bottom = best_row;
  while (img.at(column, top - 1) == frame_colours::floor) --top;
  while (img.at(column, bottom + 1) == frame_colours::floor) ++bottom;
  f.y0 = 0.5 * (top + bottom);
  return f;
}

// The pixel at (x, y) has `colour`; with `search` 1, one of the 3 x 3 pixels around it (for
// thin lines, whose antialiased edges fall either side of a pixel).
void expect_colour(const Image &img, const Frame &f, double x, double y, unsigned colour,
                   const std::string &what, int search = 0)
{
  unsigned got = img.at(f.px(x), f.py(y));
  for (int dy = -search; dy <= search; ++dy)
    for (int dx = -search; dx <= search; ++dx)
      if (close_to(img.at(f.px(x) + dx, f.py(y) + dy), colour))
        got = img.at(f.px(x) + dx, f.py(y) + dy);
  EXPECT_TRUE(close_to(got, colour))
      << what << " at (" << x << ", " << y << ") = pixel (" << f.px(x) << ", " << f.py(y)
      << "): " << hex(got) << ", expected " << hex(colour);
}

} // namespace

TEST(Snapshot, DiscsAreDrawnWhereTheyAreWithTheColourOfTheirKind)
{
  const std::string dir = fresh_dir();
  write_text(dir + "/run.dump", snapshot_text(1500, test_discs()));
  const auto r = run_analyze(dir, "snapshot '" + dir + "/run.dump' --colour none --out '" + dir +
                                      "/pile.png' --param T=2 --param H=20");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("80 floor, 3 pile, 1 in flight"), std::string::npos) << r.out;
  const Image img = read_png(dir + "/pile.png");
  ASSERT_EQ(img.width, 1600);
  ASSERT_EQ(img.height, 600);
  const Frame f = find_floor(img);
  // The floor spans 80 units of an 84-unit x range over most of the 1600 pixels.
  EXPECT_GT(f.scale, 12.0);
  EXPECT_LT(f.scale, 19.1);
  expect_colour(img, f, 30.5, 0, frame_colours::floor, "floor disc");
  expect_colour(img, f, -10.5, 0.9, frame_colours::pile, "pile disc on the floor");
  expect_colour(img, f, -10.5, 1.75, frame_colours::pile, "top disc");
  expect_colour(img, f, 15.5, 0.9, frame_colours::pile, "pile disc resting elsewhere");
  expect_colour(img, f, 0.0, 12.0, frame_colours::in_flight, "disc in flight");
  // Drawn to scale: 0.3 radii from the centre is inside the disc, 1.4 radii is outside.
  expect_colour(img, f, 0.0 + 0.3 * 0.45, 12.0, frame_colours::in_flight, "disc in flight");
  expect_colour(img, f, 0.0 + 1.4 * 0.45, 12.0, frame_colours::strip, "strip next to it");
  expect_colour(img, f, 15.5 - 0.6 * 0.45, 0.9 + 0.6 * 0.45, frame_colours::pile, "disc 103");
  expect_colour(img, f, 15.5 + 1.6 * 0.45, 0.9 + 0.6 * 0.45, 0xffffff, "beside disc 103");
  // The top is ringed (radius r + 0.2) and has a triangle above it; the other discs do not.
  expect_colour(img, f, -10.5 - 0.65, 1.75, frame_colours::top_marker, "ring left of the top", 1);
  expect_colour(img, f, -10.5 + 0.65, 1.75, frame_colours::top_marker, "ring right of the top", 1);
  expect_colour(img, f, -10.5, 1.75 + 0.45 + 0.9, frame_colours::top_marker, "triangle");
  expect_colour(img, f, 15.5 + 0.65, 0.9, 0xffffff, "no ring around disc 103");
  expect_colour(img, f, 15.5, 0.9 + 0.45 + 0.9, 0xffffff, "no triangle above disc 103");
  // The strip |x| <= 1 is shaded from the bottom to the top of the picture; outside it is not.
  expect_colour(img, f, 0.0, 6.0, frame_colours::strip, "strip");
  expect_colour(img, f, 0.9, 13.0, frame_colours::strip, "strip");
  expect_colour(img, f, 1.2, 6.0, 0xffffff, "outside the strip");
  expect_colour(img, f, -5.0, 6.0, 0xffffff, "outside the strip");
  EXPECT_EQ(sandpile::test::count_hidden(dir), 0);
}

TEST(Snapshot, PileDiscsColouredBySpeedWithAColourBar)
{
  const std::string dir = fresh_dir();
  write_text(dir + "/run.dump", snapshot_text(1500, test_discs()));
  // Default: --colour speed, bar from 0 to 0.5: disc 101 at rest gets the bar's first colour,
  // disc 103 (speed 2) its last; discs in flight keep their colour.
  const auto r = run_analyze(dir, "snapshot '" + dir + "/run.dump' --out '" + dir +
                                      "/speed.png' --size 1200x500");
  ASSERT_EQ(r.status, 0) << r.err;
  const Image img = read_png(dir + "/speed.png");
  ASSERT_EQ(img.width, 1200);
  const Frame f = find_floor(img);
  expect_colour(img, f, -10.5, 0.9, frame_colours::palette_low, "disc at rest");
  expect_colour(img, f, 15.5, 0.9, frame_colours::palette_high, "fast disc");
  expect_colour(img, f, 0.0, 12.0, frame_colours::in_flight, "disc in flight");
  // The colour bar, right of the plot, holds both ends of the palette.
  int low = 0, high = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = f.px(42.5); x < img.width; ++x) {
      low += close_to(img.at(x, y), frame_colours::palette_low, 8);
      high += close_to(img.at(x, y), frame_colours::palette_high, 8);
    }
  EXPECT_GT(low, 10);
  EXPECT_GT(high, 10);
}

TEST(Snapshot, TitleAndPictureHeight)
{
  // The script of the picture: t, T, H and x_top in the title, y from -1 to the highest disc
  // + 2 (14 here), equal axes.
  DumpSnapshot snap;
  const std::string dir = fresh_dir();
  write_text(dir + "/run.dump", snapshot_text(1500, test_discs()));
  DumpReader reader(dir + "/run.dump");
  ASSERT_TRUE(reader.next(snap));
  PileFrameLabel label;
  label.time = 1.5;
  label.timestep = 1500;
  label.feed_interval = 2;
  label.drop_height = 20;
  const PlotJob job = pile_snapshot_job(snap.discs, label, {}, dir + "/p.png", 1600, 600);
  for (const char *part : {"t = 1.5 (step 1500)", "T = 2", "H = 20", "x_{top} = -10.50",
                           "pile 3 discs, 1 in flight", "set yrange [-1:14]", "set size ratio -1"})
    EXPECT_NE(job.script.find(part), std::string::npos) << part << "\n" << job.script;
  // Without T and H the title leaves them out. A disc shot higher than y_top + H + 2 is left out
  // of the picture and counted.
  label.feed_interval.reset();
  snap.discs.y.back() = 40;
  const PlotJob high = pile_snapshot_job(snap.discs, label, {}, dir + "/p.png", 1600, 600);
  EXPECT_EQ(high.script.find("T = "), std::string::npos);
  EXPECT_NE(high.script.find("set yrange [-1:23.75]"), std::string::npos) << high.script;
  EXPECT_NE(high.script.find("(1 above the picture)"), std::string::npos);
}

TEST(Snapshot, ChoosesTheSnapshotAndTheSeriesBesideTheDump)
{
  const std::string dir = fresh_dir();
  write_text(dir + "/run.dump", snapshot_text(1000, test_discs()) +
                                    snapshot_text(2000, test_discs(0.5)) +
                                    snapshot_text(3000, test_discs(1.0)));
  SnapshotChoice choice;
  EXPECT_EQ(choose_snapshot({dir + "/run.dump"}, choice).snapshot.timestep, 3000); // the last
  choice.timestep = 2000;
  const ChosenSnapshot by_step = choose_snapshot({dir + "/run.dump"}, choice);
  EXPECT_EQ(by_step.index, 1u);
  EXPECT_EQ(by_step.snapshot.discs.y[81], 1.75 + 0.5);
  choice.timestep.reset();
  choice.time = 1.0; // timestep 1000 x dt 0.001
  EXPECT_EQ(choose_snapshot({dir + "/run.dump"}, choice).snapshot.timestep, 1000);
  EXPECT_EQ(neighbour_series_path(dir + "/run.dump"), "");
  write_text(dir + "/run.top.txt", "# T: 5\n# H: 30\n# time x_top\n0 0\n1 0\n");
  EXPECT_EQ(neighbour_series_path(dir + "/run.dump"), dir + "/run.top.txt");
  EXPECT_EQ(neighbour_series_path(dir + "/run.dump.gz"), dir + "/run.top.txt");
  EXPECT_EQ(neighbour_series_path(dir + "/rundump"), "");
  const auto r =
      run_analyze(dir, "snapshot run.dump --step 2000 --out p.png", "cd '" + dir + "' &&");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("snapshot 2 of run.dump: timestep 2000, t = 2"), std::string::npos) << r.out;
}

TEST(Snapshot, BadInputsFailWithTheFileAndTheProblem)
{
  const std::string dir = fresh_dir();
  const std::string dump = dir + "/run.dump";
  write_text(dump, snapshot_text(1000, test_discs()) + snapshot_text(2000, test_discs()));
  auto expect_error = [&](const std::string &args, int status,
                          const std::vector<std::string> &fragments) {
    const auto r = run_analyze(dir, "snapshot " + args + " --out '" + dir + "/out.png'");
    EXPECT_EQ(r.status, status) << args << ": " << r.err;
    for (const auto &f : fragments)
      EXPECT_NE(r.err.find(f), std::string::npos) << args << ": '" << r.err << "' lacks " << f;
    EXPECT_FALSE(fs::exists(dir + "/out.png")) << args;
    EXPECT_EQ(sandpile::test::count_hidden(dir), 0) << args;
  };
  expect_error("'" + dump + "' --step 1500", 1,
               {dump, "no snapshot at timestep 1500", "2 snapshots: timesteps 1000 to 2000"});
  expect_error("'" + dump + "' --time 7", 1, {dump, "no snapshot at time 7", "times 1 to 2"});
  write_text(dir + "/empty.dump", "");
  expect_error("'" + dir + "/empty.dump'", 1, {"empty.dump", "empty file"});
  std::string no_radius = snapshot_text(1000, test_discs());
  no_radius.replace(no_radius.find(" radius mass"), 12, " mass");
  write_text(dir + "/cols.dump", no_radius);
  expect_error("'" + dir + "/cols.dump'", 1,
               {"cols.dump:9:", "lacks the column radius or diameter"});
  expect_error("'" + dir + "/missing.dump'", 1, {"missing.dump", "cannot open"});
  expect_error("'" + dump + "' --step 1000 --time 1", 2, {"--step or --time"});
  expect_error("'" + dump + "' --colour rainbow", 2, {"--colour must be none, speed or energy"});
  expect_error("'" + dump + "' --size 1600", 2, {"--size wants WIDTHxHEIGHT"});
}

// ---- movie ----------------------------------------------------------------------------------

namespace {

bool have_ffmpeg()
{
  return std::string(SANDPILE_FFPROBE).size() > 0 &&
         std::system("command -v ffmpeg > /dev/null 2>&1") == 0;
}

// Frames of the movie's video stream, decoded and counted by ffprobe.
long frames_of(const std::string &movie, const std::string &dir)
{
  const std::string cmd = std::string("'") + SANDPILE_FFPROBE +
                          "' -v error -count_frames -select_streams v:0 -show_entries "
                          "stream=nb_read_frames,width,height,pix_fmt -of default=nw=1 '" +
                          movie + "' > '" + dir + "/ffprobe.txt' 2>&1";
  if (std::system(cmd.c_str()) != 0) return -1;
  const std::string text = slurp_file(dir + "/ffprobe.txt");
  EXPECT_NE(text.find("pix_fmt=yuv420p"), std::string::npos) << text;
  const auto at = text.find("nb_read_frames=");
  return at == std::string::npos ? -1 : std::stol(text.substr(at + 15));
}

// Seven snapshots in which disc 102 rises (so the top moves) and an energy series whose K(t)
// switches once.
void write_movie_inputs(const std::string &dir)
{
  std::string dump;
  for (int k = 0; k < 7; ++k) dump += snapshot_text(1000L * k, test_discs(0.05 * k));
  write_text(dir + "/run.dump", dump);
  std::string energy = "# T: 2\n# H: 20\n# time K_l K_r\n";
  for (int i = 0; i <= 70; ++i) energy += std::to_string(0.1 * i) + (i < 30 ? " 1 0\n" : " 0 1\n");
  write_text(dir + "/run.energy.txt", energy);
}

} // namespace

TEST(Movie, HasTheFramesOfTheStrideAndLeavesNoTemporaries)
{
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed (scripts/install-deps.sh)";
  const std::string dir = fresh_dir();
  write_movie_inputs(dir);
  fs::create_directories(dir + "/tmp");
  const std::string env = "TMPDIR='" + dir + "/tmp'";
  // 7 snapshots, every 2nd: snapshots 1, 3, 5, 7 -> 4 frames.
  auto r =
      run_analyze(dir,
                  "movie '" + dir + "/run.dump' --every 2 --fps 5 --size 480x240 --energy '" + dir +
                      "/run.energy.txt' --median-width 1 --progress --out '" + dir + "/run.mp4'",
                  env);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(frames_of(dir + "/run.mp4", dir), 4);
  EXPECT_NE(r.err.find("movie: frame 4 of 4"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("7 snapshots (t = 0 to 6), 4 frames at 5 fps = 0.8 s"), std::string::npos)
      << r.out;
  EXPECT_TRUE(fs::is_empty(dir + "/tmp")) << "frames left in the temporary directory";
  EXPECT_EQ(sandpile::test::count_hidden(dir), 0);
  // Every snapshot, no progress line unless asked for (stderr is a file here).
  r = run_analyze(dir, "movie '" + dir + "/run.dump' --size 320x160 --out '" + dir + "/all.mp4'",
                  env);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(frames_of(dir + "/all.mp4", dir), 7);
  EXPECT_EQ(r.err.find("movie: frame"), std::string::npos) << r.err;
}

TEST(Movie, MissingFfmpegAndBadOptionsFailCleanly)
{
  const std::string dir = fresh_dir();
  write_movie_inputs(dir);
  auto r = run_analyze(dir, "movie '" + dir + "/run.dump' --out '" + dir + "/run.mp4'",
                       "SANDPILE_FFMPEG=/nonexistent/ffmpeg");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/nonexistent/ffmpeg' not found"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Debian package ffmpeg"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/run.mp4"));
  r = run_analyze(dir, "movie '" + dir + "/run.dump' --size 321x160 --out '" + dir + "/x.mp4'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("even"), std::string::npos) << r.err;
  r = run_analyze(dir, "movie '" + dir + "/run.dump' --every 0 --out '" + dir + "/x.mp4'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--every must be >= 1"), std::string::npos) << r.err;
  if (!have_ffmpeg()) return;
  r = run_analyze(dir, "movie '" + dir + "/run.dump' --energy '" + dir + "/nope.txt' --out '" +
                           dir + "/x.mp4'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("nope.txt"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/x.mp4"));
  EXPECT_EQ(sandpile::test::count_hidden(dir), 0);
}
