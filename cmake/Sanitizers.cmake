# SANDPILE_SANITIZE: build the whole tree with GCC's or Clang's sanitizers, for a tree of its own
# (scripts/sanitize.sh builds build-asan with address,undefined and runs ctest there;
# docs/hardening.md#sanitizers).
#
#   -DSANDPILE_SANITIZE=address,undefined   any list -fsanitize= takes (address, undefined, leak)
#
# Every target is compiled with -fsanitize=<list>, undefined behaviour is fatal
# (-fno-sanitize-recover=all), and libstdc++'s container checks are on (_GLIBCXX_ASSERTIONS:
# operator[] out of range aborts even within a vector's capacity, where ASan sees nothing).
#
# The LAMMPS the plugin runs in is not rebuilt: sandpile_sanitized_host() writes a launcher
# that preloads the sanitizer runtimes into the uninstrumented lmp (the plugin, linked against
# them, cannot be dlopen()ed otherwise), so the plugin's code is checked, and ASan's allocator,
# which then serves every malloc of the process, puts red zones around LAMMPS's own arrays too.
if(NOT SANDPILE_SANITIZE)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  message(FATAL_ERROR "SANDPILE_SANITIZE=${SANDPILE_SANITIZE} needs GCC or Clang "
                      "(the compiler is ${CMAKE_CXX_COMPILER_ID})")
endif()
if(SANDPILE_FUZZ)
  message(FATAL_ERROR "SANDPILE_SANITIZE and SANDPILE_FUZZ: the fuzz tree is already built with "
                      "ASan and UBSan; use one of the two options per tree")
endif()

string(REPLACE "," ";" _sanitizers "${SANDPILE_SANITIZE}")
foreach(_s IN LISTS _sanitizers)
  if(NOT _s MATCHES "^(address|undefined|leak|pointer-compare|pointer-subtract|float-divide-by-zero)$")
    message(FATAL_ERROR "SANDPILE_SANITIZE=${SANDPILE_SANITIZE}: '${_s}' is not one of address, "
                        "undefined, leak, pointer-compare, pointer-subtract, float-divide-by-zero")
  endif()
endforeach()

set(SANDPILE_SANITIZE_FLAGS -fsanitize=${SANDPILE_SANITIZE} -fno-sanitize-recover=all
                            -fno-omit-frame-pointer -g)
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=${SANDPILE_SANITIZE}")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=${SANDPILE_SANITIZE}")
check_cxx_source_compiles("int main() { return 0; }" SANDPILE_HAVE_SANITIZERS)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT SANDPILE_HAVE_SANITIZERS)
  message(FATAL_ERROR "${CMAKE_CXX_COMPILER} cannot link -fsanitize=${SANDPILE_SANITIZE}: its "
                      "sanitizer runtimes are missing (GCC on Debian: libasan8 and libubsan1, which "
                      "come with build-essential)")
endif()
add_compile_options(${SANDPILE_SANITIZE_FLAGS})
add_compile_definitions(_GLIBCXX_ASSERTIONS)
add_link_options(-fsanitize=${SANDPILE_SANITIZE})

# The runtimes a host program that is not instrumented must preload, in this order.
set(_runtimes "")
foreach(_s IN ITEMS address leak undefined)
  if(NOT _s IN_LIST _sanitizers)
    continue()
  endif()
  if(_s STREQUAL "leak" AND "address" IN_LIST _sanitizers)
    continue() # ASan's runtime holds LeakSanitizer
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set(_name lib${_s}san.so)
    if(_s STREQUAL "address")
      set(_name libasan.so)
    elseif(_s STREQUAL "undefined")
      set(_name libubsan.so)
    elseif(_s STREQUAL "leak")
      set(_name liblsan.so)
    endif()
  else()
    message(FATAL_ERROR "SANDPILE_SANITIZE with Clang: the plugin must run in a host with the "
                        "sanitizer runtimes preloaded, which this build sets up for GCC's shared "
                        "runtimes only; configure with CC=gcc CXX=g++ (or -DSANDPILE_WITH_LAMMPS=OFF)")
  endif()
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${_name}
                  OUTPUT_VARIABLE _path OUTPUT_STRIP_TRAILING_WHITESPACE)
  get_filename_component(_path "${_path}" REALPATH)
  if(NOT IS_ABSOLUTE "${_path}" OR NOT EXISTS "${_path}")
    message(FATAL_ERROR "SANDPILE_SANITIZE: ${CMAKE_CXX_COMPILER} does not know where ${_name} is "
                        "(-print-file-name gave '${_path}')")
  endif()
  list(APPEND _runtimes ${_path})
endforeach()
string(REPLACE ";" ":" SANDPILE_SANITIZER_PRELOAD "${_runtimes}")
message(STATUS "Sanitizers: -fsanitize=${SANDPILE_SANITIZE}; runtimes preloaded into LAMMPS: "
               "${SANDPILE_SANITIZER_PRELOAD}")

# sandpile_sanitized_host(<program> <launcher>): writes <launcher>, a shell script that runs
# <program> with the sanitizer runtimes preloaded and this tree's sanitizer options
# (cmake/sanitizers/lsan.supp: what OpenMPI and the libraries it loads keep until exit is not
# reported as a leak; any other leak is).
function(sandpile_sanitized_host program launcher)
  set(SANDPILE_SANITIZED_PROGRAM ${program})
  set(SANDPILE_SANITIZER_DIR ${PROJECT_SOURCE_DIR}/cmake/sanitizers)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/sanitizers/host.sh.in ${launcher} @ONLY
                 FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                  WORLD_READ WORLD_EXECUTE)
endfunction()
