#include "vtkTetGLUtilities.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "vtkTetClip.h"
#include "vtkTetCommon.h"
#include "vtkTetPreIntegration.h"
#include "vtkTetShading.h"
#include "vtkTetSharedConstantsGLSL.h"
#include "vtkTetSideTests.h"

#include <glm/gtc/type_ptr.hpp>

//------------------------------------------------------------------------------
void vtkTetGLUtilities::SetUniformMatrix(
  vtkShaderProgram* program, const char* name, const glm::dmat4& m)
{
  glm::mat4 f(m);
  program->SetUniformMatrix4x4(name, glm::value_ptr(f));
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkTextureObject> vtkTetGLUtilities::NewTexture(
  vtkOpenGLRenderWindow* context, bool linear)
{
  auto t = vtkSmartPointer<vtkTextureObject>::New();
  t->SetContext(context);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  const int filter = linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
  t->SetMinificationFilter(filter);
  t->SetMagnificationFilter(filter);
  return t;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkTextureObject> vtkTetGLUtilities::NewRenderTarget(
  vtkOpenGLRenderWindow* context, int w, int h, int components, bool depth)
{
  auto t = NewTexture(context);
  if (depth)
  {
    t->AllocateDepth(w, h, vtkTextureObject::Float32);
  }
  else
  {
    t->Allocate2D(w, h, components, VTK_FLOAT);
  }
  return t;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkOpenGLFramebufferObject> vtkTetGLUtilities::NewFramebuffer(
  vtkOpenGLRenderWindow* context, std::initializer_list<vtkTextureObject*> colors,
  vtkTextureObject* depth)
{
  auto fbo = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
  fbo->SetContext(context);
  context->GetState()->PushFramebufferBindings();
  fbo->Bind();
  unsigned int index = 0;
  for (vtkTextureObject* color : colors)
  {
    fbo->AddColorAttachment(index++, color);
  }
  if (depth)
  {
    fbo->AddDepthAttachment(depth);
  }
  fbo->ActivateDrawBuffers(index);
  const bool ok = fbo->CheckFrameBufferStatus(GL_FRAMEBUFFER);
  context->GetState()->PopFramebufferBindings();
  return ok ? fbo : nullptr;
}

//------------------------------------------------------------------------------
std::string vtkTetGLUtilities::ComposeShader(const char* source, const std::string& defines)
{
  std::string s = source;
  vtkShaderProgram::Substitute(s, "//VTK::System::Dec",
    std::string("//VTK::System::Dec\n") + vtkTetSharedConstantsGLSL + defines, false);
  vtkShaderProgram::Substitute(s, "//TET::Common", vtkTetCommon);
  vtkShaderProgram::Substitute(s, "//TET::SideTests", vtkTetSideTests);
  vtkShaderProgram::Substitute(s, "//TET::PreIntegration", vtkTetPreIntegration);
  vtkShaderProgram::Substitute(s, "//TET::Clip", vtkTetClip);
  vtkShaderProgram::Substitute(s, "//TET::Shading", vtkTetShading);
  return s;
}

//------------------------------------------------------------------------------
void vtkTetGLUtilities::DrainErrors()
{
  for (int i = 0; i < 64 && glGetError() != GL_NO_ERROR; ++i)
  {
  }
}

//------------------------------------------------------------------------------
void vtkTetGLUtilities::ReadPixels(vtkOpenGLState* state, int w, int h, unsigned int format,
  unsigned int type, void* data, int alignment)
{
  GLint packAlignment = 4;
  state->vtkglGetIntegerv(GL_PACK_ALIGNMENT, &packAlignment);
  state->vtkglPixelStorei(GL_PACK_ALIGNMENT, alignment);
  glReadPixels(0, 0, w, h, format, type, data);
  state->vtkglPixelStorei(GL_PACK_ALIGNMENT, packAlignment);
}

//------------------------------------------------------------------------------
vtkTetGLUtilities::ScopedState::ScopedState(vtkOpenGLState* state)
  : State(state)
  , CullFaceMode(GL_BACK)
  , DepthRange{ 0.0, 1.0 }
  , DepthClamp(glIsEnabled(GL_DEPTH_CLAMP) == GL_TRUE)
  , Viewport(state)
  , Blend(state, GL_BLEND)
  , DepthTest(state, GL_DEPTH_TEST)
  , CullFace(state, GL_CULL_FACE)
  , Scissor(state, GL_SCISSOR_TEST)
  , DepthMask(state)
  , DepthFunc(state)
  , ClearColor(state)
  , BlendFunc(state)
{
  glGetIntegerv(GL_CULL_FACE_MODE, &this->CullFaceMode);
  glGetDoublev(GL_DEPTH_RANGE, this->DepthRange);
}

vtkTetGLUtilities::ScopedState::~ScopedState()
{
  this->State->vtkglCullFace(static_cast<unsigned int>(this->CullFaceMode));
  glDepthRange(this->DepthRange[0], this->DepthRange[1]);
  if (this->DepthClamp)
  {
    glEnable(GL_DEPTH_CLAMP);
  }
  else
  {
    glDisable(GL_DEPTH_CLAMP);
  }
}
