# The TetVolume ParaView plugin: both mappers in the Volume representation
# of unstructured grids.  A project of its own, built against ParaView's VTK
# (9.2 in ParaView 5.11), beside the VTK 9.1 build of the top level; it
# builds the module in ../Rendering a second time, unchanged.
cmake_minimum_required(VERSION 3.16)
project(TetVolumeParaView VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# Python first: ParaView's exported Python targets need it, and without it a
# bare find_package(ParaView) asks for Qt5's development files.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(ParaView REQUIRED COMPONENTS RemotingViews)
find_package(glm REQUIRED)

include(GNUInstallDirs)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
# Shared, or paraview_plugin_build makes a static plugin nobody can load.
set(BUILD_SHARED_LIBS ON)

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  tetvolume_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS                  ${tetvolume_plugins}
  RUNTIME_DESTINATION      "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION      "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY     "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS_FILE_NAME        "tetvolume.plugins.xml"
  # The XML documentation step needs Qt5's help tools.
  DISABLE_XML_DOCUMENTATION ON)

# The plugin's tests (Testing/ParaView): pvbatch on 1 and 2 ranks, pvserver,
# bad input; they need our VTK 9.1 build's Python for the exact reference.
option(TETVOLUME_PARAVIEW_TESTING "Add the ParaView plugin's tests" ON)
if (TETVOLUME_PARAVIEW_TESTING)
  set(TETVOLUME_TEST_PYTHON "" CACHE FILEPATH "Python with the tetvolume package of the VTK 9.1 build")
  set(TETVOLUME_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../Data" CACHE PATH "The datasets")
  if (NOT TETVOLUME_TEST_PYTHON)
    message(FATAL_ERROR "TETVOLUME_TEST_PYTHON is not set (the Makefile's .venv/bin/python)")
  endif ()
  enable_testing()
  add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../Testing/ParaView" Testing)
endif ()
