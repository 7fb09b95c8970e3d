# TetVolumeGPUBench: the C++ benchmark that `make gpu-bundle` ships (see
# Benchmarks/README.md).  It links only what it uses, so the bundle stays small.
add_executable(TetVolumeGPUBench TetVolumeGPUBench.cxx)
target_link_libraries(TetVolumeGPUBench PRIVATE
  TetVolume::RenderingTetVolume
  VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::FiltersGeneral
  VTK::IOImage VTK::IOParallel VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume
  VTK::RenderingVolumeOpenGL2 VTK::glew VTK::opengl)
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(TetVolumeGPUBench PRIVATE -Wall -Wextra)
endif ()
vtk_module_autoinit(TARGETS TetVolumeGPUBench MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 TetVolume::RenderingTetVolume)

# Builds the bundle and runs it at 64x64 with the system's VTK hidden
# (Benchmarks/test-gpu-bundle.sh; about a minute here).
if (TETVOLUME_BUILD_TESTING)
  add_test(NAME Bench.GPUBundle
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test-gpu-bundle.sh"
      "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}")
  set_tests_properties(Bench.GPUBundle PROPERTIES TIMEOUT 600 LABELS "bundle"
    SKIP_RETURN_CODE 77)
endif ()
