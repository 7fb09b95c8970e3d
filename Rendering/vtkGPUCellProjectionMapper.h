/**
 * @class   vtkGPUCellProjectionMapper
 * @brief   View-independent cell projection of tetrahedral meshes
 *          (Weiler et al. 2003), with perspective.
 *
 * The mesh stays on the GPU (vtkTetMeshBuffers' VERTICES layout: 16 bytes
 * of vertex ids per tet, plus points and scalars).  Each frame the CPU sorts
 * the tets back to front (vtkMPVONCVisibilitySort by default, sharing the
 * mapper's vtkTetMesh) and uploads only that order, 4 bytes per tet, into a
 * buffer texture; nothing is uploaded when the order did not change.  The
 * tets are drawn as their four faces over four vertices per tet, indexed
 * (one fixed 16-bit index buffer of 16383 tets' faces, 384 KiB, drawn with
 * a base vertex per chunk), so the vertex cache runs the vertex shader once
 * per corner, not once per face corner.  The vertex shader pulls the tet
 * (gl_VertexID -> order -> vertices -> points and scalars) and the
 * rasterizer culls the faces the eye sees from behind.  For
 * each fragment of a front face the fragment shader intersects the pixel's
 * ray with the tet's four face planes (the exit is the nearest plane the ray
 * leaves through, Weiler's eq. 3.6), interpolates the scalar linearly at
 * entry and exit, and integrates the segment exactly against the transfer
 * function (tetIntegrateSegment, from the TF interval of the tet's smallest
 * scalar, which the vertex shader finds).  The segments are blended back to
 * front (premultiplied, ONE / ONE_MINUS_SRC_ALPHA) into a float target that
 * is then composited over the scene.
 *
 * - Perspective and parallel projection; rays and segment lengths are exact
 *   per pixel.  Faces between the eye and the near plane still rasterize
 *   (GL_DEPTH_CLAMP) and their segments start at the near plane.  A tet
 *   holding the eye has no front face: the vertex shader sees that (the
 *   eye's barycentric coordinates are all >= 0, to a relative 1e-5, so an
 *   eye exactly on a face, edge or vertex counts) and swaps two corners,
 *   which turns all its faces round, so its back faces are drawn instead:
 *   a camera inside the mesh needs no extra pass and no search on the CPU.
 *   A mirroring volume matrix turns the winding round too (culled by the
 *   sign of the transform's determinant).  Faces whose plane passes through
 *   the eye (to a relative 1e-5) project to a line, which snapping could
 *   widen into a sliver over pixels the tet's other faces cover: their
 *   fragments are dropped (by gl_PrimitiveID), so an eye exactly on a
 *   face, edge or vertex counts nothing twice.
 * - Opaque geometry (the scene's depth, captured by vtkTetOpaqueDepth, so
 *   multisampled windows work): segments end at its depth.
 * - Composite and maximum intensity blending (GL_MAX of the segments' end
 *   scalars, coloured at the end); point and cell scalars; NaN scalars
 *   are transparent.
 * - Any vtkVisibilitySort can replace the default one (SetVisibilitySort).
 *   A vtkMPVONCVisibilitySort is given the mapper's mesh and returns tet ids
 *   directly.  Any other sort (e.g. vtkCellCenterDepthSort) sorts
 *   vtkTetMesh::GetPreparedGrid() (the input itself when it is made of
 *   tetrahedra only) and its cell ids are mapped to tets on the CPU; cells
 *   the mesh dropped (zero volume) are skipped (GetLastSkippedCells()).  The
 *   sort must return every cell of that grid, back to front; tets it leaves
 *   out are not drawn (warned once).  This costs O(n) CPU work per frame.
 * - Tets that the transfer function makes fully transparent over their
 *   whole scalar range (zero attenuation in every TF interval their range
 *   meets, as the GPU's float table has it) add exactly nothing to any
 *   pixel: with composite blending they are dropped from the sorted order
 *   before it is uploaded, so they never reach the vertex shader or the
 *   rasterizer.  The classification is redone when the scalars or the
 *   transfer function change (O(n), both cores); per frame only the order
 *   is filtered.  Maximum intensity draws every tet (a transparent maximum
 *   still hides a smaller opaque one).
 * - Statistics: GetLastTetsVisited() is the tets sorted, GetLastTetsDrawn()
 *   those drawn, GetLastPasses() 1,
 *   GetLastBytesUploaded() the order's 4 bytes per drawn tet when it changed (plus
 *   the mesh when it was uploaded).  GetGPUMemoryBytes() counts the mesh
 *   buffers, not the order (4 bytes per tet more), the index buffer or the
 *   float target.
 *
 * The order is exact only as far as the sort is: MPVONC is exact for convex
 * acyclic meshes; across cavities and for cyclic meshes the order, and so
 * the image, may be locally wrong (see vtkMPVONCVisibilitySort).
 *
 * Which tets a pixel gets fragments from is the rasterizer's decision, on
 * vertex positions snapped to its sub-pixel grid (1/256 pixel on llvmpipe);
 * the segment in each is the fragment shader's, in float.  Within about
 * that snapping distance of a projected mesh edge the two can disagree: a
 * tet the ray does cross gets no fragment while its neighbour's fragment
 * finds an empty segment.  Usually the lost segment is tiny; where the ray
 * runs nearly in the plane of a face it is not (LOX post, parallel view at
 * 128x128: one pixel 4/255 dark, gone when the camera turns by 0.01
 * degrees).  The ray caster decides coverage and exits by the same side
 * tests and has no such pixels.
 *
 * Needs OpenGL 3.2 with texture buffers, depth clamping and base-vertex
 * draws (all core).
 */

#ifndef vtkGPUCellProjectionMapper_h
#define vtkGPUCellProjectionMapper_h

#include "vtkRenderingTetVolumeModule.h" // For export macro
#include "vtkSmartPointer.h"             // For ivars
#include "vtkTetVolumeMapper.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string
#include <vector> // For std::vector

class vtkMPVONCVisibilitySort;
class vtkVisibilitySort;

class VTKRENDERINGTETVOLUME_EXPORT vtkGPUCellProjectionMapper : public vtkTetVolumeMapper
{
public:
  static vtkGPUCellProjectionMapper* New();
  vtkTypeMacro(vtkGPUCellProjectionMapper, vtkTetVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The sort that orders the tets back to front each frame.  By default a
   * vtkMPVONCVisibilitySort sharing the mapper's mesh.  nullptr restores
   * the default.  See the class documentation for what other sorts must do.
   */
  void SetVisibilitySort(vtkVisibilitySort* sort);
  vtkVisibilitySort* GetVisibilitySort();
  ///@}

  /** The default MPVONC sort (also when another sort is in use). */
  vtkMPVONCVisibilitySort* GetMPVONCVisibilitySort();

  /**
   * Ids the last custom sort returned that are no tet of the mesh (dropped
   * cells, duplicates, out of range): skipped.
   */
  vtkGetMacro(LastSkippedCells, vtkIdType);

  /**
   * Tets the last frame drew: GetLastTetsVisited() (every tet the sort
   * ordered) less those the transfer function makes transparent over their
   * whole scalar range (composite blending only), which are left out.
   */
  vtkGetMacro(LastTetsDrawn, vtkIdType);

  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkGPUCellProjectionMapper();
  ~vtkGPUCellProjectionMapper() override;

  void RenderVolume(vtkRenderer* ren, vtkVolume* vol, vtkOpenGLRenderWindow* context) override;
  int GetBufferLayout() const override;

  /**
   * Sort for this frame.  Returns the tets back to front (nullptr when the
   * sort failed) and a version that changes whenever the order may have
   * (0: always upload).
   */
  const std::vector<int>* SortTets(vtkRenderer* ren, vtkVolume* vol, vtkIdType& version);

  /**
   * Which tets the transfer function leaves any opacity in (Drawable), for
   * the current scalars and transfer function; returns how many.  A tet
   * whose attenuation is zero at every scalar it holds adds exactly nothing
   * to any pixel, so it need not be drawn.
   */
  vtkIdType UpdateDrawable();

  /** order less the tets UpdateDrawable() found transparent. */
  const std::vector<int>* DrawnTets(const std::vector<int>* order, vtkIdType version);

  vtkSmartPointer<vtkMPVONCVisibilitySort> DefaultSort;
  vtkSmartPointer<vtkVisibilitySort> Sort;

  // For sorts that return cell ids: the tet of each prepared-grid cell.
  std::vector<int> CellToTet;
  vtkTetMesh* CellToTetMesh = nullptr;
  vtkMTimeType CellToTetTime = 0;
  std::vector<int> MappedOrder;
  std::vector<unsigned char> Seen;
  vtkIdType LastSkippedCells = 0;
  vtkIdType LastTetsDrawn = 0;

  // The drawable tets and what they were computed from.
  std::vector<unsigned char> Drawable;
  vtkIdType DrawableCount = 0;
  vtkMTimeType DrawableScalarsTime = 0;
  vtkMTimeType DrawableFunctionTime = 0;
  vtkMTimeType DrawableMeshTime = 0;
  vtkTetMesh* DrawableMesh = nullptr;
  vtkIdType DrawableGeneration = 0; // changes with Drawable
  // The drawn order and what it was made from.
  std::vector<int> DrawnOrder;
  const std::vector<int>* DrawnSource = nullptr;
  vtkIdType DrawnSourceVersion = 0;
  vtkIdType DrawnGeneration = -1;

private:
  vtkGPUCellProjectionMapper(const vtkGPUCellProjectionMapper&) = delete;
  void operator=(const vtkGPUCellProjectionMapper&) = delete;

  class Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
