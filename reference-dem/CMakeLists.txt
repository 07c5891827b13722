# Reference DEM: the engine library (sandpile_dem) and the `sandpile-dem` executable.
# Folder per job under src/: core (parameters, disc storage, the run), contact (contact laws and
# the pair loop), neighbor (cell/Verlet list), integrate (AB2, velocity Verlet), feed, io, app.
add_library(sandpile_dem
  src/core/parameters.cpp
  src/core/discs.cpp
  src/core/simulation.cpp
  src/contact/force_loop.cpp
  src/neighbor/verlet_list.cpp
  src/feed/feeder.cpp
  src/io/checkpoint_file.cpp
  src/io/config.cpp
  src/io/state_text.cpp)
add_library(sandpile::dem ALIAS sandpile_dem)
target_include_directories(sandpile_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sandpile_dem PUBLIC sandpile::series sandpile::pile)
target_compile_definitions(sandpile_dem PUBLIC SANDPILE_VERSION="${SANDPILE_VERSION}")
# The hot loops are plain scalar code over arrays; -O3 lets GCC unroll and vectorise them.
# No -ffast-math: results must not depend on reassociation (restart equivalence, tests).
target_compile_options(sandpile_dem PRIVATE $<$<CONFIG:Release>:-O3>)
sandpile_set_warnings(sandpile_dem)

add_executable(sandpile-dem src/app/main.cpp)
target_link_libraries(sandpile-dem PRIVATE sandpile_dem)
target_compile_options(sandpile-dem PRIVATE $<$<CONFIG:Release>:-O3>)
sandpile_set_warnings(sandpile-dem)
set_target_properties(sandpile-dem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
