// inputs/sandpile.in's pictures: -var image writes LAMMPS dump image PNGs, -var movie a
// dump movie through ffmpeg. The PNGs are decoded here (libpng) and checked for their
// size and for what they show: a white background, the floor discs in grey, the fed
// discs in colour.
#include "lmp_run.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

using namespace plugin_test;
namespace fs = std::filesystem;

namespace {

const std::string input_file = std::string(SANDPILE_TEST_INPUTS) + "/sandpile.in";

struct Rgb {
  int r, g, b;
};

struct Picture {
  int width = 0, height = 0;
  std::vector<Rgb> pixels; // row-major, top row first
};

// An 8-bit RGB or RGBA PNG, decoded with libpng's simplified API.
Picture read_png(const std::string &path)
{
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str()))
    throw std::runtime_error(path + ": not a PNG file: " + image.message);
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> buffer(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, buffer.data(), 0, nullptr))
    throw std::runtime_error(path + ": cannot decode: " + image.message);
  Picture p;
  p.width = static_cast<int>(image.width);
  p.height = static_cast<int>(image.height);
  for (std::size_t k = 0; k + 2 < buffer.size(); k += 3)
    p.pixels.push_back({buffer[k], buffer[k + 1], buffer[k + 2]});
  return p;
}

struct PixelCounts {
  std::size_t white = 0;  // the background
  std::size_t grey = 0;   // r = g = b, darker than the background: shaded floor discs
  std::size_t colour = 0; // clearly coloured: shaded fed discs
};

PixelCounts count_pixels(const Picture &p)
{
  PixelCounts c;
  for (const auto &px : p.pixels) {
    int hi = std::max({px.r, px.g, px.b}), lo = std::min({px.r, px.g, px.b});
    if (lo >= 250)
      c.white++;
    else if (hi - lo <= 2 && hi > 20)
      c.grey++;
    else if (hi - lo >= 60)
      c.colour++;
  }
  return c;
}

// 4 bytes of the PNG signature and the IHDR's width and height, read directly: the
// size check does not depend on the decoder.
std::pair<unsigned, unsigned> png_header_size(const std::string &path)
{
  std::unique_ptr<std::FILE, int (*)(std::FILE *)> f(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!f) throw std::runtime_error(path + ": cannot open");
  unsigned char h[24];
  if (std::fread(h, 1, sizeof h, f.get()) != sizeof h)
    throw std::runtime_error(path + ": too short");
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!std::equal(signature, signature + 8, h))
    throw std::runtime_error(path + ": no PNG signature");
  auto be32 = [&](int at) {
    return (unsigned(h[at]) << 24) | (unsigned(h[at + 1]) << 16) | (unsigned(h[at + 2]) << 8) |
           unsigned(h[at + 3]);
  };
  return {be32(16), be32(20)};
}

// inputs/sandpile.in on the empty floor, T = 2 from H = 10 for 8 time units (dt = 1e-3),
// pictures 320 x 160, with `pictures` (-var image N or -var movie N); out.* in `dir`.
LmpResult run_pictures(const std::string &dir, const std::string &pictures)
{
  return run_lmp(dir, read_text(input_file), 1,
                 "-var T 2 -var H 10 -var seed 7 -var run 8 -var prefix out " + pictures +
                     " -var image_width 320 -var image_height 160");
}

} // namespace

TEST(SandpileInput, ImageWritesPngsOfTheAskedSizeShowingFloorAndFedDiscs)
{
  // a picture every 4 time units: steps 0, 4000, 8000
  std::string dir = scratch_dir("image");
  auto r = run_pictures(dir, "-var image 4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char *step : {"0", "4000", "8000"}) {
    std::string path = dir + "/out." + step + ".png";
    ASSERT_TRUE(fs::exists(path)) << path << " missing; the run printed:\n" << r.output;
    auto [w, h] = png_header_size(path);
    EXPECT_EQ(w, 320u) << path;
    EXPECT_EQ(h, 160u) << path;
  }
  EXPECT_FALSE(fs::exists(dir + "/out.2000.png")) << "a picture between the asked times";

  // The last picture: 80 floor discs and 4 fed ones (t = 0, 2, 4, 6; a disc enters every
  // T) drawn on white. A disc of diameter 1 in a box about 90 wide spans ~3 pixels at
  // 320 wide, so the floor alone covers a few hundred pixels.
  Picture last = read_png(dir + "/out.8000.png");
  ASSERT_EQ(last.width, 320);
  ASSERT_EQ(last.height, 160);
  PixelCounts c = count_pixels(last);
  std::size_t total = last.pixels.size();
  EXPECT_GT(c.white, total / 2) << "the background is not white";
  EXPECT_GT(c.grey, 100u) << "no grey floor discs";
  EXPECT_GT(c.colour, 4u) << "no coloured fed discs";
  EXPECT_LT(c.colour, c.grey) << "more fed-disc pixels than floor pixels with 4 fed discs";

  // The first picture has the floor only: no coloured disc yet (the first is inserted at
  // the first step after setup).
  PixelCounts c0 = count_pixels(read_png(dir + "/out.0.png"));
  EXPECT_GT(c0.grey, 100u);
  EXPECT_EQ(c0.colour, 0u) << "a coloured disc before any was fed";
}

TEST(SandpileInput, MovieWritesAnMp4WithOneFramePerInterval)
{
  std::string dir = scratch_dir("movie");
  auto r = run_pictures(dir, "-var movie 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::string movie = dir + "/out.mp4";
  ASSERT_TRUE(fs::exists(movie)) << r.output;
  // ffprobe (Debian's ffmpeg package) decodes the stream and counts its frames:
  // steps 0, 2000, ..., 8000.
  std::string probe = dir + "/probe.txt";
  std::string command = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                        "stream=nb_read_frames,width,height -of default=noprint_wrappers=1 '" +
                        movie + "' > '" + probe + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(probe);
  std::string out = read_text(probe);
  EXPECT_NE(out.find("width=320"), std::string::npos) << out;
  EXPECT_NE(out.find("height=160"), std::string::npos) << out;
  EXPECT_NE(out.find("nb_read_frames=5"), std::string::npos) << out;
}
