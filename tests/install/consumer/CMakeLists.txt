# A project of its own that uses an installed libsandpile (tests/install/check-prefix.sh builds
# it with only the prefix on CMAKE_PREFIX_PATH).
cmake_minimum_required(VERSION 3.16)
# C++ alone: find_package(sandpile) must not need a C compiler (HDF5 comes through pkg-config).
project(sandpile_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(sandpile 0.1 REQUIRED)
add_executable(series-rows series_rows.cpp)
target_link_libraries(series-rows PRIVATE sandpile::sandpile)
