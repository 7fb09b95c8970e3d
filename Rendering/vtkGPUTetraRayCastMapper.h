/**
 * @class   vtkGPUTetraRayCastMapper
 * @brief   GPU ray casting through tetrahedral meshes (Weiler et al. 2003).
 *
 * Every pixel's ray finds the boundary face where it enters the mesh by
 * rasterizing the boundary faces that face the eye (the only ones a ray can
 * enter through), then walks from tet to face-adjacent tet in the fragment
 * shader, integrating each tet's segment exactly against the transfer
 * function (see vtkTetPreIntegrationTable) and compositing front to back
 * until the opacity reaches OpacityThreshold.
 *
 * - Non-convex meshes: a ray that leaves the mesh looks for its next entry
 *   beyond the exit (depth peeling over the boundary faces), until an
 *   occlusion query says no pixel has one, or MaximumPeels (then a warning,
 *   once).  A ray that leaves through a face on the mesh's convex hull is
 *   done, and each later peel draws only the faces near rays that are not
 *   (vtkTetRayCastEntryMask); with none left the frame ends, so a convex
 *   mesh takes one entry pass.
 * - Perspective and parallel projection are exact; a camera inside the mesh
 *   starts its rays in the tet holding the eye (perspective) or at entry
 *   faces behind the near plane (parallel), and integrates from the near
 *   plane on.  An eye on the mesh's boundary to rounding, where float
 *   cannot tell which side of the faces there a ray leaves it on, starts
 *   each ray by a walk from a point just inside the mesh to the ray's
 *   near-plane point (vtkTetMesh::NudgeOffBoundary).
 * - Opaque geometry: rays stop at its depth.
 * - Composite and maximum intensity blending; point and cell scalars.
 * - The mesh stays on the GPU (about 16 bytes per tet: XOR-compressed
 *   vertices and bit-packed neighbours, see vtkTetMeshBuffers); moving the
 *   camera uploads nothing.
 *
 * Needs OpenGL 3.2 with texture buffers (core since 3.1); the 12-byte
 * topology texel needs 3-channel buffer textures (GL 4.0 or
 * ARB_texture_buffer_object_rgb32), else it takes 16 bytes.
 */

#ifndef vtkGPUTetraRayCastMapper_h
#define vtkGPUTetraRayCastMapper_h

#include "vtkRenderingTetVolumeModule.h" // For export macro
#include "vtkTetVolumeMapper.h"

#include <memory> // For std::unique_ptr

class vtkCamera;

class VTKRENDERINGTETVOLUME_EXPORT vtkGPUTetraRayCastMapper : public vtkTetVolumeMapper
{
public:
  static vtkGPUTetraRayCastMapper* New();
  vtkTypeMacro(vtkGPUTetraRayCastMapper, vtkTetVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Opacity at which a ray stops (early ray termination).  Default 0.99. */
  vtkSetClampMacro(OpacityThreshold, double, 0.0, 1.0);
  vtkGetMacro(OpacityThreshold, double);
  ///@}

  ///@{
  /**
   * Most depth-peeling passes per frame (re-entries into a non-convex
   * mesh).  Default 256.  Reaching it is warned about once.
   */
  vtkSetClampMacro(MaximumPeels, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaximumPeels, int);
  ///@}

  ///@{
  /**
   * Most tets one ray visits in one pass, a guard against malformed meshes.
   * 0 (default) picks max(4096, 64 n^(1/3)) for n tets.
   */
  vtkSetClampMacro(MaximumStepsPerRay, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumStepsPerRay, int);
  ///@}

  ///@{
  /**
   * Whether later entry passes draw only the boundary faces near rays that
   * may still enter the mesh, from lists made on the CPU once per frame
   * (vtkTetRayCastEntryMask).  Automatic (default): on software rasterizers,
   * where setting up a triangle costs microseconds and the lists pay; on
   * graphics hardware all faces are drawn.  Either way a frame ends when no
   * ray can enter again.  The image is the same.
   */
  enum EntryFaceListModes
  {
    ENTRY_FACE_LISTS_AUTOMATIC = 0,
    ENTRY_FACE_LISTS_ON = 1,
    ENTRY_FACE_LISTS_OFF = 2
  };
  vtkSetClampMacro(EntryFaceLists, int, ENTRY_FACE_LISTS_AUTOMATIC, ENTRY_FACE_LISTS_OFF);
  vtkGetMacro(EntryFaceLists, int);
  ///@}

  /** Whether the last frame stopped peeling at MaximumPeels. */
  vtkGetMacro(LastPeelLimitReached, bool);

  /**
   * Entry passes the last frame drew: one per walk from entry faces, plus
   * one that found no further entry, unless no ray was left that could
   * enter again (then it is skipped).  GetLastPasses() counts the walks.
   */
  vtkGetMacro(LastEntryPasses, int);

  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkGPUTetraRayCastMapper();
  ~vtkGPUTetraRayCastMapper() override;

  void RenderVolume(vtkRenderer* ren, vtkVolume* vol, vtkOpenGLRenderWindow* context) override;
  int GetBufferLayout() const override;

  double OpacityThreshold = 0.99;
  int MaximumPeels = 256;
  int MaximumStepsPerRay = 0;
  bool LastPeelLimitReached = false;
  int LastEntryPasses = 0;
  int EntryFaceLists = ENTRY_FACE_LISTS_AUTOMATIC;
  bool PeelLimitWarned = false;

private:
  vtkGPUTetraRayCastMapper(const vtkGPUTetraRayCastMapper&) = delete;
  void operator=(const vtkGPUTetraRayCastMapper&) = delete;

  class Internals;
  std::unique_ptr<Internals> Impl;

  // RenderVolume's steps, in order (the frame's state is in the .cxx).
  struct Frame;
  void ComputeRayStarts(vtkCamera* camera, Frame& frame);
  void ClearRays(Frame& frame);
  void RunWalkPass(Frame& frame, bool fromEye);
  bool RunEntryPass(Frame& frame, int listed); // false: no ray found an entry
  void RunPeelLoop(Frame& frame);
  void CountTetsVisited(Frame& frame);
};

#endif
