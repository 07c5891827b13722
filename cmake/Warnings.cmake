# Warnings live in one place: every target of the project calls
# sandpile_set_warnings(<target>). Release builds must stay warning-free.
function(sandpile_set_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                             -Wnon-virtual-dtor -Wconversion-null)
    if(SANDPILE_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()
