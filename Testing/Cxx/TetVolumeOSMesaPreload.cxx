// Preloaded with libOSMesa.so.8 (LD_PRELOAD) for the OSMesa test runs.
//
// Debian's VTK loads GL through GLEW built for GLX, whose function lookups
// go through glXGetProcAddressARB: glvnd's answers dispatch to a GLX
// context, not to OSMesa's.  This glXGetProcAddressARB, ahead of libGLX in
// the lookup order, answers GL names from OSMesaGetProcAddress and leaves
// GLX's own to libGLX.  (libOSMesa preloaded likewise takes VTK's direct
// GL 1.1 calls.)

#include <dlfcn.h>

#include <cstring>

namespace
{
using Function = void (*)();
using Lookup = Function (*)(const char*);
using GLXLookup = Function (*)(const unsigned char*);
}

extern "C" __attribute__((visibility("default"))) Function glXGetProcAddressARB(
  const unsigned char* name)
{
  static const Lookup osmesa = reinterpret_cast<Lookup>(dlsym(RTLD_DEFAULT, "OSMesaGetProcAddress"));
  static const GLXLookup glx = reinterpret_cast<GLXLookup>(dlsym(RTLD_NEXT, "glXGetProcAddressARB"));
  const char* text = reinterpret_cast<const char*>(name);
  if (osmesa && std::strncmp(text, "glX", 3) != 0)
  {
    if (Function f = osmesa(text))
    {
      return f;
    }
  }
  return glx ? glx(name) : nullptr;
}

extern "C" __attribute__((visibility("default"))) Function glXGetProcAddress(
  const unsigned char* name)
{
  return glXGetProcAddressARB(name);
}
