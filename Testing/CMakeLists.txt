# C++ tests: one driver, one ctest entry per test.  Image tests compare
# against Testing/Data/Baseline; -T points at a scratch folder in the build
# tree (never the baseline folder, or a test would overwrite its own baseline).
set(TETVOLUME_DATA_DIR "${CMAKE_SOURCE_DIR}/Data")
set(TETVOLUME_BASELINE_DIR "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline")
set(TETVOLUME_TEMP_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${TETVOLUME_TEMP_DIR}")

set(tetvolume_cxx_tests
  TestTetMesh
  TestTetPreIntegration
  TestGPUTetraRayCastAccuracy
  TestGPUTetraRayCastMapper
  TestGPUTetraRayCastBadInput
  TestGPUTetraRayCastLifecycle
  TestGPUTetraRayCastWatertight
  TestMPVONCVisibilitySort
  TestHostileInput
  TestTetVolumeReference
  TestGPUCellProjectionAccuracy
  TestGPUCellProjectionMapper
  TestGPUCellProjectionBadInput
  TestGPUCellProjectionLifecycle
  TestGPUCellProjectionProjectedTetrahedra
  TestTetHeadlessRenderWindow

  TestGPUCellProjectionWatertight
  TestGPUTetraRayCastInteractive
  TestGPUCellProjectionInteractive
  TestTetVolumeTimeSeries
  TestGPUClippingPlanes
  TestTetVolumeShading
  )
set(tetvolume_test_sources)
foreach (test IN LISTS tetvolume_cxx_tests)
  list(APPEND tetvolume_test_sources "${test}.cxx")
endforeach ()
# Test function names come from the bare file names; the files sit in Cxx/.
create_test_sourcelist(tetvolume_driver_sources TetVolumeCxxTests.cxx ${tetvolume_test_sources})
list(TRANSFORM tetvolume_driver_sources REPLACE "^(Test[^/]*\\.cxx)$" "Cxx/\\1")
add_executable(TetVolumeCxxTests ${tetvolume_driver_sources} Cxx/TetVolumeTestUtilities.cxx
  Cxx/TetVolumeBadInputCases.cxx Cxx/TetVolumeLifecycleCases.cxx Cxx/TetVolumeWatertightBox.cxx
  Cxx/TetVolumeInteractiveCases.cxx)
target_include_directories(TetVolumeCxxTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Cxx")
target_link_libraries(TetVolumeCxxTests PRIVATE
  TetVolume::RenderingTetVolume glm::glm
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral
  VTK::FiltersSources VTK::IOImage VTK::IOLegacy VTK::IOXML VTK::IOParallel VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingVolume VTK::RenderingVolumeOpenGL2 VTK::TestingRendering
  VTK::InteractionStyle VTK::opengl)
target_compile_definitions(TetVolumeCxxTests PRIVATE
  "TETVOLUME_DATA_DIR=\"${TETVOLUME_DATA_DIR}\"")
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(TetVolumeCxxTests PRIVATE -Wall -Wextra)
endif ()
vtk_module_autoinit(TARGETS TetVolumeCxxTests MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle
  TetVolume::RenderingTetVolume)

foreach (test IN LISTS tetvolume_cxx_tests)
  add_test(NAME "Cxx.${test}"
    COMMAND TetVolumeCxxTests ${test}
      -D "${TETVOLUME_DATA_DIR}" -V "${TETVOLUME_BASELINE_DIR}/${test}.png"
      -T "${TETVOLUME_TEMP_DIR}" ${${test}_ARGS})
  if (test MATCHES "GPU|Hostile|Headless|TimeSeries|Shading")
    set(labels "cxx;gl")
  else ()
    set(labels "cxx")
  endif ()
  set_tests_properties("Cxx.${test}" PROPERTIES TIMEOUT 600 LABELS "${labels}")
endforeach ()

# The GL tests once more without an X display (DISPLAY unset; `make test`
# runs these outside xvfb-run), through vtkTetHeadlessRenderWindow: with
# OSMesa, preloaded ahead of libGL with a glXGetProcAddressARB that hands
# GLEW OSMesa's functions (Cxx/TetVolumeOSMesaPreload.cxx), and with EGL.
# Same baselines and bounds.  Not labelled cxx/gl (nor egl: ctest's -L gl is
# a regular expression): the sanitizer run keeps to the X window (ASan must
# come first in the process, before any preload).
add_library(TetVolumeOSMesaPreload MODULE Cxx/TetVolumeOSMesaPreload.cxx)
target_link_libraries(TetVolumeOSMesaPreload PRIVATE ${CMAKE_DL_LIBS})
# The image tests (baselines) and the window's own run on both; the slower
# exact-reference tests on OSMesa only, to keep CI's time down.
set(tetvolume_offscreen_tests
  TestGPUTetraRayCastMapper
  TestGPUCellProjectionMapper
  TestGPUCellProjectionProjectedTetrahedra
  TestGPUTetraRayCastLifecycle
  TestGPUCellProjectionLifecycle
  TestTetHeadlessRenderWindow)
set(tetvolume_offscreen_osmesa_tests ${tetvolume_offscreen_tests}
  TestGPUTetraRayCastAccuracy
  TestGPUCellProjectionAccuracy
  TestGPUTetraRayCastWatertight
  TestHostileInput)
set(tetvolume_offscreen_egl_tests ${tetvolume_offscreen_tests})
set(tetvolume_offscreen_osmesa_env
  "TETVOLUME_HEADLESS=osmesa"
  "LD_PRELOAD=libOSMesa.so.8:$<TARGET_FILE:TetVolumeOSMesaPreload>")
set(tetvolume_offscreen_egl_env "TETVOLUME_HEADLESS=egl")
foreach (platform IN ITEMS OSMesa EGL)
  string(TOLOWER "${platform}" lower)
  foreach (test IN LISTS tetvolume_offscreen_${lower}_tests)
    add_test(NAME "Offscreen.${platform}.${test}"
      COMMAND TetVolumeCxxTests ${test}
        -D "${TETVOLUME_DATA_DIR}" -V "${TETVOLUME_BASELINE_DIR}/${test}.png"
        -T "${TETVOLUME_TEMP_DIR}/${lower}" ${${test}_ARGS})
    set_tests_properties("Offscreen.${platform}.${test}" PROPERTIES TIMEOUT 600
      LABELS "offscreen;${platform}"
      ENVIRONMENT "${tetvolume_offscreen_${lower}_env}"
      ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
  endforeach ()
endforeach ()
file(MAKE_DIRECTORY "${TETVOLUME_TEMP_DIR}/osmesa" "${TETVOLUME_TEMP_DIR}/egl")

if (TETVOLUME_WRAP_PYTHON)
  set(TETVOLUME_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" CACHE FILEPATH
    "The Python that runs the pytest suite (the project's venv)")
  add_test(NAME Python.pytest
    COMMAND "${TETVOLUME_PYTHON_EXECUTABLE}" -m pytest -q -p no:cacheprovider
      "${CMAKE_CURRENT_SOURCE_DIR}/Python")
  set(tetvolume_pytest_env
    "PYTHONPATH=${CMAKE_BINARY_DIR}/${TETVOLUME_PYTHON_DESTINATION}"
    "TETVOLUME_DATA_DIR=${TETVOLUME_DATA_DIR}"
    "TETVOLUME_BASELINE_DIR=${TETVOLUME_BASELINE_DIR}"
    "TETVOLUME_TEMP_DIR=${TETVOLUME_TEMP_DIR}")
  set_tests_properties(Python.pytest PROPERTIES TIMEOUT 1200 LABELS python
    ENVIRONMENT "${tetvolume_pytest_env}")
  # The pyvista helper and the CLI's rendering once more with DISPLAY unset
  # (the headless window through EGL); a context that cannot be made fails
  # the run instead of skipping its tests.
  add_test(NAME Offscreen.Python.pytest
    COMMAND "${TETVOLUME_PYTHON_EXECUTABLE}" -m pytest -q -p no:cacheprovider
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_add_volume.py"
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_cli.py"
      -k "add_volume or render_spx_png or plot3d_pair or test_demo or without_display or install or stderr")
  set_tests_properties(Offscreen.Python.pytest PROPERTIES TIMEOUT 1200 LABELS "offscreen;python"
    ENVIRONMENT "${tetvolume_pytest_env};TETVOLUME_TEST_REQUIRE_OPENGL=1"
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endif ()

# find_package(TetVolume) from the install tree, in a downstream project.
add_test(NAME Install.FindPackage
  COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Downstream"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Downstream/run.cmake")
set_tests_properties(Install.FindPackage PROPERTIES TIMEOUT 600 LABELS install)

# Fuzzing: the corpus and every crash ever found replay as a regression test
# with the normal build; with clang around, libFuzzer also runs a bounded
# number of new iterations (Testing/Fuzz/run-fuzzer.sh).
add_executable(TetVolumeFuzzReplay Fuzz/FuzzTetMesh.cxx)
target_compile_definitions(TetVolumeFuzzReplay PRIVATE TETVOLUME_FUZZ_REPLAY)
target_link_libraries(TetVolumeFuzzReplay PRIVATE TetVolume::RenderingTetVolume
  VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::RenderingCore)
add_test(NAME Fuzz.Replay COMMAND TetVolumeFuzzReplay
  "${CMAKE_CURRENT_SOURCE_DIR}/Data/Fuzz/corpus" "${CMAKE_CURRENT_SOURCE_DIR}/Data/Fuzz/regressions")
set_tests_properties(Fuzz.Replay PROPERTIES TIMEOUT 300 LABELS "cxx")
find_program(TETVOLUME_CLANGXX NAMES clang++-14 clang++)
if (TETVOLUME_CLANGXX AND NOT TETVOLUME_SANITIZE)
  add_test(NAME Fuzz.LibFuzzer
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/run-fuzzer.sh" "${CMAKE_BINARY_DIR}/fuzz" 20000)
  set_tests_properties(Fuzz.LibFuzzer PROPERTIES TIMEOUT 900 LABELS fuzz)
endif ()
