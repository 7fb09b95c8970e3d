# ctest entries of the ParaView plugin (added by ParaView/CMakeLists.txt).
# Each runs run_case.py, which starts every ParaView process under its own
# Xvfb and a timeout, inside pv-run (scripts/setup-paraview.sh).
get_filename_component(_pv_build "${CMAKE_BINARY_DIR}/.." ABSOLUTE)
set(_run "${CMAKE_CURRENT_SOURCE_DIR}/run_case.py")
set(_common --build "${_pv_build}" --data "${TETVOLUME_DATA_DIR}")

function (tetvolume_paraview_test name timeout)
  add_test(NAME "ParaView.${name}"
    COMMAND "${TETVOLUME_TEST_PYTHON}" "${_run}" ${ARGN} ${_common}
            --out "${CMAKE_CURRENT_BINARY_DIR}/${name}")
  set_tests_properties("ParaView.${name}" PROPERTIES TIMEOUT ${timeout} LABELS "paraview")
endfunction ()

# 1 rank: LOX post, four cameras (oblique, parallel, close-up with the near
# plane in the mesh, eye deep inside), against the exact reference and the
# reviewed baselines, both mappers within 2/255 (the cell projection is
# watertight: README "Accuracy").
tetvolume_paraview_test("Serial.LOX.raycast" 900 serial --mesh lox --mapper raycast)
tetvolume_paraview_test("Serial.LOX.cellproj" 900 serial --mesh lox --mapper cellproj)
# 2 ranks against 1 rank, every pixel, LOX post and Blunt Fin, both mappers,
# all four cameras.
foreach (mapper raycast cellproj)
  tetvolume_paraview_test("MPI2.LOX.${mapper}" 1500 mpi --ranks 2 --mesh lox --mapper ${mapper})
  tetvolume_paraview_test("MPI2.BluntFin.${mapper}" 1500 mpi --ranks 2 --mesh bluntfin
    --mapper ${mapper})
endforeach ()
# 4 ranks against 1 rank, every pixel, within the same 2/255.  They fail in
# ParaView 5.11 (worst 3-4/255, up to 103 of 16,384 pixels, 4-rank pictures
# darker: IceT blends 8-bit images with truncating integer arithmetic, once
# per rank boundary a ray crosses; docs/SCALING.md "Compositing"), so they
# stay disabled (listed as "Disabled" by ctest, not passed) until the
# compositing is exact; -DTETVOLUME_PARAVIEW_MPI4=ON runs them.
option(TETVOLUME_PARAVIEW_MPI4 "Run the 4-rank ParaView comparisons (fail in 5.11: IceT 8-bit blending)" OFF)
foreach (mapper raycast cellproj)
  foreach (mesh lox bluntfin)
    set(_name "MPI4.${mesh}.${mapper}")
    string(REPLACE "lox" "LOX" _name "${_name}")
    string(REPLACE "bluntfin" "BluntFin" _name "${_name}")
    tetvolume_paraview_test("${_name}" 1800 mpi --ranks 4 --mesh ${mesh} --mapper ${mapper}
      --timeout 700)
    if (NOT TETVOLUME_PARAVIEW_MPI4)
      set_tests_properties("ParaView.${_name}" PROPERTIES DISABLED TRUE)
    endif ()
  endforeach ()
endforeach ()
# Shading (TetVolume Shade) on 2 ranks against 1 rank, and unlike unshaded.
tetvolume_paraview_test("MPI2.LOX.raycast.shaded" 1200 mpi --ranks 2 --mesh lox --mapper raycast
  --shade --cameras oblique,closeup)
tetvolume_paraview_test("ClientServer" 900 clientserver --mesh lox --mapper raycast
  --cameras oblique)
# Bad input (bad_input.py): one clear message per rank, no crash, no hang.
# Ghost cells and a Wavelet's pieces: 2 ranks against 1 at every pixel.
# Not here: "pieces" (the ray caster at an unmerged seam; README).
tetvolume_paraview_test("BadInput.MPI2" 1800 badinput --ranks 2 --mesh post --timeout 300
  --cases surface,surfaceonerank,empty,tiny1,tiny5,mixed,noarray,piecenoarray,cellscalars,piecesmerged,ghosts)
# A handful of tets and a rank-local problem on 4 ranks.
tetvolume_paraview_test("BadInput.MPI4" 900 badinput --ranks 4 --mesh post --timeout 300
  --cases tiny1,tiny5,surfaceonerank,noarray)
