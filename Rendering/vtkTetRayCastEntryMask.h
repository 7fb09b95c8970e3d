/**
 * @class   vtkTetRayCastEntryMask
 * @brief   Which boundary faces the ray caster's later entry passes must
 *          draw: those near rays that may still enter the mesh.
 *
 * After a walk, a ray is live when the entry pass before it found a face
 * for it and it is not done: it left the mesh through a boundary face that
 * is not on the convex hull, so a further entry may exist.  (A ray the
 * entry pass found nothing for never gets a face later: later passes draw
 * fewer faces, with the same test, beyond the same point.)  The walk and
 * entry targets are reduced on the GPU to one flag per Tile x Tile pixels
 * and read back.  Once per frame
 * (at the first such list) the faces are projected on the CPU in double
 * precision: faces that clearly face away from the eye, or lie off the
 * frame, are never drawn, and each other face gets its window box, widened
 * by a margin over what the entry vertex shader grows it by.  The next
 * entry pass draws only the faces whose box meets a live tile; no live
 * tile, or no face near one: no further entry pass is needed.  The entry
 * vertex shader (compiled with TET_ENTRY_FACE_LIST) pulls its faces from
 * the list.  On a software rasterizer the vertex shading and setup of the
 * boundary's triangles, not their fragments, are most of an entry pass.
 */

#ifndef vtkTetRayCastEntryMask_h
#define vtkTetRayCastEntryMask_h

#include "vtkObject.h"
#include "vtkRenderingTetVolumeModule.h" // For export macro
#include "vtkSmartPointer.h"             // For ivars
#include "vtkType.h"                     // For vtkIdType
#include "vtkWeakPointer.h"              // For ivars

#include <glm/glm.hpp> // For BeginFrame
#include <memory>      // For std::unique_ptr
#include <vector>      // For std::vector

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTetBufferTexture;
class vtkTetMesh;
class vtkTextureObject;
class vtkWindow;

class VTKRENDERINGTETVOLUME_EXPORT vtkTetRayCastEntryMask : public vtkObject
{
public:
  static vtkTetRayCastEntryMask* New();
  vtkTypeMacro(vtkTetRayCastEntryMask, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Side of a tile in pixels. */
  static constexpr int Tile = 8;

  /**
   * Start a frame: `mesh`'s boundary faces, in the normalized frame
   * (p - center) / scale, seen through `mvp` (normalized frame to clip) from
   * `eye` (homogeneous; w = 0 for parallel projection), in a width x height
   * viewport whose entry pass grows faces by `growPixels`.  The window boxes
   * are computed at the first ListFaces() of the frame, if any.
   */
  void BeginFrame(vtkTetMesh* mesh, const double center[3], double scale, const glm::dmat4& mvp,
    const glm::dvec4& eye, int width, int height, float growPixels);

  /**
   * List the faces the next entry pass must draw: those near a live tile,
   * from `state` (the walk's state target: done in w) and `entry` (the last
   * entry pass's target: a face in x where it found one).  Changes the
   * framebuffer binding and viewport (the caller sets its own again).
   * Returns the number of faces listed; 0 when no further entry pass is
   * needed; -1 when the caller must draw every face (lists switched off, a
   * mesh with more than MaximumFaces boundary faces, or a GL object that
   * could not be made: then HasFailed()).
   */
  int ListFaces(vtkOpenGLRenderWindow* context, vtkTextureObject* state, vtkTextureObject* entry);

  /** Whether ListFaces() lists faces at all (else it only finds live tiles). */
  void SetListing(bool listing) { this->Listing = listing; }
  bool HasFailed() const { return this->Failed; }

  /** Boundary faces past which no list is made (CPU time per frame). */
  static constexpr vtkIdType MaximumFaces = 1 << 18;

  /** Bind the face list for the entry program (after ListFaces() listed some). */
  void Activate(vtkShaderProgram* program);
  void Deactivate();

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkTetRayCastEntryMask();
  ~vtkTetRayCastEntryMask() override;

  bool Prepare(vtkOpenGLRenderWindow* context, int tilesX, int tilesY);

  bool FindLiveTiles(
    vtkOpenGLRenderWindow* context, vtkTextureObject* state, vtkTextureObject* entry);
  void ProjectFaces();
  enum FaceKind : unsigned char
  {
    InBox,  // drawn when its box of tiles holds a live one
    Always, // near or behind the eye
    Never   // facing away, or off the frame
  };

  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  vtkSmartPointer<vtkTextureObject> Flags; // one byte per tile, rendered
  vtkSmartPointer<vtkOpenGLFramebufferObject> FlagsFBO;
  vtkSmartPointer<vtkTetBufferTexture> FaceList;
  int TilesX = 0;
  int TilesY = 0;
  bool Failed = false;
  bool Listing = true;
  std::vector<unsigned char> FlagBytes;
  std::vector<int> Sums; // live tiles x < i, y < j at (i, j)
  std::vector<int> Listed;

  // The frame (BeginFrame), and each face's kind and window box in tiles.
  vtkTetMesh* Mesh = nullptr;
  glm::dvec3 Center = glm::dvec3(0.0);
  double Scale = 1.0;
  glm::dmat4 MVP = glm::dmat4(1.0);
  glm::dvec4 Eye = glm::dvec4(0.0);
  int Width = 0;
  int Height = 0;
  float GrowPixels = 1.0f;
  bool Projected = false;
  std::vector<glm::ivec4> Boxes; // (x0, y0, x1, y1) tiles
  std::vector<unsigned char> Kind;

private:
  vtkTetRayCastEntryMask(const vtkTetRayCastEntryMask&) = delete;
  void operator=(const vtkTetRayCastEntryMask&) = delete;
};

#endif
