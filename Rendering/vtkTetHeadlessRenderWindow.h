/**
 * @class   vtkTetHeadlessRenderWindow
 * @brief   An OpenGL render window that needs no X display: EGL or OSMesa,
 *          chosen at run time.
 *
 * Debian's VTK 9.1 is built for X only; this window gives it an offscreen
 * context of its own.  With no X display reachable, the module's object
 * factory (vtkTetHeadlessWindowFactory) makes it what vtkRenderWindow::New()
 * returns, so plain VTK code, pyvista and the tetvolume CLI render headless
 * unchanged.  It always renders into VTK's offscreen framebuffers.
 *
 * Platforms, tried in this order by Automatic:
 * - EGL on a GPU: the EGL device platform, when a driver offers a device
 *   that is not Mesa's software one (a GPU server without X).
 * - EGL surfaceless (Mesa: llvmpipe, or the GPU's Mesa driver).
 * - OSMesa (libOSMesa.so.8).  GL calls reach OSMesa only when libOSMesa
 *   comes before libGL in the process's symbol lookup and GLEW's
 *   glXGetProcAddressARB resolves through OSMesa (see the README); the
 *   window checks both and says so when they do not.
 *
 * The environment variable TETVOLUME_HEADLESS (egl, osmesa or auto) picks
 * the default platform of new windows.  When none works, Render() draws
 * nothing and one error says what to install; GetPlatformError() holds it.
 */

#ifndef vtkTetHeadlessRenderWindow_h
#define vtkTetHeadlessRenderWindow_h

#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkVersionMacros.h" // For VTK_MINOR_VERSION
#include "vtkRenderingTetVolumeModule.h" // For export macro

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class VTKRENDERINGTETVOLUME_EXPORT vtkTetHeadlessRenderWindow : public vtkGenericOpenGLRenderWindow
{
public:
  static vtkTetHeadlessRenderWindow* New();
  vtkTypeMacro(vtkTetHeadlessRenderWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Platform
  {
    Automatic = 0,
    EGL = 1,
    OSMesa = 2
  };

  /**
   * The platform to use (default: from TETVOLUME_HEADLESS, else Automatic).
   * Changing it finalizes the window; the next render opens the new one.
   */
  void SetPlatform(int platform);
  vtkGetMacro(Platform, int);
  void SetPlatformToAutomatic() { this->SetPlatform(Automatic); }
  void SetPlatformToEGL() { this->SetPlatform(EGL); }
  void SetPlatformToOSMesa() { this->SetPlatform(OSMesa); }

  /**
   * What the window runs on once its context exists: "EGL device",
   * "EGL surfaceless", "OSMesa", or "" (no context yet, or none could be made).
   */
  const char* GetActivePlatformName();

  /** Why no context could be made ("" when one was made or none was tried). */
  const char* GetPlatformError();

  /** Make the context now (Render does it too); true when there is one. */
  bool InitializeContext();

  /** The default platform of new windows, from TETVOLUME_HEADLESS. */
  static int GetDefaultPlatform();

  void Initialize() override;
  void Finalize() override;
  void Render() override;
  void MakeCurrent() override;
  void ReleaseCurrent() override;
  bool IsCurrent() override;
  int SupportsOpenGL() override;
  int IsDirect() override;
#if VTK_MAJOR_VERSION == 9 && VTK_MINOR_VERSION < 2 // gone from vtkRenderWindow in 9.2
  bool IsDrawable() override;
#endif
  void* GetGenericContext() override;
  void* GetGenericDisplayId() override;

  /** There is no screen: the window always uses offscreen buffers. */
  void SetUseOffScreenBuffers(bool) override;
  void SetShowWindow(bool) override;

  /** Without a context these read black (and fail) instead of crashing. */
  using Superclass::GetZbufferData;
  int GetZbufferData(int x1, int y1, int x2, int y2, float* z) override;

protected:
  vtkTetHeadlessRenderWindow();
  ~vtkTetHeadlessRenderWindow() override;

  /** VTK's, except that GLEW's GLX-only errors are accepted (no GLX here). */
  void OpenGLInitContext() override;
  int ReadPixels(const vtkRecti& rect, int front, int glFormat, int glType, void* data,
    int right = 0) override;

  int Platform;

private:
  vtkTetHeadlessRenderWindow(const vtkTetHeadlessRenderWindow&) = delete;
  void operator=(const vtkTetHeadlessRenderWindow&) = delete;

  void DestroyContext();

  class Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
