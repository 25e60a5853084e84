# python/: the Python module `meshswap` (pybind11): python/meshswap/__init__.py over the
# compiled _meshswap (module.cpp), built into ${CMAKE_BINARY_DIR}/python, importable with
# PYTHONPATH set there. Debian's python3, whose headers and numpy the module is built for.
set(PYTHON_EXECUTABLE ${MESHSWAP_PYTHON} CACHE FILEPATH "The Python the module is built for" FORCE)
find_package(pybind11 CONFIG REQUIRED)

# The arrays' swap, plain C++ (the module's only way in).
add_library(meshswap_array_swap STATIC swap_arrays.cpp)
target_include_directories(meshswap_array_swap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshswap_array_swap PUBLIC meshswap_cli PRIVATE meshswap_warnings)

set(package_dir ${CMAKE_BINARY_DIR}/python/meshswap)
pybind11_add_module(_meshswap NO_EXTRAS module.cpp)  # no LTO, no strip: a plain module
target_link_libraries(_meshswap PRIVATE meshswap_array_swap meshswap_warnings)
set_target_properties(_meshswap PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
add_custom_command(TARGET _meshswap POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/meshswap/__init__.py ${package_dir}/__init__.py)

if(BUILD_TESTING)
  # pytest, through ctest (so the README's test command runs it).
  add_test(NAME Python.pytest COMMAND ${MESHSWAP_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.pytest PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MESHSWAP_BINARY=$<TARGET_FILE:meshswap>;MESHSWAP_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data")
endif()

# cmake --install: the package beside Debian's own (PREFIX/lib/python3.X/dist-packages, on
# Debian's sys.path for the prefix /usr/local; elsewhere put it on PYTHONPATH).
set(MESHSWAP_PYTHON_INSTALL_DIR lib/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/dist-packages/meshswap
  CACHE STRING "Where cmake --install puts the Python package, under the prefix")
install(TARGETS _meshswap LIBRARY DESTINATION ${MESHSWAP_PYTHON_INSTALL_DIR})
install(FILES meshswap/__init__.py DESTINATION ${MESHSWAP_PYTHON_INSTALL_DIR})
