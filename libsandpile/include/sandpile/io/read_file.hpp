// Whole-file reads with an error that names the file.
#pragma once

#include <string>

namespace sandpile {

// Reads the whole file into memory; throws std::runtime_error("<path>: ...") if it does not
// exist or cannot be read.
std::string read_whole_file(const std::string &path);

} // namespace sandpile
