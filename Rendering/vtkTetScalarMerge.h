/**
 * @class   vtkTetScalarMerge
 * @brief   Puts new point scalars into the points buffer on the GPU.
 *
 * The shaders read a point's position and scalar as one RGBA32F texel (one
 * fetch per vertex instead of two: on a software rasterizer each fetch in
 * the ray caster's walk costs about 5% of a frame).  When only the scalars
 * change, they are uploaded alone and this pass writes (x, y, z, s) into a
 * new buffer by transform feedback (core in OpenGL 3.0), so a scalar update
 * still moves 4 bytes per point from the CPU.
 */

#ifndef vtkTetScalarMerge_h
#define vtkTetScalarMerge_h

#include "vtkObject.h"
#include "vtkRenderingTetVolumeModule.h" // For export macro
#include "vtkSmartPointer.h"             // For ivars
#include "vtkWeakPointer.h"              // For ivars

#include <string> // For std::string

class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkTetBufferTexture;
class vtkTransformFeedback;
class vtkWindow;

class VTKRENDERINGTETVOLUME_EXPORT vtkTetScalarMerge : public vtkObject
{
public:
  static vtkTetScalarMerge* New();
  vtkTypeMacro(vtkTetScalarMerge, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Write (x, y, z) of `points` and the value of `scalars` for each of the
   * `count` points into `target`, which must hold `count` RGBA32F texels.
   * Returns false, with GetLastError(), if the GL could not.
   */
  bool Merge(vtkOpenGLRenderWindow* context, vtkTetBufferTexture* points,
    vtkTetBufferTexture* scalars, vtkTetBufferTexture* target, vtkIdType count);

  const char* GetLastError() const { return this->LastError.c_str(); }

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkTetScalarMerge();
  ~vtkTetScalarMerge() override;

  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  vtkSmartPointer<vtkTransformFeedback> Capture;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> VAO;
  std::string LastError;

private:
  vtkTetScalarMerge(const vtkTetScalarMerge&) = delete;
  void operator=(const vtkTetScalarMerge&) = delete;
};

#endif
