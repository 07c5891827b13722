find_package(GTest REQUIRED)
include(GoogleTest)

# The fuzz targets, each run 20 s in a clang tree of their own (label fuzz; tests/fuzz/).
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/smoke.cmake)

# One folder per part of the project; each adds its own test executables and
# registers them with gtest_discover_tests so every test shows up in ctest by name.
foreach(part analysis reference-dem plugin crosscheck workflow)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
