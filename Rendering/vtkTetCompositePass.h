/**
 * @class   vtkTetCompositePass
 * @brief   The last pass of both TetVolume mappers: their finished float
 *          image blended over the scene.
 *
 * The image is premultiplied colour and opacity (blended with ONE,
 * ONE_MINUS_SRC_ALPHA into the renderer's viewport, which the caller sets);
 * for maximum intensity (the mapper's TET_MAXIMUM_INTENSITY variant) each
 * pixel's largest scalar, read from a channel of a texture, is coloured by
 * the transfer function instead.  The program is composed by the mapper
 * (vtkTetVolumeMapper::ComposeShader of vtkTetCompositeFS), so it follows
 * the mapper's shader variant.
 */

#ifndef vtkTetCompositePass_h
#define vtkTetCompositePass_h

#include "vtkObject.h"
#include "vtkRenderingTetVolumeModule.h" // For export macro
#include "vtkWeakPointer.h"              // For ivars

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTetPreIntegrationTable;
class vtkTetTransferFunction;
class vtkTextureObject;
class vtkWindow;

class VTKRENDERINGTETVOLUME_EXPORT vtkTetCompositePass : public vtkObject
{
public:
  static vtkTetCompositePass* New();
  vtkTypeMacro(vtkTetCompositePass, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Build the program from `source` (kept while context and source stay). */
  bool Prepare(vtkOpenGLRenderWindow* context, const std::string& source);

  /**
   * Blend `image` over the bound framebuffer.  In the maximum intensity
   * variant, the colour comes from the scalar in channel `channel` of
   * `maxScalars` instead (below -1e38 where the ray met none).  The table
   * and the transfer function are bound even when unused: samplers of
   * different types left on one unit make the draw fail.
   * Leaves depth testing and face culling off and blending on, with
   * ONE / ONE_MINUS_SRC_ALPHA: the caller restores the scene's state.
   */
  void Render(vtkOpenGLRenderWindow* context, vtkTextureObject* image,
    vtkTextureObject* maxScalars, int channel, vtkTetPreIntegrationTable* table,
    vtkTetTransferFunction* tf);

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkTetCompositePass();
  ~vtkTetCompositePass() override;

  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  std::string Source;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;

private:
  vtkTetCompositePass(const vtkTetCompositePass&) = delete;
  void operator=(const vtkTetCompositePass&) = delete;
};

#endif
