# One GoogleTest executable per folder of tests/ (mirroring lib/ modules, plus apps/ and
# tutorials/).  Every test is labelled `fast` unless its name starts with `Validation`,
# which gets the `validation` label instead (run with: ctest -L validation).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${test_dirs})
  if(NOT IS_DIRECTORY ${d})
    continue()
  endif()
  get_filename_component(group ${d} NAME)
  if(group STREQUAL "plugins") # libraries for controlDict's `libs`, built below
    continue()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${d}/*.cpp)
  if(NOT sources)
    continue()
  endif()
  set(exe test_${group})
  add_executable(${exe} ${sources})
  target_link_libraries(${exe} PRIVATE dfdrlRL GTest::gtest GTest::gtest_main)
  target_compile_definitions(${exe} PRIVATE
    DFDRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DFDRL_BINARY_DIR="${PROJECT_BINARY_DIR}"
    DFDRL_CMAKE_COMMAND="${CMAKE_COMMAND}")
  gtest_discover_tests(${exe}
    TEST_FILTER "-Validation*"
    PROPERTIES LABELS fast
    DISCOVERY_TIMEOUT 60)
  gtest_discover_tests(${exe}
    TEST_FILTER "Validation*"
    TEST_SUFFIX ".validation"
    PROPERTIES LABELS validation
    DISCOVERY_TIMEOUT 60)
endforeach()

# Python tests: one ctest per test method of a unittest file, found in the file so that the list
# cannot drift.  They run with Debian's /usr/bin/python3 (as dfPlot does) and exit 77 (skipped) when
# it lacks what they need.  add_python_tests(PREFIX FILE CLASS [FIXTURE name] [ENVIRONMENT VAR=value ...])
function(add_python_tests prefix file class)
  cmake_parse_arguments(ARG "" "FIXTURE" "ENVIRONMENT" ${ARGN})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(STRINGS ${file} methods REGEX "^    def test_[A-Za-z0-9_]+\\(")
  foreach(line ${methods})
    string(REGEX REPLACE "^    def (test_[A-Za-z0-9_]+)\\(.*" "\\1" method "${line}")
    string(REGEX REPLACE "^test_" "" name "${method}")
    if(EXISTS /usr/bin/python3)
      add_test(NAME ${prefix}.${name} COMMAND /usr/bin/python3 ${file} ${class}.${method})
    else()
      add_test(NAME ${prefix}.${name} COMMAND sh -c "echo 'no /usr/bin/python3'; exit 77")
    endif()
    set_tests_properties(${prefix}.${name} PROPERTIES LABELS fast SKIP_RETURN_CODE 77
                         ENVIRONMENT "${ARG_ENVIRONMENT}")
    if(ARG_FIXTURE)
      set_tests_properties(${prefix}.${name} PROPERTIES FIXTURES_REQUIRED ${ARG_FIXTURE})
    endif()
  endforeach()
endfunction()

# dfPlot (tests/plots/dfPlotTest.py).
add_python_tests(DfPlot ${CMAKE_CURRENT_SOURCE_DIR}/plots/dfPlotTest.py DfPlotTest
                 ENVIRONMENT DFPLOT=${CMAKE_BINARY_DIR}/bin/dfPlot)

# The Python module (tests/python/moduleTest.py), on one prepared copy of the quick tutorial, and
# the C++ reference its episodes are compared with.
if(DFDRL_PYTHON)
  add_executable(pythonEnvironmentReference python/reference/EnvironmentReference.cpp)
  target_link_libraries(pythonEnvironmentReference PRIVATE dfdrlRL)
  set(module_test ${CMAKE_CURRENT_SOURCE_DIR}/python/moduleTest.py)
  set(module_case ${CMAKE_CURRENT_BINARY_DIR}/python-module-case)
  set(module_env DFDRL_BIN=${CMAKE_BINARY_DIR}/bin DFDRL_CASE=${module_case}
      DFDRL_REFERENCE=$<TARGET_FILE:pythonEnvironmentReference> PYTHONPATH=${CMAKE_BINARY_DIR}/python)
  add_test(NAME PythonModule.prepareCase COMMAND /usr/bin/python3 ${module_test} prepare ${module_case})
  set_tests_properties(PythonModule.prepareCase PROPERTIES LABELS fast FIXTURES_SETUP pythonModuleCase
                       ENVIRONMENT "${module_env}")
  add_python_tests(PythonModule ${module_test} ModuleTest FIXTURE pythonModuleCase ENVIRONMENT ${module_env})
endif()

# Layering: no module includes a module it does not declare as a dependency in lib/CMakeLists.txt.
add_test(NAME layering.moduleDependencies
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/lib
          -DTABLE=${CMAKE_BINARY_DIR}/moduleDependencies.txt -P ${CMAKE_CURRENT_SOURCE_DIR}/checkLayering.cmake)
set_tests_properties(layering.moduleDependencies PROPERTIES LABELS fast)

# The sources are formatted by the checked-in .clang-format (skipped without clang-format).
add_test(NAME style.clangFormat COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checkFormat.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(style.clangFormat PROPERTIES LABELS fast SKIP_RETURN_CODE 77)

# The flow solver links no RL code (the RL library is loaded when a case names a trained controller).
add_test(NAME layering.flowSolverLinksNoRL
  COMMAND ${CMAKE_COMMAND} -DSOLVER=$<TARGET_FILE:cylinderFoamDRL> -DFLOW_LIBRARY=$<TARGET_FILE:dfdrl>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/checkFlowSolverLinks.cmake)
set_tests_properties(layering.flowSolverLinksNoRL PROPERTIES LABELS fast)

# A library as a user writes one for controlDict's `libs` (tests/apps/CaseLibrariesTest.cpp), built
# beside libdfdrl.so, where loadLibrary looks first.
add_library(dfdrlTestStepCounter SHARED plugins/StepCounterLibrary.cpp)
target_link_libraries(dfdrlTestStepCounter PRIVATE dfdrl)
set_target_properties(dfdrlTestStepCounter PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
add_dependencies(test_apps dfdrlTestStepCounter)

