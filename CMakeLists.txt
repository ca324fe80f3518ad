cmake_minimum_required(VERSION 3.20)
project(dfdrl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DFDRL_NATIVE "Compile for the host's vector extensions (-march=native)" ON)
option(DFDRL_BUILD_TESTS "Build the test suite" ON)
option(DFDRL_PYTHON "Build the Python module (pybind11; docs/python.md)" ON)
if(DFDRL_NATIVE)
  add_compile_options(-march=native)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Binaries find libdfdrl by a path relative to themselves (bin/ and lib/ side by side, in the build
# tree and in an install), so that a moved build tree and an installed prefix run as they are.
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)

# One shared library built from the modules under lib/; each module is an OBJECT
# library so that target_link_libraries between them enforces the dependency direction.
add_subdirectory(lib)
add_subdirectory(applications)
if(DFDRL_PYTHON)
  add_subdirectory(python)
endif()

if(DFDRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
# The Allrun scripts' shell functions live beside the applications they run.
configure_file(etc/RunFunctions ${CMAKE_BINARY_DIR}/bin/RunFunctions COPYONLY)

# cmake --install build --prefix P: P/bin (applications, RunFunctions, dfPlot), P/lib (libdfdrl),
# P/python/dfdrl (the Python module),
# P/share/dfdrl/etc/bashrc and P/share/dfdrl/tutorials, all that running a tutorial needs.
install(FILES etc/RunFunctions DESTINATION bin)
install(FILES etc/bashrc DESTINATION share/dfdrl/etc)
install(DIRECTORY tutorials/ DESTINATION share/dfdrl/tutorials USE_SOURCE_PERMISSIONS
        PATTERN .gitignore EXCLUDE)
# A tutorial run in place leaves its outputs in the source tree: its own Allclean removes them
# from the installed copy.
install(CODE [[
  file(GLOB cleaners "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}/share/dfdrl/tutorials/*/*/Allclean"
                     "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}/share/dfdrl/tutorials/*/Allclean")
  foreach(cleaner ${cleaners})
    execute_process(COMMAND ${cleaner} OUTPUT_QUIET COMMAND_ERROR_IS_FATAL ANY)
  endforeach()
]])
