# ogsgg_add_test(<module> <name> SOURCES ... LIBS ... [PROPERTIES <test property> <value> ...])
# Builds tests/<module>/<name>, links GoogleTest and registers every test case with ctest
# under "<module>/<name>.<Suite>.<Case>". Tests run from the repository root so that
# relative paths such as ontologies/teresa.owl and ../shared/reference resolve.
function(ogsgg_add_test module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  set(target "test_${module}_${name}")
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ogsgg_defaults ogsgg_test_support ${ARG_LIBS} GTest::gtest GTest::gmock)
  gtest_discover_tests(${target}
    TEST_PREFIX "${module}/${name}."
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    DISCOVERY_TIMEOUT 60
    PROPERTIES ${ARG_PROPERTIES})
endfunction()
