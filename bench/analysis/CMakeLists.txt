# Analysis benchmarks: run bench/analysis/run_bench.sh (builds nothing itself; it uses the
# executables of this build tree).
add_executable(make_synthetic_run make_synthetic_run.cpp)
target_link_libraries(make_synthetic_run PRIVATE sandpile::series)
sandpile_set_warnings(make_synthetic_run)

add_executable(make_synthetic_dump make_synthetic_dump.cpp)
target_link_libraries(make_synthetic_dump PRIVATE sandpile::series)
sandpile_set_warnings(make_synthetic_dump)
