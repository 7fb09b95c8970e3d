# Shaders are plain .glsl files, turned into C strings at build time.
set(tetvolume_shaders
  glsl/vtkTetCommon.glsl
  glsl/vtkTetSideTests.glsl
  glsl/vtkTetPreIntegration.glsl
  glsl/vtkTetClip.glsl
  glsl/vtkTetShading.glsl
  glsl/vtkTetRayCastEntryVS.glsl
  glsl/vtkTetRayCastEntryFS.glsl
  glsl/vtkTetRayCastWalkFS.glsl
  glsl/vtkTetRayCastMaskFS.glsl
  glsl/vtkTetCompositeFS.glsl
  glsl/vtkTetProjectionVS.glsl
  glsl/vtkTetProjectionFS.glsl
  glsl/vtkTetScalarMergeVS.glsl
  glsl/vtkTetScalarMergeFS.glsl
  glsl/vtkTetReduceDepthFS.glsl
  glsl/vtkTetUpsampleFS.glsl
  )
set(tetvolume_shader_sources)
set(tetvolume_shader_headers)
foreach (shader IN LISTS tetvolume_shaders)
  vtk_encode_string(
    INPUT         "${shader}"
    EXPORT_SYMBOL "VTKRENDERINGTETVOLUME_NO_EXPORT"
    EXPORT_HEADER "vtkRenderingTetVolumeModule.h"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND tetvolume_shader_sources "${source}")
  list(APPEND tetvolume_shader_headers "${header}")
endforeach ()
# The constants C++ and GLSL share: one file, included by the C++ and pasted
# into every shader (vtkTetGLUtilities::ComposeShader).
vtk_encode_string(
  INPUT         vtkTetSharedConstants.h
  NAME          vtkTetSharedConstantsGLSL
  EXPORT_SYMBOL "VTKRENDERINGTETVOLUME_NO_EXPORT"
  EXPORT_HEADER "vtkRenderingTetVolumeModule.h"
  HEADER_OUTPUT header
  SOURCE_OUTPUT source)
list(APPEND tetvolume_shader_sources "${source}")
list(APPEND tetvolume_shader_headers "${header}")

set(classes
  vtkGPUCellProjectionMapper
  vtkGPUTetraRayCastMapper
  vtkMPVONCVisibilitySort
  vtkTetBufferTexture
  vtkTetCompositePass
  vtkTetHeadlessRenderWindow
  vtkTetMesh
  vtkTetMeshBuffers
  vtkTetOpaqueDepth
  vtkTetPreIntegrationTable
  vtkTetTransferFunction
  vtkTetVolumeMapper
  vtkTetVolumeReference
  )

# Helpers (GLM in an interface, or GL internals): neither
# installed nor wrapped.
set(private_classes
  vtkTetFrame
  vtkTetGLUtilities
  vtkTetHeadlessWindowFactory
  vtkTetKdTree
  vtkTetPointLocator
  vtkTetRayCastEntryMask
  vtkTetReducedImage
  vtkTetScalarMerge
  vtkTetSegmentIntegral
  vtkTetLighting
  )
set(private_headers
  vtkTetGLM.h
  vtkTetSharedConstants.h
  )

vtk_module_add_module(TetVolume::RenderingTetVolume
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  SOURCES ${tetvolume_shader_sources}
  PRIVATE_HEADERS ${tetvolume_shader_headers} ${private_headers}
  )
# EGL and OSMesa are opened with dlopen (vtkTetHeadlessRenderWindow): only
# their headers are needed to build, neither library to run.
vtk_module_link(TetVolume::RenderingTetVolume PRIVATE glm::glm ${CMAKE_DL_LIBS})
target_compile_definitions(RenderingTetVolume PRIVATE GLM_FORCE_CTOR_INIT)
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(RenderingTetVolume PRIVATE -Wall -Wextra)
endif ()
