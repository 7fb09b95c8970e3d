/**
 * @class   vtkTetRayCastEntryMask
 * @brief   Which boundary faces the ray caster's later entry passes must
 *          draw: those near a ray that may still enter the mesh again.
 *
 * After a walk, a ray is live when it has walked at least one tet and is not
 * done: it left the mesh through a boundary face that is not on the convex
 * hull, so a further entry may exist.  Update() reduces the walk state to one
 * flag per Tile x Tile pixels on the GPU and reads the flags back; the faces
 * whose grown window box (computed once per frame, in double precision, with
 * a margin over what the entry pass's vertex shader grows) meets a live tile
 * go into a list the entry pass draws instead of every face (its vertex
 * shader compiled with TET_ENTRY_FACE_LIST).  On a software rasterizer the
 * vertex shading and setup of the boundary's triangles, not their fragments,
 * are most of an entry pass.  No live tile, or no face near one: no further
 * entry pass is needed at all.
 */

#ifndef vtkTetRayCastEntryMask_h
#define vtkTetRayCastEntryMask_h

#include "vtkObject.h"
#include "vtkRenderingTetVolumeModule.h" // For export macro
#include "vtkSmartPointer.h"             // For ivars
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
   * are computed at the first Update() of the frame, if any.
   */
  void BeginFrame(vtkTetMesh* mesh, const double center[3], double scale, const glm::dmat4& mvp,
    const glm::dvec4& eye, int width, int height, float growPixels);

  /**
   * Reduce `state` (the walk's state target: steps walked in z, done in w)
   * to live tiles, and list the faces near them.  Changes the framebuffer
   * binding and viewport (the caller sets its own again).  Returns the
   * number of faces listed (0: no further entry pass is needed), or -1 when
   * a GL object could not be made: the caller then draws every face.
   */
  int Update(vtkOpenGLRenderWindow* context, vtkTextureObject* state);

  /** Bind the face list for the entry program (after Update() listed some). */
  void Activate(vtkShaderProgram* program);
  void Deactivate();

  /** Live tiles found by the last Update(). */
  int GetNumberOfLiveTiles() const { return this->LiveTiles; }

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkTetRayCastEntryMask();
  ~vtkTetRayCastEntryMask() override;

  bool Prepare(vtkOpenGLRenderWindow* context, int tilesX, int tilesY);

  bool ProjectFaces();

  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  vtkSmartPointer<vtkTextureObject> Flags; // one byte per tile, rendered
  vtkSmartPointer<vtkOpenGLFramebufferObject> FlagsFBO;
  vtkSmartPointer<vtkTetBufferTexture> FaceList;
  int TilesX = 0;
  int TilesY = 0;
  int LiveTiles = 0;
  std::vector<unsigned char> FlagBytes;
  std::vector<int> Sums; // live tiles x < i, y < j at (i, j)
  std::vector<int> Listed;

  // The frame (BeginFrame) and the faces' window boxes in tiles, or
  // Always / Never (back faces).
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
