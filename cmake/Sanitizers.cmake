# MESHSWAP_SANITIZE: a list of sanitizers for every target of ours, e.g. "address,undefined"
# (the preset `sanitize`). Compile and link options at directory scope, so every target defined
# after this include gets them; the third-party libraries (Debian's) stay uninstrumented.
# Undefined behaviour is fatal (no recovery), so a finding fails its test.
set(MESHSWAP_SANITIZE "" CACHE STRING "Sanitizers for our targets, comma-separated (e.g. address,undefined)")

if(MESHSWAP_SANITIZE)
  set(meshswap_sanitize_flags -fsanitize=${MESHSWAP_SANITIZE} -fno-omit-frame-pointer)
  if(MESHSWAP_SANITIZE MATCHES "undefined")
    list(APPEND meshswap_sanitize_flags -fno-sanitize-recover=undefined)
  endif()
  add_compile_options(${meshswap_sanitize_flags})
  add_link_options(${meshswap_sanitize_flags})
  message(STATUS "meshswap: sanitizers ${MESHSWAP_SANITIZE}")
endif()

# meshswap_uninstrumented(target): a program of only third-party code (a test's input maker)
# built without the sanitizers, which would instrument none of ours and only slow its build
# and its run (CGAL's Mesh_3 under ASan: ~2.5 min to compile).
function(meshswap_uninstrumented target)
  if(NOT MESHSWAP_SANITIZE)
    return()
  endif()
  foreach(property COMPILE_OPTIONS LINK_OPTIONS)
    get_target_property(options ${target} ${property})
    if(options)
      list(REMOVE_ITEM options ${meshswap_sanitize_flags})
      set_target_properties(${target} PROPERTIES ${property} "${options}")
    endif()
  endforeach()
endfunction()
