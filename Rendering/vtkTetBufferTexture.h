/**
 * @class   vtkTetBufferTexture
 * @brief   One GL buffer texture (a large 1D array the shaders texelFetch).
 *
 * Texture buffers are core in OpenGL 3.1, so they carry the mesh on the GL
 * level VTK 9.1 needs.  Integer formats matter here (tet and vertex ids), and
 * vtkTextureObject's texture-buffer path picks float formats, hence this
 * small class.  Upload() refuses, with a clear message, data larger than
 * GL_MAX_TEXTURE_BUFFER_SIZE (or a limit a test sets lower).
 */

#ifndef vtkTetBufferTexture_h
#define vtkTetBufferTexture_h

#include "vtkObject.h"
#include "vtkRenderingTetVolumeModule.h" // For export macro
#include "vtkWeakPointer.h"              // For ivars

#include <string> // For std::string

class vtkOpenGLRenderWindow;
class vtkWindow;

class VTKRENDERINGTETVOLUME_EXPORT vtkTetBufferTexture : public vtkObject
{
public:
  static vtkTetBufferTexture* New();
  vtkTypeMacro(vtkTetBufferTexture, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Formats
  {
    R32F,
    RGBA32F,
    R32I,
    RGB32I, // needs SupportsRGB32I()
    RGBA32I
  };

  /** Bytes per texel of a format. */
  static int GetTexelBytes(int format);

  /** Whether the GL takes 3-channel buffer textures (GL 4.0 or an extension). */
  static bool SupportsRGB32I(vtkOpenGLRenderWindow* context);

  /**
   * Upload texels (each GetTexelBytes(format) bytes) into the buffer,
   * replacing what it held.  Returns false, with GetLastError(), if the GL
   * cannot hold it.
   */
  bool Upload(vtkOpenGLRenderWindow* context, const void* data, size_t texels, int format);

  /** Whether the buffer holds data for this context. */
  bool IsReady(vtkOpenGLRenderWindow* context) const;

  /** Bind to a free texture unit (GetTextureUnit()) / release it. */
  void Activate();
  void Deactivate();
  int GetTextureUnit() const { return this->TextureUnit; }

  void ReleaseGraphicsResources(vtkWindow* window);

  /** The GL buffer object behind the texture (0 before an upload). */
  unsigned int GetBufferHandle() const { return this->Buffer; }

  /** Bytes held on the GPU. */
  vtkIdType GetBytes() const { return this->Bytes; }

  const char* GetLastError() const { return this->LastError.c_str(); }

  ///@{
  /**
   * Cap on texels per buffer below the GL's own limit, for tests of meshes
   * too large for the GPU (0, the default, means the GL's limit).
   */
  static void SetMaximumTexelsOverride(vtkIdType texels);
  static vtkIdType GetMaximumTexelsOverride();
  ///@}

  /** The GL's limit on texels per buffer texture, after the override. */
  static vtkIdType GetMaximumTexels(vtkOpenGLRenderWindow* context);

protected:
  vtkTetBufferTexture();
  ~vtkTetBufferTexture() override;

  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  unsigned int Buffer = 0;
  unsigned int Texture = 0;
  int TextureUnit = -1;
  vtkIdType Bytes = 0;
  std::string LastError;

private:
  vtkTetBufferTexture(const vtkTetBufferTexture&) = delete;
  void operator=(const vtkTetBufferTexture&) = delete;
};

#endif
