# The Python module `dfdrl` (docs/python.md): python/dfdrl/*.py and the C++ core _dfdrl built
# with pybind11, laid out as build/python/dfdrl/ (and PREFIX/python/dfdrl/ by an install), beside
# bin/ and lib/; etc/bashrc puts that python/ folder on PYTHONPATH.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "dfdrl: the Python module needs pybind11 (Debian: pybind11-dev, installed by "
                      "etc/install-dependencies.sh), or configure with -DDFDRL_PYTHON=OFF")
endif()

set(package_dir ${CMAKE_BINARY_DIR}/python/dfdrl)
pybind11_add_module(_dfdrl src/Module.cpp)
target_link_libraries(_dfdrl PRIVATE dfdrlRL)
set_target_properties(_dfdrl PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  BUILD_RPATH "$ORIGIN/../../lib"
  INSTALL_RPATH "$ORIGIN/../../lib")

file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dfdrl/*.py)
foreach(source ${python_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${package_dir}/${name} COPYONLY)
endforeach()

install(TARGETS _dfdrl LIBRARY DESTINATION python/dfdrl)
install(FILES ${python_sources} DESTINATION python/dfdrl)
