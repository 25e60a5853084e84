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
