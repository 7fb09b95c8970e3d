#include "vtkTetHeadlessWindowFactory.h"

#include "vtkTetHeadlessRenderWindow.h"
#include "vtkVersionMacros.h"

#include <dlfcn.h>
#include <strings.h>

#include <cstdlib>
#include <cstring>

// RenderingOpenGL2's auto-initialization (exported by that library).
void vtkRenderingOpenGL2_AutoInit_Construct();

namespace
{
vtkObject* CreateHeadlessWindow()
{
  return vtkTetHeadlessRenderWindow::New();
}

// Opening the display is the only sure test: DISPLAY may name a server that
// is gone (a closed ssh session, a stopped Xvfb).  The connection stays open:
// closing the only client would make an Xvfb without -noreset reset itself
// just as VTK connects.
bool XDisplayReachable()
{
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name)
  {
    return false;
  }
  void* x11 = dlopen("libX11.so.6", RTLD_LAZY | RTLD_LOCAL);
  using OpenDisplay = void* (*)(const char*);
  auto open = x11 ? reinterpret_cast<OpenDisplay>(dlsym(x11, "XOpenDisplay")) : nullptr;
  static void* display = open ? open(name) : nullptr;
  return display != nullptr;
}

bool AutoInitDone = false;
}

vtkStandardNewMacro(vtkTetHeadlessWindowFactory);

vtkTetHeadlessWindowFactory::vtkTetHeadlessWindowFactory()
{
  this->RegisterOverride("vtkRenderWindow", "vtkTetHeadlessRenderWindow",
    "OpenGL without an X display (EGL or OSMesa)", 1, CreateHeadlessWindow);
}

const char* vtkTetHeadlessWindowFactory::GetVTKSourceVersion()
{
  return VTK_SOURCE_VERSION;
}

const char* vtkTetHeadlessWindowFactory::GetDescription()
{
  return "TetVolume headless render window";
}

bool vtkTetHeadlessWindowFactory::IsHeadlessWanted()
{
  static const bool wanted = [] {
#if defined(__linux__) || defined(__FreeBSD__)
    const char* mode = std::getenv("TETVOLUME_HEADLESS");
    if (mode && (!strcasecmp(mode, "off") || !strcasecmp(mode, "x") || !strcmp(mode, "0")))
    {
      return false;
    }
    if (mode && *mode)
    {
      return true;
    }
    return !XDisplayReachable();
#else
    return false;
#endif
  }();
  return wanted;
}

void vtkTetHeadlessWindowFactory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

// The module's auto-initialization (VTK_MODULE_AUTOINIT of RenderingCore).
// RenderingOpenGL2's factory is registered first, whatever the order the
// program initializes the modules in, so that its X window can be switched
// off here and ours is the one vtkRenderWindow::New() finds.
VTKRENDERINGTETVOLUME_EXPORT void vtkRenderingTetVolume_AutoInit_Construct()
{
  if (AutoInitDone)
  {
    return;
  }
  AutoInitDone = true;
  vtkRenderingOpenGL2_AutoInit_Construct();
  if (vtkTetHeadlessWindowFactory::IsHeadlessWanted())
  {
    vtkObjectFactory::SetAllEnableFlags(0, "vtkRenderWindow");
    vtkTetHeadlessWindowFactory* factory = vtkTetHeadlessWindowFactory::New();
    vtkObjectFactory::RegisterFactory(factory); // held by the factory list until exit
    factory->Delete();
  }
}
