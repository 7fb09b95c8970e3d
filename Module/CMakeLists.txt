# The pure-Python half of the `tetvolume` package sits beside the wrapped
# module in the build tree, so the build tree is importable as it is.  The
# package has subpackages (tetvolume/bench/), so the files are found
# recursively and keep their folders.
file(GLOB_RECURSE tetvolume_python_files RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}/tetvolume"
  CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tetvolume/*.py")
# A file removed or moved in the source (bench.py became bench/) must not
# linger in the build tree, where it would still import.  CONFIGURE_DEPENDS
# re-runs this when the file list changes.
set(tetvolume_python_build_dir "${CMAKE_BINARY_DIR}/${TETVOLUME_PYTHON_DESTINATION}/tetvolume")
file(GLOB_RECURSE tetvolume_python_stale RELATIVE "${tetvolume_python_build_dir}"
  "${tetvolume_python_build_dir}/*.py")
if (tetvolume_python_stale)
  list(REMOVE_ITEM tetvolume_python_stale ${tetvolume_python_files})
endif ()
foreach (stale IN LISTS tetvolume_python_stale)
  file(REMOVE "${tetvolume_python_build_dir}/${stale}")
endforeach ()
set(tetvolume_python_outputs)
foreach (pyfile IN LISTS tetvolume_python_files)
  get_filename_component(subdir "${pyfile}" DIRECTORY)
  set(out_dir "${tetvolume_python_build_dir}/${subdir}")
  set(out "${tetvolume_python_build_dir}/${pyfile}")
  add_custom_command(
    OUTPUT  "${out}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${out_dir}"
    COMMAND "${CMAKE_COMMAND}" -E copy_if_different
            "${CMAKE_CURRENT_SOURCE_DIR}/tetvolume/${pyfile}" "${out}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tetvolume/${pyfile}")
  list(APPEND tetvolume_python_outputs "${out}")
  install(FILES "tetvolume/${pyfile}"
    DESTINATION "${TETVOLUME_PYTHON_DESTINATION}/tetvolume/${subdir}")
endforeach ()
add_custom_target(tetvolume_python_package ALL DEPENDS ${tetvolume_python_outputs})
