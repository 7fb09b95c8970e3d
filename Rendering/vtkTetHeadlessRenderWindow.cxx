#include "vtkTetHeadlessRenderWindow.h"

#include "vtkObjectFactory.h"
#include "vtk_glew.h"

#define EGL_NO_X11 // eglplatform.h would pull in Xlib otherwise
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <dlfcn.h>
#include <strings.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <vector>

namespace
{
// EGL and OSMesa are opened at run time, so the module loads (and X users
// render) on machines that have neither.
struct EGLLibrary
{
  bool Loaded = false;
  std::string Error;
  PFNEGLGETPROCADDRESSPROC GetProcAddress = nullptr;
  PFNEGLQUERYSTRINGPROC QueryString = nullptr;
  PFNEGLINITIALIZEPROC Initialize = nullptr;
  PFNEGLTERMINATEPROC Terminate = nullptr;
  PFNEGLBINDAPIPROC BindAPI = nullptr;
  PFNEGLCHOOSECONFIGPROC ChooseConfig = nullptr;
  PFNEGLCREATECONTEXTPROC CreateContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC DestroyContext = nullptr;
  PFNEGLCREATEPBUFFERSURFACEPROC CreatePbufferSurface = nullptr;
  PFNEGLDESTROYSURFACEPROC DestroySurface = nullptr;
  PFNEGLMAKECURRENTPROC MakeCurrent = nullptr;
  PFNEGLGETCURRENTCONTEXTPROC GetCurrentContext = nullptr;
  PFNEGLGETERRORPROC GetError = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplay = nullptr;
  PFNEGLQUERYDEVICESEXTPROC QueryDevices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC QueryDeviceString = nullptr;

  // One display for the process: eglTerminate would end every window's
  // context on it, so it stays initialized while any window uses it.
  EGLDisplay Display = EGL_NO_DISPLAY;
  std::string DisplayKind;
  bool Surfaceless = false;
  int Users = 0;
};

EGLLibrary& EGLLib()
{
  static EGLLibrary lib;
  return lib;
}

std::mutex& Lock()
{
  static std::mutex m;
  return m;
}

template <typename T>
bool Resolve(void* handle, const char* name, T& fn)
{
  fn = reinterpret_cast<T>(dlsym(handle, name));
  return fn != nullptr;
}

bool HasExtension(const char* list, const char* name)
{
  if (!list)
  {
    return false;
  }
  const size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + n, name))
  {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
    {
      return true;
    }
  }
  return false;
}

bool LoadEGL()
{
  EGLLibrary& lib = EGLLib();
  if (lib.Loaded || !lib.Error.empty())
  {
    return lib.Loaded;
  }
  void* h = dlopen("libEGL.so.1", RTLD_NOW | RTLD_GLOBAL);
  if (!h)
  {
    lib.Error = "libEGL.so.1 not found";
    return false;
  }
  bool ok = Resolve(h, "eglGetProcAddress", lib.GetProcAddress) &&
    Resolve(h, "eglQueryString", lib.QueryString) && Resolve(h, "eglInitialize", lib.Initialize) &&
    Resolve(h, "eglTerminate", lib.Terminate) && Resolve(h, "eglBindAPI", lib.BindAPI) &&
    Resolve(h, "eglChooseConfig", lib.ChooseConfig) &&
    Resolve(h, "eglCreateContext", lib.CreateContext) &&
    Resolve(h, "eglDestroyContext", lib.DestroyContext) &&
    Resolve(h, "eglCreatePbufferSurface", lib.CreatePbufferSurface) &&
    Resolve(h, "eglDestroySurface", lib.DestroySurface) &&
    Resolve(h, "eglMakeCurrent", lib.MakeCurrent) &&
    Resolve(h, "eglGetCurrentContext", lib.GetCurrentContext) &&
    Resolve(h, "eglGetError", lib.GetError);
  if (!ok)
  {
    lib.Error = "libEGL.so.1 lacks EGL 1.4 entry points";
    return false;
  }
  lib.GetPlatformDisplay =
    reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(lib.GetProcAddress("eglGetPlatformDisplayEXT"));
  lib.QueryDevices =
    reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(lib.GetProcAddress("eglQueryDevicesEXT"));
  lib.QueryDeviceString =
    reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(lib.GetProcAddress("eglQueryDeviceStringEXT"));
  if (!lib.GetPlatformDisplay)
  {
    lib.Error = "EGL has no eglGetPlatformDisplayEXT";
    return false;
  }
  lib.Loaded = true;
  return true;
}

std::string EGLErrorText(const char* what)
{
  char code[16];
  std::snprintf(code, sizeof(code), "0x%04x", EGLLib().GetError());
  return std::string(what) + " failed (EGL error " + code + ")";
}

// A GPU's EGL device when a driver offers one (plain eglGetDisplay would
// pick X11 and fail without a display), else Mesa's surfaceless platform.
bool AcquireEGLDisplay(std::string& error)
{
  EGLLibrary& lib = EGLLib();
  if (lib.Users > 0)
  {
    ++lib.Users;
    return true;
  }
  const char* clientExtensions = lib.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  struct Candidate
  {
    EGLenum Platform;
    void* Native;
    const char* Kind;
  };
  std::vector<Candidate> candidates;
  std::vector<EGLDeviceEXT> devices(16);
  EGLint count = 0;
  if (lib.QueryDevices && HasExtension(clientExtensions, "EGL_EXT_platform_device") &&
    lib.QueryDevices(static_cast<EGLint>(devices.size()), devices.data(), &count))
  {
    for (EGLint i = 0; i < count; ++i)
    {
      const char* ext =
        lib.QueryDeviceString ? lib.QueryDeviceString(devices[i], EGL_EXTENSIONS) : nullptr;
      if (!HasExtension(ext, "EGL_MESA_device_software"))
      {
        candidates.push_back({ EGL_PLATFORM_DEVICE_EXT, devices[i], "EGL device" });
      }
    }
  }
  if (HasExtension(clientExtensions, "EGL_MESA_platform_surfaceless"))
  {
    candidates.push_back({ EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, "EGL surfaceless" });
  }
  if (candidates.empty())
  {
    error = "EGL offers neither a GPU device nor Mesa's surfaceless platform";
    return false;
  }
  for (const Candidate& c : candidates)
  {
    EGLDisplay display = lib.GetPlatformDisplay(c.Platform, c.Native, nullptr);
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !lib.Initialize(display, &major, &minor))
    {
      error = EGLErrorText("eglInitialize");
      continue;
    }
    lib.Display = display;
    lib.DisplayKind = c.Kind;
    lib.Surfaceless =
      HasExtension(lib.QueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context");
    lib.Users = 1;
    return true;
  }
  return false;
}

void ReleaseEGLDisplay()
{
  EGLLibrary& lib = EGLLib();
  if (lib.Users > 0 && --lib.Users == 0)
  {
    lib.Terminate(lib.Display);
    lib.Display = EGL_NO_DISPLAY;
  }
}

// OSMesa's few names, from GL/osmesa.h (which cannot follow GLEW's header).
using OSMesaContext = struct osmesa_context*;
using OSMesaProc = void (*)();
enum : int
{
  OSMESA_FORMAT = 0x22,
  OSMESA_RGBA = GL_RGBA,
  OSMESA_DEPTH_BITS = 0x30,
  OSMESA_STENCIL_BITS = 0x31,
  OSMESA_PROFILE = 0x33,
  OSMESA_CORE_PROFILE = 0x34,
  OSMESA_CONTEXT_MAJOR_VERSION = 0x36,
  OSMESA_CONTEXT_MINOR_VERSION = 0x37
};

struct OSMesaLibrary
{
  bool Loaded = false;
  std::string Error;
  OSMesaContext (*CreateContextAttribs)(const int*, OSMesaContext) = nullptr;
  GLboolean (*MakeCurrent)(OSMesaContext, void*, GLenum, GLsizei, GLsizei) = nullptr;
  void (*DestroyContext)(OSMesaContext) = nullptr;
  OSMesaContext (*GetCurrentContext)() = nullptr;
  OSMesaProc (*GetProcAddress)(const char*) = nullptr;
};

OSMesaLibrary& OSMesaLib()
{
  static OSMesaLibrary lib;
  return lib;
}

bool LoadOSMesa()
{
  OSMesaLibrary& lib = OSMesaLib();
  if (lib.Loaded || !lib.Error.empty())
  {
    return lib.Loaded;
  }
  void* h = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_GLOBAL);
  if (!h)
  {
    lib.Error = "libOSMesa.so.8 not found";
    return false;
  }
  if (!(Resolve(h, "OSMesaCreateContextAttribs", lib.CreateContextAttribs) &&
        Resolve(h, "OSMesaMakeCurrent", lib.MakeCurrent) &&
        Resolve(h, "OSMesaDestroyContext", lib.DestroyContext) &&
        Resolve(h, "OSMesaGetCurrentContext", lib.GetCurrentContext) &&
        Resolve(h, "OSMesaGetProcAddress", lib.GetProcAddress)))
  {
    lib.Error = "libOSMesa.so.8 has no OSMesaCreateContextAttribs (OSMesa 11.2 or later needed)";
    return false;
  }
  lib.Loaded = true;
  return true;
}

// VTK draws into its own framebuffer objects; the window system's buffer
// is never read, so a small one does for OSMesa and EGL without surfaceless.
constexpr int SurfaceSize = 16;

bool Reported = false; // the "nothing works" error is said once per process
}

class vtkTetHeadlessRenderWindow::Internals
{
public:
  int Active = 0; // 0: none, else EGL or OSMesa
  std::string ActiveName;
  std::string Error;
  bool Failed = false;

  EGLContext EglContext = EGL_NO_CONTEXT;
  EGLSurface EglSurface = EGL_NO_SURFACE;
  OSMesaContext MesaContext = nullptr;
  std::vector<unsigned char> MesaBuffer;

  bool CreateEGL(std::string& error);
  bool CreateOSMesa(std::string& error);
  void Destroy();
  void MakeCurrent();
  bool IsCurrent() const;
};

bool vtkTetHeadlessRenderWindow::Internals::CreateEGL(std::string& error)
{
  std::lock_guard<std::mutex> guard(Lock());
  if (!LoadEGL())
  {
    error = EGLLib().Error;
    return false;
  }
  if (!AcquireEGLDisplay(error))
  {
    return false;
  }
  EGLLibrary& lib = EGLLib();
  const EGLint configAttribs[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8,
    EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24,
    EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE };
  const EGLint contextAttribs[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!lib.BindAPI(EGL_OPENGL_API))
  {
    error = EGLErrorText("eglBindAPI(EGL_OPENGL_API)");
  }
  else if (!lib.ChooseConfig(lib.Display, configAttribs, &config, 1, &configs) || configs < 1)
  {
    error = "no EGL config with 8-bit RGBA, 24-bit depth and desktop OpenGL";
  }
  else if ((this->EglContext = lib.CreateContext(lib.Display, config, EGL_NO_CONTEXT,
              contextAttribs)) == EGL_NO_CONTEXT)
  {
    error = EGLErrorText("eglCreateContext (OpenGL 3.2 core)");
  }
  else if (!lib.Surfaceless)
  {
    const EGLint pbufferAttribs[] = { EGL_WIDTH, SurfaceSize, EGL_HEIGHT, SurfaceSize, EGL_NONE };
    this->EglSurface = lib.CreatePbufferSurface(lib.Display, config, pbufferAttribs);
    if (this->EglSurface == EGL_NO_SURFACE)
    {
      error = EGLErrorText("eglCreatePbufferSurface");
    }
  }
  if (!error.empty() ||
    !lib.MakeCurrent(lib.Display, this->EglSurface, this->EglSurface, this->EglContext))
  {
    if (error.empty())
    {
      error = EGLErrorText("eglMakeCurrent");
    }
    if (this->EglSurface != EGL_NO_SURFACE)
    {
      lib.DestroySurface(lib.Display, this->EglSurface);
    }
    if (this->EglContext != EGL_NO_CONTEXT)
    {
      lib.DestroyContext(lib.Display, this->EglContext);
    }
    this->EglSurface = EGL_NO_SURFACE;
    this->EglContext = EGL_NO_CONTEXT;
    ReleaseEGLDisplay();
    return false;
  }
  this->Active = EGL;
  this->ActiveName = lib.DisplayKind;
  return true;
}

bool vtkTetHeadlessRenderWindow::Internals::CreateOSMesa(std::string& error)
{
  std::lock_guard<std::mutex> guard(Lock());
  if (!LoadOSMesa())
  {
    error = OSMesaLib().Error;
    return false;
  }
  OSMesaLibrary& lib = OSMesaLib();
  const int attribs[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS,
    8, OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
    OSMESA_CONTEXT_MINOR_VERSION, 2, 0 };
  this->MesaContext = lib.CreateContextAttribs(attribs, nullptr);
  if (!this->MesaContext)
  {
    error = "OSMesaCreateContextAttribs (OpenGL 3.2 core) failed";
    return false;
  }
  this->MesaBuffer.assign(4 * SurfaceSize * SurfaceSize, 0);
  if (!lib.MakeCurrent(
        this->MesaContext, this->MesaBuffer.data(), GL_UNSIGNED_BYTE, SurfaceSize, SurfaceSize))
  {
    error = "OSMesaMakeCurrent failed";
  }
  // VTK calls GL 1.1 functions directly and GLEW looks the rest up with
  // glXGetProcAddressARB: both must reach OSMesa, not libGL's dispatch.
  else if (!glGetString(GL_VERSION))
  {
    error = "GL calls reach libGL, not OSMesa (libOSMesa.so.8 must come first in the process, "
            "e.g. LD_PRELOAD)";
  }
  else
  {
    using GetProc = void* (*)(const GLubyte*);
    auto glxGetProc = reinterpret_cast<GetProc>(dlsym(RTLD_DEFAULT, "glXGetProcAddressARB"));
    const char* probe = "glGenVertexArrays";
    if (glxGetProc &&
      glxGetProc(reinterpret_cast<const GLubyte*>(probe)) !=
        reinterpret_cast<void*>(lib.GetProcAddress(probe)))
    {
      error = "GLEW looks GL functions up through GLX, not OSMesa (the process needs a "
              "glXGetProcAddressARB that forwards to OSMesaGetProcAddress)";
    }
  }
  if (!error.empty())
  {
    lib.MakeCurrent(nullptr, nullptr, 0, 0, 0);
    lib.DestroyContext(this->MesaContext);
    this->MesaContext = nullptr;
    return false;
  }
  this->Active = OSMesa;
  this->ActiveName = "OSMesa";
  return true;
}

void vtkTetHeadlessRenderWindow::Internals::Destroy()
{
  std::lock_guard<std::mutex> guard(Lock());
  if (this->Active == EGL)
  {
    EGLLibrary& lib = EGLLib();
    if (lib.GetCurrentContext() == this->EglContext)
    {
      lib.MakeCurrent(lib.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (this->EglSurface != EGL_NO_SURFACE)
    {
      lib.DestroySurface(lib.Display, this->EglSurface);
    }
    lib.DestroyContext(lib.Display, this->EglContext);
    ReleaseEGLDisplay();
  }
  else if (this->Active == OSMesa)
  {
    OSMesaLibrary& lib = OSMesaLib();
    if (lib.GetCurrentContext() == this->MesaContext)
    {
      lib.MakeCurrent(nullptr, nullptr, 0, 0, 0);
    }
    lib.DestroyContext(this->MesaContext);
  }
  this->EglContext = EGL_NO_CONTEXT;
  this->EglSurface = EGL_NO_SURFACE;
  this->MesaContext = nullptr;
  this->Active = 0;
  this->ActiveName.clear();
}

void vtkTetHeadlessRenderWindow::Internals::MakeCurrent()
{
  if (this->Active == EGL && EGLLib().GetCurrentContext() != this->EglContext)
  {
    EGLLib().MakeCurrent(EGLLib().Display, this->EglSurface, this->EglSurface, this->EglContext);
  }
  else if (this->Active == OSMesa && OSMesaLib().GetCurrentContext() != this->MesaContext)
  {
    OSMesaLib().MakeCurrent(
      this->MesaContext, this->MesaBuffer.data(), GL_UNSIGNED_BYTE, SurfaceSize, SurfaceSize);
  }
}

bool vtkTetHeadlessRenderWindow::Internals::IsCurrent() const
{
  if (this->Active == EGL)
  {
    return EGLLib().GetCurrentContext() == this->EglContext;
  }
  if (this->Active == OSMesa)
  {
    return OSMesaLib().GetCurrentContext() == this->MesaContext;
  }
  return false;
}

vtkStandardNewMacro(vtkTetHeadlessRenderWindow);

vtkTetHeadlessRenderWindow::vtkTetHeadlessRenderWindow()
  : Platform(GetDefaultPlatform())
  , Impl(new Internals)
{
  this->ShowWindow = false;
  this->UseOffScreenBuffers = true;
  this->SetWindowName("TetVolume headless");
}

vtkTetHeadlessRenderWindow::~vtkTetHeadlessRenderWindow()
{
  this->Finalize();
}

int vtkTetHeadlessRenderWindow::GetDefaultPlatform()
{
  const char* value = std::getenv("TETVOLUME_HEADLESS");
  if (value && !strcasecmp(value, "egl"))
  {
    return EGL;
  }
  if (value && !strcasecmp(value, "osmesa"))
  {
    return OSMesa;
  }
  return Automatic;
}

void vtkTetHeadlessRenderWindow::SetPlatform(int platform)
{
  platform = platform == EGL || platform == OSMesa ? platform : Automatic;
  if (platform != this->Platform)
  {
    this->Finalize();
    this->Platform = platform;
    this->Impl->Failed = false;
    this->Impl->Error.clear();
    this->Modified();
  }
}

const char* vtkTetHeadlessRenderWindow::GetActivePlatformName()
{
  return this->Impl->ActiveName.c_str();
}

const char* vtkTetHeadlessRenderWindow::GetPlatformError()
{
  return this->Impl->Error.c_str();
}

bool vtkTetHeadlessRenderWindow::InitializeContext()
{
  Internals& impl = *this->Impl;
  if (impl.Active)
  {
    return true;
  }
  if (impl.Failed)
  {
    return false;
  }
  std::string eglError, mesaError;
  if ((this->Platform != OSMesa && impl.CreateEGL(eglError)) ||
    (this->Platform != EGL && impl.CreateOSMesa(mesaError)))
  {
    impl.Error.clear();
    return true;
  }
  impl.Failed = true;
  impl.Error = "no OpenGL without an X display:";
  if (this->Platform != OSMesa)
  {
    impl.Error += " EGL: " + eglError + ";";
  }
  if (this->Platform != EGL)
  {
    impl.Error += " OSMesa: " + mesaError + ";";
  }
  impl.Error += " install Mesa's EGL (Debian: apt-get install libegl1 libegl-mesa0) or OSMesa "
                "(libosmesa6), or set DISPLAY to a running X server";
  if (!Reported)
  {
    Reported = true;
    vtkErrorMacro(<< impl.Error);
  }
  return false;
}

void vtkTetHeadlessRenderWindow::Initialize()
{
  if (!this->Impl->Active && this->InitializeContext())
  {
    this->Impl->MakeCurrent();
    this->OpenGLInit();
  }
}

void vtkTetHeadlessRenderWindow::Finalize()
{
  if (this->Impl->Active)
  {
    this->Impl->MakeCurrent();
    this->ReleaseGraphicsResources(this);
    this->Impl->Destroy();
  }
  this->Initialized = false;
}

void vtkTetHeadlessRenderWindow::Render()
{
  if (!this->Impl->Active)
  {
    this->Initialize();
    if (!this->Impl->Active)
    {
      return;
    }
  }
  this->Superclass::Render();
}

void vtkTetHeadlessRenderWindow::OpenGLInitContext()
{
  this->ContextCreationTime.Modified();
  if (this->Initialized)
  {
    return;
  }
  // glewInit does the GL part first, then GLX's, which has no display here.
  const GLenum result = glewInit();
  const bool glxOnly =
    result == GLEW_ERROR_NO_GLX_DISPLAY || result == GLEW_ERROR_GLX_VERSION_11_ONLY;
  if ((result != GLEW_OK && !glxOnly) || !GLEW_VERSION_3_2)
  {
    vtkErrorMacro("OpenGL 3.2 is not available through " << this->Impl->ActiveName << " (GLEW: "
                                                         << glewGetErrorString(result) << ")");
    return;
  }
  this->Initialized = true;
  GLfloat range[2] = { 1.0f, 1.0f };
  glGetFloatv(this->LineSmoothing ? GL_SMOOTH_LINE_WIDTH_RANGE : GL_ALIASED_LINE_WIDTH_RANGE, range);
  glGetError();
  this->MaximumHardwareLineWidth = range[1];
}

int vtkTetHeadlessRenderWindow::ReadPixels(
  const vtkRecti& rect, int front, int glFormat, int glType, void* data, int right)
{
  if (this->Impl->Active && this->Initialized)
  {
    return this->Superclass::ReadPixels(rect, front, glFormat, glType, data, right);
  }
  const size_t components = glFormat == GL_RGBA ? 4 : (glFormat == GL_RGB ? 3 : 1);
  const size_t bytes = glType == GL_FLOAT ? sizeof(float) : 1;
  std::memset(data, 0,
    static_cast<size_t>(rect.GetWidth()) * static_cast<size_t>(rect.GetHeight()) * components *
      bytes);
  return VTK_ERROR;
}

int vtkTetHeadlessRenderWindow::GetZbufferData(int x1, int y1, int x2, int y2, float* z)
{
  if (this->Impl->Active && this->Initialized)
  {
    return this->Superclass::GetZbufferData(x1, y1, x2, y2, z);
  }
  const size_t n = static_cast<size_t>(std::abs(x2 - x1) + 1) * (std::abs(y2 - y1) + 1);
  std::fill(z, z + n, 1.0f);
  return VTK_ERROR;
}

void vtkTetHeadlessRenderWindow::MakeCurrent()
{
  this->Impl->MakeCurrent();
}

void vtkTetHeadlessRenderWindow::ReleaseCurrent()
{
  if (this->Impl->IsCurrent())
  {
    if (this->Impl->Active == EGL)
    {
      EGLLib().MakeCurrent(EGLLib().Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    else
    {
      OSMesaLib().MakeCurrent(nullptr, nullptr, 0, 0, 0);
    }
  }
}

bool vtkTetHeadlessRenderWindow::IsCurrent()
{
  return this->Impl->IsCurrent();
}

int vtkTetHeadlessRenderWindow::SupportsOpenGL()
{
  return this->InitializeContext() ? 1 : 0;
}

int vtkTetHeadlessRenderWindow::IsDirect()
{
  return this->Impl->Active ? 1 : 0;
}

#if VTK_MAJOR_VERSION == 9 && VTK_MINOR_VERSION < 2
bool vtkTetHeadlessRenderWindow::IsDrawable()
{
  return this->Impl->Active != 0;
}
#endif

void* vtkTetHeadlessRenderWindow::GetGenericContext()
{
  return this->Impl->Active == EGL ? static_cast<void*>(this->Impl->EglContext)
                                   : static_cast<void*>(this->Impl->MesaContext);
}

void* vtkTetHeadlessRenderWindow::GetGenericDisplayId()
{
  return this->Impl->Active == EGL ? static_cast<void*>(EGLLib().Display) : nullptr;
}

void vtkTetHeadlessRenderWindow::SetUseOffScreenBuffers(bool)
{
  this->Superclass::SetUseOffScreenBuffers(true);
}

void vtkTetHeadlessRenderWindow::SetShowWindow(bool)
{
  this->Superclass::SetShowWindow(false);
}

void vtkTetHeadlessRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* names[] = { "Automatic", "EGL", "OSMesa" };
  os << indent << "Platform: " << names[this->Platform] << "\n";
  os << indent << "ActivePlatform: " << this->Impl->ActiveName << "\n";
  os << indent << "PlatformError: " << this->Impl->Error << "\n";
}
