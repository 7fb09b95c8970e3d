#include "vtkTetOpaqueDepth.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTetGLUtilities.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

vtkStandardNewMacro(vtkTetOpaqueDepth);

vtkTetOpaqueDepth::vtkTetOpaqueDepth() = default;
vtkTetOpaqueDepth::~vtkTetOpaqueDepth() = default;

//------------------------------------------------------------------------------
vtkTextureObject* vtkTetOpaqueDepth::GetTexture() const
{
  return this->Texture;
}

//------------------------------------------------------------------------------
void vtkTetOpaqueDepth::Capture(vtkOpenGLRenderWindow* context, int x, int y, int w, int h)
{
  if (this->Context != context)
  {
    this->ReleaseGraphicsResources(this->Context);
    this->Context = context;
  }
  vtkOpenGLState* ostate = context->GetState();
  GLint readFBO = 0;
  GLint samples = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFBO);
  ostate->PushFramebufferBindings();
  ostate->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, readFBO); // GL_SAMPLES is the draw one's
  glGetIntegerv(GL_SAMPLES, &samples);
  int format = vtkTextureObject::Float32;
  if (samples > 0)
  {
    // A blit needs the same depth format on both sides.  Querying an absent
    // attachment's sizes is an error: ask its type first.
    auto query = [readFBO](GLenum fboAttachment, GLenum defaultAttachment, GLenum pname) {
      const GLenum attachment = readFBO ? fboAttachment : defaultAttachment;
      GLint value = GL_NONE;
      glGetFramebufferAttachmentParameteriv(
        GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &value);
      if (value == GL_NONE)
      {
        return 0;
      }
      glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, attachment, pname, &value);
      return static_cast<int>(value);
    };
    const int type = query(GL_DEPTH_ATTACHMENT, GL_DEPTH, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE);
    const int depthBits = query(GL_DEPTH_ATTACHMENT, GL_DEPTH, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE);
    const int stencilBits =
      query(GL_STENCIL_ATTACHMENT, GL_STENCIL, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE);
    format = type == GL_FLOAT ? vtkTextureObject::Float32
      : depthBits <= 16       ? vtkTextureObject::Fixed16
      : depthBits <= 24       ? (stencilBits > 0 ? -2 : vtkTextureObject::Fixed24)
                              : vtkTextureObject::Fixed32;
  }
  if (format != this->Format || w != this->Width || h != this->Height || !this->Texture)
  {
    vtkTetGLUtilities::Release(context, this->Texture, this->ResolveFBO);
    this->Texture = vtkTetGLUtilities::NewTexture(context);
    if (format == -2)
    {
      this->Texture->AllocateDepthStencil(w, h);
    }
    else
    {
      this->Texture->AllocateDepth(w, h, format);
    }
    this->Format = format;
    this->Width = w;
    this->Height = h;
  }
  if (samples == 0)
  {
    ostate->PopFramebufferBindings();
    this->Texture->CopyFromFrameBuffer(x, y, 0, 0, w, h);
    return;
  }
  if (!this->ResolveFBO)
  {
    this->ResolveFBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->ResolveFBO->SetContext(context);
    ostate->PushDrawFramebufferBinding();
    this->ResolveFBO->Bind(GL_DRAW_FRAMEBUFFER);
    this->ResolveFBO->AddDepthAttachment(this->Texture);
    this->ResolveFBO->DeactivateDrawBuffers();
    ostate->PopDrawFramebufferBinding();
  }
  this->ResolveFBO->Bind(GL_DRAW_FRAMEBUFFER);
  // The renderer's scissor box is in window pixels, our texture starts at 0:
  // it would clip the clear and the blit (as the GL specifies for both).
  vtkOpenGLState::ScopedglEnableDisable scissor(ostate, GL_SCISSOR_TEST);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  // Should the blit fail, there is no opaque geometry rather than garbage.
  vtkOpenGLState::ScopedglDepthMask depthMask(ostate);
  ostate->vtkglDepthMask(GL_TRUE);
  ostate->vtkglClearDepth(1.0);
  ostate->vtkglClear(GL_DEPTH_BUFFER_BIT);
  ostate->vtkglBlitFramebuffer(x, y, x + w, y + h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void vtkTetOpaqueDepth::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Context && window && window != this->Context)
  {
    return;
  }
  vtkTetGLUtilities::Release(window, this->ResolveFBO, this->Texture);
  this->Format = -1;
  this->Width = this->Height = 0;
}

//------------------------------------------------------------------------------
void vtkTetOpaqueDepth::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Width << " x " << this->Height << "\n";
}
