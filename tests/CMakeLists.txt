include(GoogleTest)

# One test executable per area; each area's folder owns its CMakeLists.txt.
foreach(area unit/core unit/planning unit/scenario unit/refine unit/report integration system)
  if(area STREQUAL "system" AND NOT IGMPC_BUILD_RUNTIME)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
