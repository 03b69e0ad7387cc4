include(GoogleTest)

# One test executable per area; each area's folder owns its CMakeLists.txt.
foreach(area unit/core unit/planning unit/scenario unit/refine unit/report integration system)
  add_subdirectory(${area})
endforeach()

# libFuzzer targets (clang only): deploy/sanitize.sh builds and runs them.
if(IGMPC_FUZZ)
  add_subdirectory(fuzz)
endif()
