// Whether a picture or a movie another program wrote is whole: gnuplot and ffmpeg can exit 0
// on a full disk with a file cut short (a PNG without its IEND chunk, an MP4 without its moov
// box), which must not be reported as written.
#pragma once

#include <string>

namespace sandpile {

// "" if the file at `path` is a whole PNG (the signature, chunks whose lengths add up to the
// file, the IEND chunk last), else what is wrong with it.
std::string png_problem(const std::string &path);
// "" if the file at `path` is a whole MP4 (top-level boxes whose sizes add up to the file, a
// moov box among them), else what is wrong with it.
std::string mp4_problem(const std::string &path);

} // namespace sandpile
