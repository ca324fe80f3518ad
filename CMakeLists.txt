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
if(DFDRL_NATIVE)
  add_compile_options(-march=native)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)

# One shared library built from the modules under lib/; each module is an OBJECT
# library so that target_link_libraries between them enforces the dependency direction.
add_subdirectory(lib)
add_subdirectory(applications)

if(DFDRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
# The Allrun scripts' shell functions live beside the applications they run.
configure_file(etc/RunFunctions ${CMAKE_BINARY_DIR}/bin/RunFunctions COPYONLY)
