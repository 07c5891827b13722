# Analysis part: small shared libraries (series I/O, pile observables) that the reference DEM
# links too, the analysis library the tests use, and the `sandpile-analyze` executable.
find_package(HDF5 REQUIRED COMPONENTS C)
# The tests (tests/analysis) use the same imported target.
set_target_properties(HDF5::HDF5 PROPERTIES IMPORTED_GLOBAL TRUE)

# --- sandpile::series: time-series files, text and HDF5 (SPEC section 5) -------------------
add_library(sandpile_series
  src/io/atomic_output.cpp
  src/io/hdf5_file.cpp
  src/io/read_file.cpp
  src/io/series.cpp
  src/io/series_text.cpp
  src/io/series_hdf5.cpp)
add_library(sandpile::series ALIAS sandpile_series)
target_include_directories(sandpile_series
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sandpile_series PRIVATE HDF5::HDF5)
set_target_properties(sandpile_series PROPERTIES POSITION_INDEPENDENT_CODE ON)
sandpile_set_warnings(sandpile_series)

# --- sandpile::pile: pile membership, top, K_l/K_r from disc arrays (SPEC section 2) -------
add_library(sandpile_pile src/pile/pile.cpp)
add_library(sandpile::pile ALIAS sandpile_pile)
target_include_directories(sandpile_pile PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
set_target_properties(sandpile_pile PROPERTIES POSITION_INDEPENDENT_CODE ON)
sandpile_set_warnings(sandpile_pile)
