# meshswap_warnings: the warning set every target of ours compiles with.
add_library(meshswap_warnings INTERFACE)
target_compile_options(meshswap_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
option(MESHSWAP_WERROR "Treat warnings as errors" OFF)
if(MESHSWAP_WERROR)
  target_compile_options(meshswap_warnings INTERFACE -Werror)
endif()
