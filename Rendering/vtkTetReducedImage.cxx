#include "vtkTetReducedImage.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h"
#include "vtkTetGLUtilities.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "vtkTetReduceDepthFS.h"
#include "vtkTetUpsampleFS.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkTetReducedImage);

vtkTetReducedImage::vtkTetReducedImage() = default;

vtkTetReducedImage::~vtkTetReducedImage() = default;

//------------------------------------------------------------------------------
void vtkTetReducedImage::GetReducedSize(int w, int h, double d, int& rw, int& rh)
{
  rw = w;
  rh = h;
  if (d > 1.0 && w > 0 && h > 0)
  {
    rw = std::max(1, std::min(w, static_cast<int>(std::lround(w / d))));
    rh = std::max(1, std::min(h, static_cast<int>(std::lround(h / d))));
  }
}

//------------------------------------------------------------------------------
bool vtkTetReducedImage::Prepare(vtkOpenGLRenderWindow* context, int rw, int rh)
{
  if (this->Context != context)
  {
    this->ReleaseGraphicsResources(this->Context);
    this->Context = context;
  }
  if (!this->ReduceQuad)
  {
    this->ReduceQuad =
      std::make_unique<vtkOpenGLQuadHelper>(context, nullptr, vtkTetReduceDepthFS, "");
    this->UpsampleQuad =
      std::make_unique<vtkOpenGLQuadHelper>(context, nullptr, vtkTetUpsampleFS, "");
  }
  if (!this->ReduceQuad->Program || !this->UpsampleQuad->Program)
  {
    return false;
  }
  if (rw == this->Width && rh == this->Height && this->ImageFBO && this->DepthFBO)
  {
    return true;
  }
  vtkTetGLUtilities::Release(context, this->DepthFBO, this->ImageFBO, this->Depth, this->Image);
  this->Width = rw;
  this->Height = rh;
  this->Depth = vtkTetGLUtilities::NewRenderTarget(context, rw, rh, 1);
  this->Image = vtkTetGLUtilities::NewRenderTarget(context, rw, rh, 4);
  this->DepthFBO = vtkTetGLUtilities::NewFramebuffer(context, { this->Depth });
  this->ImageFBO = vtkTetGLUtilities::NewFramebuffer(context, { this->Image });
  if (!this->DepthFBO || !this->ImageFBO)
  {
    this->Width = this->Height = 0;
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkTetReducedImage::ReduceDepth(
  vtkOpenGLRenderWindow* context, vtkTextureObject* fullDepth, int rw, int rh)
{
  this->FullDepth = nullptr;
  if (!fullDepth || !this->Prepare(context, rw, rh))
  {
    return nullptr;
  }
  vtkOpenGLState* ostate = context->GetState();
  vtkOpenGLState::ScopedglViewport viewport(ostate);
  vtkOpenGLState::ScopedglEnableDisable blend(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable scissor(ostate, GL_SCISSOR_TEST);
  ostate->PushFramebufferBindings();
  this->DepthFBO->Bind();
  this->DepthFBO->ActivateDrawBuffers(1);
  ostate->vtkglViewport(0, 0, rw, rh);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  vtkShaderProgram* program = this->ReduceQuad->Program;
  context->GetShaderCache()->ReadyShaderProgram(program);
  this->ReduceQuad->VAO->Bind();
  fullDepth->Activate();
  program->SetUniformi("tetFullDepth", fullDepth->GetTextureUnit());
  this->ReduceQuad->Render();
  fullDepth->Deactivate();
  ostate->PopFramebufferBindings();
  this->FullDepth = fullDepth;
  return this->Depth;
}

//------------------------------------------------------------------------------
bool vtkTetReducedImage::BeginComposite(vtkOpenGLRenderWindow* context, int rw, int rh)
{
  if (!this->Prepare(context, rw, rh))
  {
    return false;
  }
  vtkOpenGLState* ostate = context->GetState();
  ostate->PushFramebufferBindings();
  this->ImageFBO->Bind();
  this->ImageFBO->ActivateDrawBuffers(1);
  ostate->vtkglViewport(0, 0, rw, rh);
  ostate->vtkglClearColor(0, 0, 0, 0);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  return true;
}

//------------------------------------------------------------------------------
void vtkTetReducedImage::EndComposite(vtkOpenGLRenderWindow* context, int x, int y, int w, int h)
{
  vtkOpenGLState* ostate = context->GetState();
  ostate->PopFramebufferBindings();
  if (!this->FullDepth || !this->UpsampleQuad || !this->UpsampleQuad->Program)
  {
    return;
  }
  ostate->vtkglViewport(x, y, w, h);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  vtkShaderProgram* program = this->UpsampleQuad->Program;
  context->GetShaderCache()->ReadyShaderProgram(program);
  this->UpsampleQuad->VAO->Bind();
  this->Image->Activate();
  this->Depth->Activate();
  this->FullDepth->Activate();
  program->SetUniformi("tetImage", this->Image->GetTextureUnit());
  program->SetUniformi("tetCoarseDepth", this->Depth->GetTextureUnit());
  program->SetUniformi("tetFullDepth", this->FullDepth->GetTextureUnit());
  this->UpsampleQuad->Render();
  this->FullDepth->Deactivate();
  this->Depth->Deactivate();
  this->Image->Deactivate();
  this->FullDepth = nullptr;
}

//------------------------------------------------------------------------------
void vtkTetReducedImage::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Context && window && window != this->Context)
  {
    return;
  }
  if (this->Context)
  {
    for (auto* quad : { this->ReduceQuad.get(), this->UpsampleQuad.get() })
    {
      if (quad)
      {
        quad->ReleaseGraphicsResources(this->Context);
      }
    }
    vtkTetGLUtilities::Release(
      this->Context, this->DepthFBO, this->ImageFBO, this->Depth, this->Image);
  }
  this->ReduceQuad.reset();
  this->UpsampleQuad.reset();
  this->DepthFBO = this->ImageFBO = nullptr;
  this->Depth = this->Image = nullptr;
  this->FullDepth = nullptr;
  this->Width = this->Height = 0;
  this->Context = nullptr;
}

//------------------------------------------------------------------------------
void vtkTetReducedImage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Width << " x " << this->Height << "\n";
}
