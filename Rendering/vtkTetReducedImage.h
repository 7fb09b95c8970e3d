/**
 * @class   vtkTetReducedImage
 * @brief   An interactive frame of a TetVolume mapper at a coarser image
 *          sampling: the opaque depth reduced to it, and its image upsampled
 *          over the scene.
 *
 * vtkTetVolumeMapper picks an image sample distance d per frame (see its
 * AutoAdjustSampleDistances); above 1 the mapper's rays run in an image of
 * GetReducedSize() pixels covering the whole viewport, and this class does
 * the two things that then differ from a full frame:
 *
 * - ReduceDepth(): each coarse pixel takes the opaque depth of the viewport
 *   pixel under its centre, so its ray stops where that pixel's would.
 * - BeginComposite()/EndComposite(): the mapper composites its finished
 *   image (premultiplied) into a coarse target instead of the scene, which
 *   is then drawn over the scene bilinearly, each of the four coarse
 *   samples weighted down by how far its opaque depth is from the viewport
 *   pixel's own: at the silhouette of opaque geometry a pixel takes the
 *   samples whose rays stopped where its own ray would.
 *
 * Private to the module: neither installed nor wrapped.
 */

#ifndef vtkTetReducedImage_h
#define vtkTetReducedImage_h

#include "vtkObject.h"
#include "vtkSmartPointer.h" // For ivars
#include "vtkWeakPointer.h"  // For ivars

#include <memory> // For std::unique_ptr

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class vtkTetReducedImage : public vtkObject
{
public:
  static vtkTetReducedImage* New();
  vtkTypeMacro(vtkTetReducedImage, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The size a w x h viewport's rays run at for image sample distance d:
   * w / d by h / d rounded, at least 1; the viewport's own for d <= 1.
   */
  static void GetReducedSize(int w, int h, double d, int& rw, int& rh);

  /**
   * Build the programs and rw x rh targets (kept while context and size
   * stay); false if they cannot be made: then the frame is drawn in full.
   */
  bool Prepare(vtkOpenGLRenderWindow* context, int rw, int rh);

  /**
   * The rw x rh depth of the opaque scene from `fullDepth`, the viewport's
   * (a depth texture).  Returns a float texture (red), or null on failure.
   */
  vtkTextureObject* ReduceDepth(
    vtkOpenGLRenderWindow* context, vtkTextureObject* fullDepth, int rw, int rh);

  /**
   * Bind an rw x rh float RGBA target, cleared to transparent, with its
   * viewport, for the mapper's composite pass.  False if it cannot be made.
   */
  bool BeginComposite(vtkOpenGLRenderWindow* context, int rw, int rh);

  /**
   * Back to the framebuffers bound before BeginComposite(); the coarse image
   * upsampled over them in the viewport (x, y, w, h), blended with ONE,
   * ONE_MINUS_SRC_ALPHA.  Needs ReduceDepth()'s depth of this frame.
   * Leaves blending on and depth testing off, like vtkTetCompositePass.
   */
  void EndComposite(vtkOpenGLRenderWindow* context, int x, int y, int w, int h);

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkTetReducedImage();
  ~vtkTetReducedImage() override;

  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  std::unique_ptr<vtkOpenGLQuadHelper> ReduceQuad;
  std::unique_ptr<vtkOpenGLQuadHelper> UpsampleQuad;
  vtkSmartPointer<vtkTextureObject> Depth; // coarse, red
  vtkSmartPointer<vtkOpenGLFramebufferObject> DepthFBO;
  vtkSmartPointer<vtkTextureObject> Image; // coarse, premultiplied RGBA
  vtkSmartPointer<vtkOpenGLFramebufferObject> ImageFBO;
  vtkTextureObject* FullDepth = nullptr; // this frame's, from ReduceDepth
  int Width = 0;
  int Height = 0;

private:
  vtkTetReducedImage(const vtkTetReducedImage&) = delete;
  void operator=(const vtkTetReducedImage&) = delete;
};

#endif
