// A fresh per-test directory under the build tree for files the tests write and read back.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace sandpile::test {

inline std::string fresh_dir()
{
  const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::path(SANDPILE_TEST_TMPDIR) /
                              (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline void write_text(const std::string &path, const std::string &text)
{
  std::FILE *f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr) << path;
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
}

// Files in `dir` whose names start with '.' (temporaries left behind by a failed write).
inline int count_hidden(const std::string &dir)
{
  int n = 0;
  for (const auto &e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().front() == '.') ++n;
  return n;
}

} // namespace sandpile::test
