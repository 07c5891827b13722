// Gzip-compressed dumps (LAMMPS's `dump custom/gz` writes them through zlib, a `.gz` dump file
// name through `gzip -6`): read as they are decompressed, with the same lines, the same series
// and the same errors (line numbers included) as the plain file. The gzip files here are
// written by zlib's gzwrite and by the gzip program; a truncated file is checked against the
// lines an independent decoder (zlib's raw inflate) can recover from it.
#include "io/dump_recompute.hpp"
#include "io/dump_sequence.hpp"
#include "io/lammps_dump.hpp"
#include "io/line_reader.hpp"

#include "run_analyze.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <functional>
#include <random>

using namespace sandpile;
using sandpile::test::fresh_dir;
using sandpile::test::run_analyze;
using sandpile::test::slurp_file;
using sandpile::test::write_text;
namespace fs = std::filesystem;

namespace {

// Writes `text` as one gzip member per part through zlib (a file of several members, as
// appending to a gzip file makes, when parts > 1).
void write_gzip(const std::string &path, const std::string &text, int parts = 1)
{
  std::remove(path.c_str());
  const std::size_t step = text.size() / static_cast<std::size_t>(parts) + 1;
  for (std::size_t start = 0; start < text.size() || start == 0; start += step) {
    gzFile f = gzopen(path.c_str(), "ab6");
    ASSERT_NE(f, nullptr) << path;
    const std::string part = text.substr(start, step);
    ASSERT_EQ(gzwrite(f, part.data(), static_cast<unsigned>(part.size())),
              static_cast<int>(part.size()));
    ASSERT_EQ(gzclose(f), Z_OK);
  }
}

// A heap of `mobile` jittered discs on the floor, `snapshots` snapshots, numbers formatted
// like LAMMPS's (dump_modify format float %.10g), velocities and spins random.
std::string synthetic_dump(int snapshots, int mobile, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::string s;
  char line[256];
  for (int k = 0; k < snapshots; ++k) {
    s += "ITEM: TIMESTEP\n" + std::to_string(1000 * k) + "\nITEM: NUMBER OF ATOMS\n" +
         std::to_string(80 + mobile) +
         "\nITEM: BOX BOUNDS mm mm pp\n-45 45\n-3 30\n-0.5 0.5\n"
         "ITEM: ATOMS id type x y vx vy omegaz radius mass\n";
    for (int i = 0; i < 80; ++i) {
      std::snprintf(line, sizeof line, "%d 1 %.10g 0 0 0 0 0.5 1\n", i + 1, -39.5 + i);
      s += line;
    }
    int placed = 0;
    for (int row = 0; placed < mobile; ++row) {
      const int width = std::max(1, 60 - 2 * row);
      for (int c = 0; c < width && placed < mobile; ++c, ++placed) {
        const double r = 0.405 + 0.01 * (placed % 10);
        std::snprintf(line, sizeof line, "%d %d %.10g %.10g %.10g %.10g %.10g %.10g %.10g\n",
                      81 + placed, 2 + placed % 10, -0.45 * (width - 1) + 0.9 * c + 0.05 * u(rng),
                      0.88 + 0.79 * row + 0.02 * u(rng), 0.1 * u(rng), 0.1 * u(rng), u(rng), r,
                      4 * r * r);
        s += line;
      }
    }
  }
  return s;
}

std::string error_of(const std::function<void()> &fn)
{
  try {
    fn();
  } catch (const DumpError &e) {
    return e.what();
  }
  return "(no error)";
}

// Lines that an independent decoder recovers from a (possibly truncated) gzip file: raw
// inflate over all its bytes, counting the complete lines of what comes out.
std::size_t complete_lines_inflated(const std::string &compressed)
{
  z_stream z{};
  EXPECT_EQ(inflateInit2(&z, 16 + MAX_WBITS), Z_OK);
  z.next_in = reinterpret_cast<Bytef *>(const_cast<char *>(compressed.data()));
  z.avail_in = static_cast<uInt>(compressed.size());
  std::vector<char> out(1 << 16);
  std::size_t lines = 0;
  int rc = Z_OK;
  while (rc == Z_OK) {
    z.next_out = reinterpret_cast<Bytef *>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    rc = inflate(&z, Z_NO_FLUSH);
    const std::size_t produced = out.size() - z.avail_out;
    lines += static_cast<std::size_t>(std::count(out.data(), out.data() + produced, '\n'));
    if (rc == Z_BUF_ERROR || (rc == Z_OK && produced == 0 && z.avail_in == 0)) break;
  }
  inflateEnd(&z);
  return lines;
}

} // namespace

TEST(LineReader, GzipGivesTheSameLinesAsThePlainFile)
{
  const std::string dir = fresh_dir();
  // Short, empty and CRLF lines, one line longer than the reader's buffer (it grows), and a
  // last line without a newline.
  std::string text;
  std::mt19937_64 rng(3);
  for (int i = 0; i < 20000; ++i) text += std::string(rng() % 120, 'a' + i % 26) + "\n";
  text += "\n\r\nmiddle\n" + std::string(700000, 'x') + "\n";
  for (int i = 0; i < 5000; ++i) text += std::to_string(rng()) + "\n";
  text += "no newline at the end";
  write_text(dir + "/plain.txt", text);
  write_gzip(dir + "/one.gz", text);
  write_gzip(dir + "/members.gz", text, 3); // three gzip members in one file
  for (const char *gz : {"/one.gz", "/members.gz"}) {
    LineReader plain(dir + "/plain.txt"), packed(dir + gz);
    EXPECT_FALSE(plain.compressed());
    EXPECT_TRUE(packed.compressed());
    std::string_view a, b;
    std::size_t n = 0;
    while (plain.next(a)) {
      ASSERT_TRUE(packed.next(b)) << gz << " ends at line " << n;
      ASSERT_EQ(a, b) << gz << " line " << n + 1;
      ASSERT_EQ(plain.line_number(), packed.line_number());
      ++n;
    }
    EXPECT_FALSE(packed.next(b));
    EXPECT_EQ(n, 25005u);
    EXPECT_EQ(packed.text_bytes(), text.size());
    EXPECT_EQ(plain.text_bytes(), text.size());
    EXPECT_LT(packed.file_bytes(), text.size());
  }
}

TEST(GzipDump, RecomputedSeriesAreByteIdenticalToThePlainDumps)
{
  const std::string dir = fresh_dir();
  const std::string text = synthetic_dump(40, 400, 11); // ~1.5 MB of text
  for (const char *sub : {"plain", "zlib", "gzip", "named"})
    fs::create_directories(dir + "/" + sub);
  write_text(dir + "/plain/run.dump", text);
  // The same name, gzip inside: found by the magic bytes, not the name.
  write_gzip(dir + "/zlib/run.dump", text);
  ASSERT_EQ(std::system(
                ("gzip -6 -c '" + dir + "/plain/run.dump' > '" + dir + "/gzip/run.dump'").c_str()),
            0);
  fs::copy_file(dir + "/gzip/run.dump", dir + "/named/run.dump.gz");
  for (const char *sub : {"plain", "zlib", "gzip", "named"}) {
    const std::string name = std::string(sub) == "named" ? "run.dump.gz" : "run.dump";
    const auto r = run_analyze(dir, "recompute " + name + " --prefix out --param T=2",
                               "cd '" + dir + "/" + sub + "' &&");
    ASSERT_EQ(r.status, 0) << sub << ": " << r.err;
    EXPECT_NE(r.out.find("read 40 snapshots"), std::string::npos) << r.out;
  }
  for (const char *series : {"/out.top.txt", "/out.energy.txt"}) {
    const std::string plain = slurp_file(dir + "/plain" + series);
    EXPECT_GT(plain.size(), 1000u);
    EXPECT_EQ(slurp_file(dir + "/zlib" + series), plain) << series;
    EXPECT_EQ(slurp_file(dir + "/gzip" + series), plain) << series;
    // Named .gz: the same but for the file name in the dump_files parameter.
    std::string named = slurp_file(dir + "/named" + series);
    const auto at = named.find("# dump_files: run.dump.gz\n");
    ASSERT_NE(at, std::string::npos);
    named.replace(at, 26, "# dump_files: run.dump\n");
    EXPECT_EQ(named, plain) << series;
  }
  // Snapshot selection and the sequence of several files read gzip and plain alike.
  SnapshotChoice choice;
  choice.timestep = 20000;
  const ChosenSnapshot a = choose_snapshot({dir + "/plain/run.dump"}, choice);
  const ChosenSnapshot b = choose_snapshot({dir + "/named/run.dump.gz"}, choice);
  EXPECT_EQ(a.snapshot.discs.x, b.snapshot.discs.x);
  EXPECT_EQ(a.snapshot.discs.omega, b.snapshot.discs.omega);
}

TEST(GzipDump, ErrorsAndLineNumbersAreThoseOfThePlainFile)
{
  const std::string dir = fresh_dir();
  fs::create_directories(dir + "/plain");
  fs::create_directories(dir + "/gz");
  const std::string good = synthetic_dump(3, 200, 5);
  const std::size_t snapshot_lines = 9 + 280;
  auto line_start = [&](std::size_t line) { // offset of 1-based line `line` of `good`
    std::size_t at = 0;
    for (std::size_t l = 1; l < line; ++l) at = good.find('\n', at) + 1;
    return at;
  };
  // In the second snapshot: a short atom line, a non-numeric field, a missing column; the
  // file cut inside an atom line; a snapshot cut before the next one.
  const std::size_t bad_line = snapshot_lines + 9 + 150;
  std::vector<std::string> cases;
  std::string s = good;
  s.replace(line_start(bad_line), good.find('\n', line_start(bad_line)) - line_start(bad_line),
            "7 2 1.5 0.9");
  cases.push_back(s);
  s = good;
  s.replace(line_start(bad_line), 1, "x");
  cases.push_back(s);
  s = good;
  s.replace(good.find(" omegaz", line_start(snapshot_lines + 1)), 7, " fz");
  cases.push_back(s);
  cases.push_back(good.substr(0, line_start(bad_line) + 10));
  cases.push_back(good.substr(0, line_start(bad_line)) +
                  good.substr(line_start(2 * snapshot_lines + 1)));
  for (std::size_t k = 0; k < cases.size(); ++k) {
    write_text(dir + "/plain/bad.dump", cases[k]);
    write_gzip(dir + "/gz/bad.dump", cases[k]);
    std::string plain = error_of([&] { recompute_from_dumps({dir + "/plain/bad.dump"}, {}); });
    const std::string gz = error_of([&] { recompute_from_dumps({dir + "/gz/bad.dump"}, {}); });
    plain.replace(plain.find("/plain/"), 7, "/gz/");
    EXPECT_EQ(gz, plain) << "case " << k;
    EXPECT_NE(gz.find(dir + "/gz/bad.dump:"), std::string::npos) << gz;
  }
  // An empty gzip file is an empty dump.
  write_gzip(dir + "/gz/empty.dump.gz", "");
  EXPECT_NE(error_of([&] {
              recompute_from_dumps({dir + "/gz/empty.dump.gz"}, {});
            }).find("empty.dump.gz: empty file (no snapshot)"),
            std::string::npos);
}

TEST(GzipDump, TruncatedOrCorruptFileNamesTheFileAndTheLine)
{
  const std::string dir = fresh_dir();
  const std::string text = synthetic_dump(20, 400, 7);
  write_gzip(dir + "/full.dump.gz", text);
  const std::string compressed = slurp_file(dir + "/full.dump.gz");
  // Cut in the middle, as a dump still being written or a copy that stopped.
  const std::string cut = compressed.substr(0, compressed.size() / 2);
  write_text(dir + "/cut.dump.gz", cut);
  const std::size_t recoverable = complete_lines_inflated(cut);
  EXPECT_GT(recoverable, 1000u);
  const std::string e = error_of([&] { recompute_from_dumps({dir + "/cut.dump.gz"}, {}); });
  EXPECT_NE(e.find(dir + "/cut.dump.gz:" + std::to_string(recoverable + 1) + ": "),
            std::string::npos)
      << e << " (expected line " << recoverable + 1 << ")";
  EXPECT_NE(e.find("truncated gzip file"), std::string::npos) << e;
  // Through the command line: exit status 1, the message, no series written.
  const auto r = run_analyze(dir, "recompute '" + dir + "/cut.dump.gz' --prefix '" + dir + "/out'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cut.dump.gz:" + std::to_string(recoverable + 1) +
                       ": the compressed data "
                       "end unexpectedly"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out.top.txt"));
  // A wrong CRC in the gzip trailer: every line decodes, the check at the end fails. zlib drops
  // what it decoded in the read that fails (its output buffer of 128 kB and our read of 64 kB at
  // most), so the line is at or a little before the end.
  std::string corrupt = compressed;
  corrupt[corrupt.size() - 8] ^= 0x5a;
  write_text(dir + "/corrupt.dump.gz", corrupt);
  const std::string c = error_of([&] { recompute_from_dumps({dir + "/corrupt.dump.gz"}, {}); });
  const std::string where = dir + "/corrupt.dump.gz:";
  ASSERT_EQ(c.compare(0, where.size(), where), 0) << c;
  const std::size_t line = std::stoul(c.substr(where.size()));
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  const auto lines_before_lost =
      static_cast<std::size_t>(std::count(text.begin(), text.end() - (192 << 10), '\n'));
  EXPECT_LE(line, lines + 1) << c;
  EXPECT_GT(line, lines_before_lost) << c;
  EXPECT_NE(c.find("corrupt gzip data at or soon after this line"), std::string::npos) << c;
  EXPECT_NE(c.find("incorrect data check"), std::string::npos) << c;
}
