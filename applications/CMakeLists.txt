# The RL applications (applications/drl/) link the RL library; the solvers and utilities only the flow
# library (cylinderFoamDRL loads the RL library when a case names a trained controller).
function(dfdrl_application name dir)
  add_executable(${name} ${dir}/${name}.cpp)
  get_filename_component(kind ${dir} DIRECTORY)
  get_filename_component(kind ${kind} NAME)
  if(kind STREQUAL "drl")
    target_link_libraries(${name} PRIVATE dfdrlRL)
  else()
    target_link_libraries(${name} PRIVATE dfdrl)
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

file(GLOB app_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*/*)
foreach(d ${app_dirs})
  get_filename_component(app ${d} NAME)
  if(EXISTS ${d}/${app}.cpp)
    dfdrl_application(${app} ${d})
  elseif(EXISTS ${d}/${app}.py)
    # A Python utility (dfPlot) goes into bin/ without its suffix and executable, so that it runs like
    # the C++ applications; configure_file copies it again whenever it changes.
    configure_file(${d}/${app}.py ${CMAKE_BINARY_DIR}/bin/${app} COPYONLY
                   FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                    WORLD_READ WORLD_EXECUTE)
    install(PROGRAMS ${d}/${app}.py DESTINATION bin RENAME ${app})
  endif()
endforeach()
