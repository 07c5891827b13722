# Benchmarks: each part adds its own executables or scripts here.
foreach(part analysis reference-dem plugin)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
