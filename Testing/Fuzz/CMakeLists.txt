# The libFuzzer build: clang, coverage and sanitizers on the code under test
# (mesh preparation and the sort), compiled in rather than linked from the
# module so that libFuzzer sees their branches.  Configured and built by
# run-fuzzer.sh; needs clang and its compiler-rt (Debian: clang-14,
# libclang-rt-14-dev).
cmake_minimum_required(VERSION 3.16)
project(TetVolumeFuzz CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonMath CommonSystem
  FiltersGeneral RenderingCore RenderingVolume)
find_package(glm REQUIRED)
set(src "${CMAKE_CURRENT_SOURCE_DIR}/../../Rendering")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/vtkRenderingTetVolumeModule.h"
  "#ifndef vtkRenderingTetVolumeModule_h\n#define vtkRenderingTetVolumeModule_h\n"
  "#define VTKRENDERINGTETVOLUME_EXPORT\n#endif\n")
add_executable(FuzzTetMesh FuzzTetMesh.cxx "${src}/vtkTetMesh.cxx" "${src}/vtkTetKdTree.cxx"
  "${src}/vtkTetPointLocator.cxx"
  "${src}/vtkMPVONCVisibilitySort.cxx")
target_include_directories(FuzzTetMesh PRIVATE "${CMAKE_CURRENT_BINARY_DIR}" "${src}")
target_compile_options(FuzzTetMesh PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined)
target_link_options(FuzzTetMesh PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(FuzzTetMesh PRIVATE ${VTK_LIBRARIES} glm::glm)
