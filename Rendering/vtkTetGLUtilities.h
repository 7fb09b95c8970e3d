/**
 * @class   vtkTetGLUtilities
 * @brief   The GL plumbing of the TetVolume mappers and passes, written once:
 *          render targets, framebuffers, readbacks, state restore, error
 *          drain, matrix uniforms and shader composition.
 *
 * Private to the module (GLM in the interface): neither installed nor
 * wrapped.
 */

#ifndef vtkTetGLUtilities_h
#define vtkTetGLUtilities_h

#include "vtkOpenGLState.h" // For ScopedState
#include "vtkSmartPointer.h" // For the render targets

#include <glm/glm.hpp> // For matrices

#include <initializer_list> // For NewFramebuffer
#include <string>           // For ComposeShader

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class vtkTetGLUtilities
{
public:
  /** Set a mat4 uniform from a double matrix (as float). */
  static void SetUniformMatrix(vtkShaderProgram* program, const char* name, const glm::dmat4& m);

  /**
   * A texture of `context`, clamped to its edges, with nearest (or linear)
   * filtering; not yet allocated.
   */
  static vtkSmartPointer<vtkTextureObject> NewTexture(
    vtkOpenGLRenderWindow* context, bool linear = false);

  /**
   * A w x h render target of the mappers' passes: float with `components`
   * channels, or a float depth texture; nearest filtering, clamped.
   */
  static vtkSmartPointer<vtkTextureObject> NewRenderTarget(
    vtkOpenGLRenderWindow* context, int w, int h, int components, bool depth = false);

  /**
   * A framebuffer with `colors` as its colour attachments 0, 1, ... (all
   * drawn) and `depth` (may be null) as its depth attachment; null if GL
   * says it is incomplete.  The framebuffer bindings are left as they were.
   */
  static vtkSmartPointer<vtkOpenGLFramebufferObject> NewFramebuffer(vtkOpenGLRenderWindow* context,
    std::initializer_list<vtkTextureObject*> colors, vtkTextureObject* depth = nullptr);

  /**
   * Release the GL objects (textures, framebuffers, buffer textures: anything
   * with ReleaseGraphicsResources(vtkWindow*)) of `window`, in order, and
   * drop them.
   */
  template <typename... T>
  static void Release(vtkWindow* window, vtkSmartPointer<T>&... objects)
  {
    (ReleaseOne(window, objects), ...);
  }

  /**
   * A shader's source with the module's shared GLSL pasted in: after
   * "//VTK::System::Dec" (where every shader starts) the constants C++ and
   * GLSL share (vtkTetSharedConstants.h) and `defines`; at "//TET::Common"
   * mesh access and pixel rays, at "//TET::SideTests" the Plücker side
   * tests, at "//TET::PreIntegration" the exact segment integral, at
   * "//TET::Clip" the clipping planes' ray interval (with TET_CLIP_PLANES).
   */
  static std::string ComposeShader(const char* source, const std::string& defines = "");

  /**
   * Forget GL errors others left, so that a glGetError() after our own call
   * tells about ours (VTK's clearing macro is empty in release builds).
   */
  static void DrainErrors();

  /**
   * glReadPixels of the bound read framebuffer's read buffer, with the pack
   * alignment set to `alignment` and then put back as it was.
   */
  static void ReadPixels(vtkOpenGLState* state, int w, int h, unsigned int format,
    unsigned int type, void* data, int alignment);

  /**
   * The GL state the mappers' passes change, as the scene had it, put back
   * when this goes out of scope.
   */
  class ScopedState
  {
  public:
    explicit ScopedState(vtkOpenGLState* state);
    ~ScopedState();
    ScopedState(const ScopedState&) = delete;
    ScopedState& operator=(const ScopedState&) = delete;

  private:
    vtkOpenGLState* State;
    int CullFaceMode;     // vtkOpenGLState has no scoped cull face mode
    double DepthRange[2]; // nor depth range
    bool DepthClamp;      // nor GL_DEPTH_CLAMP
    vtkOpenGLState::ScopedglViewport Viewport;
    vtkOpenGLState::ScopedglEnableDisable Blend;
    vtkOpenGLState::ScopedglEnableDisable DepthTest;
    vtkOpenGLState::ScopedglEnableDisable CullFace;
    vtkOpenGLState::ScopedglEnableDisable Scissor;
    vtkOpenGLState::ScopedglDepthMask DepthMask;
    vtkOpenGLState::ScopedglDepthFunc DepthFunc;
    vtkOpenGLState::ScopedglClearColor ClearColor;
    vtkOpenGLState::ScopedglBlendFuncSeparate BlendFunc;
  };

private:
  template <typename T>
  static void ReleaseOne(vtkWindow* window, vtkSmartPointer<T>& object)
  {
    if (object)
    {
      object->ReleaseGraphicsResources(window);
    }
    object = nullptr;
  }
};

#endif
