# Modules and their one-way dependencies (see docs/architecture.md).  Each module is an
# OBJECT library in one of two shared libraries: `dfdrl`, the flow (core to control), and `dfdrlRL`,
# the agents and the RL environment (rl, drl), which links `dfdrl`.  A flow solver links `dfdrl` only
# and loads `dfdrlRL` when a case asks for a trained controller (core/Libraries.hpp).
# tests/checkLayering.cmake checks that no source includes a module it does not list here, and that
# no module of `dfdrl` depends on one of `dfdrlRL`.

function(dfdrl_module name)
  cmake_parse_arguments(M "" "LIBRARY" "DEPENDS;EXTERNAL" ${ARGN})
  if(NOT M_LIBRARY)
    set(M_LIBRARY dfdrl)
  endif()
  set_property(GLOBAL PROPERTY DFDRL_LIBRARY_${name} ${M_LIBRARY})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  set_property(GLOBAL PROPERTY DFDRL_DEPS_${name} ${M_DEPENDS})
  if(NOT sources) # a module still being written: header-only or empty
    add_library(dfdrl_${name} INTERFACE)
    target_include_directories(dfdrl_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    foreach(dep ${M_DEPENDS})
      target_link_libraries(dfdrl_${name} INTERFACE dfdrl_${dep})
    endforeach()
    target_link_libraries(dfdrl_${name} INTERFACE ${M_EXTERNAL})
    set_property(GLOBAL APPEND PROPERTY DFDRL_ALL_MODULES ${name})
    set_property(GLOBAL APPEND PROPERTY DFDRL_MODULES_${M_LIBRARY} ${name})
    return()
  endif()
  add_library(dfdrl_${name} OBJECT ${sources})
  set_target_properties(dfdrl_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(dfdrl_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(dep ${M_DEPENDS})
    target_link_libraries(dfdrl_${name} PUBLIC dfdrl_${dep})
  endforeach()
  target_link_libraries(dfdrl_${name} PUBLIC ${M_EXTERNAL})
  set_property(GLOBAL APPEND PROPERTY DFDRL_ALL_MODULES ${name})
  set_property(GLOBAL APPEND PROPERTY DFDRL_MODULES_${M_LIBRARY} ${name})
endfunction()

dfdrl_module(core EXTERNAL Eigen3::Eigen fmt::fmt Threads::Threads ${CMAKE_DL_LIBS})
# core/Version.hpp's definition, generated from `git describe` now and before every build
set(version_cpp ${CMAKE_BINARY_DIR}/generated/Version.cpp)
set(write_version ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${version_cpp}
    -DPROJECT_VERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/WriteVersion.cmake)
execute_process(COMMAND ${write_version})
add_custom_target(dfdrl_version COMMAND ${write_version} BYPRODUCTS ${version_cpp}
                  COMMENT "Version from git describe")
target_sources(dfdrl_core PRIVATE ${version_cpp})
add_dependencies(dfdrl_core dfdrl_version)
dfdrl_module(io DEPENDS core EXTERNAL ${DFDRL_YAML_TARGET})
dfdrl_module(mesh DEPENDS core io)
dfdrl_module(linalg DEPENDS core EXTERNAL SuiteSparse::CHOLMOD)
dfdrl_module(fields DEPENDS core io mesh)
dfdrl_module(finiteVolume DEPENDS core io mesh linalg fields)
dfdrl_module(solvers DEPENDS core io mesh linalg fields finiteVolume)
dfdrl_module(postProcessing DEPENDS core io mesh fields finiteVolume)
dfdrl_module(run DEPENDS core io mesh linalg fields finiteVolume solvers postProcessing)
dfdrl_module(control DEPENDS core io mesh linalg fields finiteVolume solvers postProcessing run)
dfdrl_module(rl DEPENDS core io LIBRARY dfdrlRL)
dfdrl_module(drl DEPENDS core io mesh linalg fields finiteVolume solvers postProcessing run control rl
             LIBRARY dfdrlRL)

# Linking an OBJECT library directly puts its objects into the shared library (not into its users).
# --no-undefined: a module of `dfdrl` calling into `dfdrlRL` fails to link, not to load.
foreach(lib dfdrl dfdrlRL)
  add_library(${lib} SHARED)
  # build/lib beside build/bin: the binaries' $ORIGIN/../lib (top-level CMakeLists.txt)
  set_target_properties(${lib} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  target_link_options(${lib} PRIVATE -Wl,--no-undefined)
  install(TARGETS ${lib} LIBRARY DESTINATION lib)
  get_property(modules GLOBAL PROPERTY DFDRL_MODULES_${lib})
  foreach(m ${modules})
    target_link_libraries(${lib} PUBLIC dfdrl_${m})
  endforeach()
endforeach()
target_link_libraries(dfdrlRL PUBLIC dfdrl)
get_property(all_modules GLOBAL PROPERTY DFDRL_ALL_MODULES)

# Write the declared dependency table for the layering test.
set(table "")
foreach(m ${all_modules})
  get_property(deps GLOBAL PROPERTY DFDRL_DEPS_${m})
  string(REPLACE ";" "," deps "${deps}") # file(STRINGS) would split lines at ';'
  get_property(lib GLOBAL PROPERTY DFDRL_LIBRARY_${m})
  string(APPEND table "${m}:${lib}:${deps}\n")
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/moduleDependencies.txt "${table}")
