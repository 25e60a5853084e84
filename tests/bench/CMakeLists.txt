# The paper reproduction (./run paper), in small: one round of Hole, every way.
add_test(NAME PaperReproduction.HoleInOneRound
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_reproduce.sh ${PROJECT_BINARY_DIR} ${MESHSWAP_SHARED_DATA})
set_tests_properties(PaperReproduction.HoleInOneRound PROPERTIES TIMEOUT 600)
