cmake_minimum_required(VERSION 3.16)
project(TetVolume VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(TETVOLUME_BUILD_TESTING "Build the tests" ON)
option(TETVOLUME_WRAP_PYTHON "Wrap the module for Python" ON)
option(TETVOLUME_BUILD_BENCHMARKS "Build the C++ benchmark of make gpu-bundle (Benchmarks/)" ON)
set(TETVOLUME_SANITIZE "" CACHE STRING "Sanitizers for the module and tests, e.g. address;undefined")

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem
  FiltersCore FiltersGeneral RenderingCore RenderingOpenGL2 RenderingVolume
  RenderingVolumeOpenGL2 FiltersSources IOLegacy IOXML IOParallel IOImage ImagingCore
  TestingRendering InteractionStyle WrappingPythonCore)
find_package(glm REQUIRED)

if (TETVOLUME_SANITIZE)
  string(REPLACE ";" "," _tetvolume_sanitizers "${TETVOLUME_SANITIZE}")
  add_compile_options(-fsanitize=${_tetvolume_sanitizers} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${_tetvolume_sanitizers})
endif ()

include(GNUInstallDirs)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")

# VTK's module system: the module lives in Rendering/ (see README).
set(BUILD_SHARED_LIBS ON)
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/vtk.module"
  REQUEST_MODULES   TetVolume::RenderingTetVolume
  PROVIDES_MODULES  tetvolume_modules
  ENABLE_TESTS      OFF)
vtk_module_build(
  MODULES             ${tetvolume_modules}
  INSTALL_EXPORT      TetVolume
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/tetvolume"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/TetVolume"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/TetVolume"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/TetVolume"
  LIBRARY_NAME_SUFFIX "${TetVolume_VERSION_MAJOR}.${TetVolume_VERSION_MINOR}"
  VERSION             "${TetVolume_VERSION}"
  SOVERSION           "1"
  TEST_DIRECTORY_NAME "NONE")

# Python: the wrapped classes and the pure-Python layer form one package.
if (TETVOLUME_WRAP_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
  set(TETVOLUME_PYTHON_DESTINATION "python")
  vtk_module_wrap_python(
    MODULES             ${tetvolume_modules}
    TARGET              TetVolume::Python
    INSTALL_EXPORT      TetVolumePython
    PYTHON_PACKAGE      "tetvolume"
    MODULE_DESTINATION  "${TETVOLUME_PYTHON_DESTINATION}"
    CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/TetVolume"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    BUILD_STATIC        OFF)
  add_subdirectory(Module)
endif ()

# The CMake package for downstream projects: find_package(TetVolume).
include(CMakePackageConfigHelpers)
configure_package_config_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/Module/cmake/TetVolumeConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/TetVolumeConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/TetVolume")
write_basic_package_version_file(
  "${CMAKE_CURRENT_BINARY_DIR}/TetVolumeConfigVersion.cmake"
  VERSION ${TetVolume_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/TetVolumeConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/TetVolumeConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/TetVolume")

if (TETVOLUME_BUILD_TESTING)
  include(CTest)
  enable_testing()
  add_subdirectory(Testing)
endif ()

# After the tests: the benchmark's bundle test needs enable_testing().
if (TETVOLUME_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif ()
