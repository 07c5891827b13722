# Reference DEM: the engine library (sandpile_dem) and the `sandpile-dem` executable.
# Folder per job under src/, each including only folders listed above it:
#   timing     the phase clock of a benchmark build (SANDPILE_DEM_PHASE_CLOCK)
#   archive    the byte buffer each component writes its checkpoint state into and reads it from
#   model      the model's data types: the parameters of a run, the disc storage, the
#              spring-dashpot's physics (restitution, collision time), the staggered arrays
#   neighbor   the cell/Verlet pair list
#   feed       feeding: where and what to drop
#   io         file formats: config, dumps, LAMMPS data, state text, the checkpoint container
#   contact    the contact laws and the pair loop
#   state      the discs and their pair list kept consistent (Population)
#   integrate  AB2, velocity Verlet, the step order of each mode
#   engine     the run (Simulation), its checkpoint payload (the components' parts in order) and
#              its outputs
#   app        the executable
add_library(sandpile_dem
  src/model/parameters.cpp
  src/model/discs.cpp
  src/model/spring_dashpot.cpp
  src/state/population.cpp
  src/engine/simulation.cpp
  src/engine/checkpoint.cpp
  src/engine/run_outputs.cpp
  src/contact/force_loop.cpp
  src/contact/pair_differences.cpp
  src/neighbor/verlet_list.cpp
  src/neighbor/rebuild_rule.cpp
  src/neighbor/list_state.cpp
  src/integrate/paper_step.cpp
  src/integrate/lammps_step.cpp
  src/feed/feeder.cpp
  src/io/checkpoint_file.cpp
  src/io/config.cpp
  src/io/dump_file.cpp
  src/io/lammps_data.cpp
  src/io/state_text.cpp)
add_library(sandpile::dem ALIAS sandpile_dem)
target_include_directories(sandpile_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sandpile_dem PUBLIC sandpile::series sandpile::pile PRIVATE sandpile_build_info CLI11::CLI11)
add_dependencies(sandpile_dem sandpile_git_commit)
target_compile_definitions(sandpile_dem PUBLIC SANDPILE_VERSION="${SANDPILE_VERSION}")
# A benchmark build: the steady-clock time of each phase of a step, summed over the run and
# printed at its end (src/timing/phase_clock.hpp). The results are those of an ordinary build.
option(SANDPILE_DEM_PHASE_CLOCK "Time each phase of a step of the reference DEM (benchmark build)" OFF)
if(SANDPILE_DEM_PHASE_CLOCK)
  target_compile_definitions(sandpile_dem PUBLIC SANDPILE_DEM_PHASE_CLOCK)
endif()
# The hot loops are written for the vectoriser: -O3, OpenMP SIMD pragmas (no threads), and the
# host's vector units unless SANDPILE_DEM_NATIVE=OFF. No -ffast-math and no FMA contraction:
# every result is the correctly rounded IEEE one, the same in scalar and vector code, so a
# native and a portable build give identical trajectories.
option(SANDPILE_DEM_NATIVE "Build the reference DEM for the host CPU (-march=native)" ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native SANDPILE_HAVE_MARCH_NATIVE)
check_cxx_compiler_flag(-fopenmp-simd SANDPILE_HAVE_OPENMP_SIMD)
set(_dem_flags $<$<CONFIG:Release>:-O3>)
if(SANDPILE_HAVE_OPENMP_SIMD)
  list(APPEND _dem_flags -fopenmp-simd)
endif()
if(SANDPILE_DEM_NATIVE AND SANDPILE_HAVE_MARCH_NATIVE)
  list(APPEND _dem_flags -march=native)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # -fno-math-errno / -fno-trapping-math let sqrt and selects be vectorised; they change no
  # result (errno and FP traps are never used here).
  list(APPEND _dem_flags -ffp-contract=off -fno-math-errno -fno-trapping-math)
endif()
set(SANDPILE_DEM_FLAGS "${_dem_flags}" CACHE INTERNAL "compile flags of the reference DEM (also for its benchmark)")
target_compile_options(sandpile_dem PRIVATE ${_dem_flags})
sandpile_set_warnings(sandpile_dem)

add_executable(sandpile-dem src/app/main.cpp)
target_link_libraries(sandpile-dem PRIVATE sandpile_dem)
target_compile_options(sandpile-dem PRIVATE ${_dem_flags})
sandpile_set_warnings(sandpile-dem)
set_target_properties(sandpile-dem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
