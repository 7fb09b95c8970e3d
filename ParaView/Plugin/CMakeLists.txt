paraview_add_plugin(TetVolume
  VERSION            "${PROJECT_VERSION}"
  MODULES            TetVolume::RenderingTetVolume TetVolume::RemotingTetVolume
  MODULE_FILES       "${CMAKE_CURRENT_SOURCE_DIR}/../../Rendering/vtk.module"
                     "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  SERVER_MANAGER_XML Representation/TetVolumeRepresentation.xml)
