# SANDPILE_FUZZ: the libFuzzer targets of tests/fuzz (docs/hardening.md#fuzzing). Needs clang
# with its libFuzzer runtime (Debian: clang, libclang-rt-dev). Every target of the tree is
# compiled with coverage instrumentation for libFuzzer, AddressSanitizer (with LeakSanitizer)
# and UndefinedBehaviorSanitizer, undefined behaviour being fatal; only the fuzz executables
# link libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SANDPILE_FUZZ needs clang (libFuzzer is part of clang): configure with "
                      "CC=clang CXX=clang++ (scripts/install-deps.sh installs Debian's clang)")
endif()

set(SANDPILE_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer -g)
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer,address,undefined")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer,address,undefined")
check_cxx_source_compiles(
  "#include <cstddef>
   #include <cstdint>
   extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t *, std::size_t) { return 0; }"
  SANDPILE_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT SANDPILE_HAVE_LIBFUZZER)
  message(FATAL_ERROR "clang cannot link -fsanitize=fuzzer,address,undefined: the libFuzzer and "
                      "sanitizer runtimes are missing (Debian: libclang-rt-dev)")
endif()

# The instrumentation keeps the `#pragma omp simd` loops of the reference DEM from being
# vectorised; clang's note about each of them is not a problem of the code.
add_compile_options(${SANDPILE_FUZZ_FLAGS} -Wno-pass-failed)
add_link_options(-fsanitize=address,undefined)
