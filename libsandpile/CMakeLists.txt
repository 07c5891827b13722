# libsandpile: what the analysis, the reference DEM and the LAMMPS plugin share.
# Public headers in include/sandpile/ (the only PUBLIC include directory), sources in src/.
#   sandpile::rules   header-only: the pile rule per disc (pile_rule.hpp), the disc's mass
#                     (disc.hpp), the number formatter (number.hpp) and the series' column
#                     schemas (series_schema.hpp); no library, no HDF5 (the plugin uses it)
#   sandpile::series  time-series files, text and HDF5 (SPEC section 5), and the file helpers
#                     (atomic outputs, HDF5 owners, mapped and whole-file reads) in sandpile/io/
#   sandpile::pile    pile membership, top, K_l/K_r of a whole snapshot (SPEC section 2)
find_package(HDF5 REQUIRED COMPONENTS C)
# The analysis and the tests use the same imported target.
set_target_properties(HDF5::HDF5 PROPERTIES IMPORTED_GLOBAL TRUE)

# --- sandpile::rules: header-only, nothing to link --------------------------------------------
add_library(sandpile_rules INTERFACE)
add_library(sandpile::rules ALIAS sandpile_rules)
target_include_directories(sandpile_rules INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# --- sandpile::series: time-series files, text and HDF5 (SPEC section 5) -------------------
add_library(sandpile_series
  src/io/atomic_output.cpp
  src/io/output_lock.cpp
  src/io/hdf5_file.cpp
  src/io/mapped_file.cpp
  src/io/read_file.cpp
  src/io/series.cpp
  src/io/series_text.cpp
  src/io/series_hdf5.cpp
  src/io/series_archive.cpp)
add_library(sandpile::series ALIAS sandpile_series)
target_include_directories(sandpile_series
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sandpile_series PUBLIC sandpile::rules PRIVATE HDF5::HDF5)
set_target_properties(sandpile_series PROPERTIES POSITION_INDEPENDENT_CODE ON)
sandpile_set_warnings(sandpile_series)

# --- sandpile::pile: pile membership, top, K_l/K_r from disc arrays (SPEC section 2) -------
add_library(sandpile_pile src/pile/pile.cpp)
add_library(sandpile::pile ALIAS sandpile_pile)
target_include_directories(sandpile_pile
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sandpile_pile PUBLIC sandpile::rules)
set_target_properties(sandpile_pile PROPERTIES POSITION_INDEPENDENT_CODE ON)
sandpile_set_warnings(sandpile_pile)
