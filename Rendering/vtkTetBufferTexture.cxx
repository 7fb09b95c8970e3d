#include "vtkTetBufferTexture.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTetGLUtilities.h"
#include "vtkTextureUnitManager.h"
#include "vtkWindow.h"
#include "vtk_glew.h"

#include <sstream>

vtkStandardNewMacro(vtkTetBufferTexture);

namespace
{
vtkIdType MaximumTexelsOverride = 0;

GLenum InternalFormat(int format)
{
  switch (format)
  {
    case vtkTetBufferTexture::R32F:
      return GL_R32F;
    case vtkTetBufferTexture::RGBA32F:
      return GL_RGBA32F;
    case vtkTetBufferTexture::R32I:
      return GL_R32I;
    case vtkTetBufferTexture::RGB32I:
      return GL_RGB32I;
    default:
      return GL_RGBA32I;
  }
}
}

//------------------------------------------------------------------------------
vtkTetBufferTexture::vtkTetBufferTexture() = default;

vtkTetBufferTexture::~vtkTetBufferTexture()
{
  // Objects of a context that is gone died with it; only a live one leaks.
  if ((this->Buffer || this->Texture) && this->Context)
  {
    vtkWarningMacro("Released without ReleaseGraphicsResources(); GL objects leak.");
  }
}

//------------------------------------------------------------------------------
int vtkTetBufferTexture::GetTexelBytes(int format)
{
  return (format == R32F || format == R32I) ? 4 : (format == RGB32I ? 12 : 16);
}

//------------------------------------------------------------------------------
bool vtkTetBufferTexture::SupportsRGB32I(vtkOpenGLRenderWindow* context)
{
  context->MakeCurrent();
  return GLEW_VERSION_4_0 || GLEW_ARB_texture_buffer_object_rgb32;
}

//------------------------------------------------------------------------------
void vtkTetBufferTexture::SetMaximumTexelsOverride(vtkIdType texels)
{
  MaximumTexelsOverride = texels;
}

vtkIdType vtkTetBufferTexture::GetMaximumTexelsOverride()
{
  return MaximumTexelsOverride;
}

//------------------------------------------------------------------------------
vtkIdType vtkTetBufferTexture::GetMaximumTexels(vtkOpenGLRenderWindow* context)
{
  GLint limit = 0;
  context->GetState()->vtkglGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &limit);
  vtkIdType texels = static_cast<vtkIdType>(limit);
  if (MaximumTexelsOverride > 0 && MaximumTexelsOverride < texels)
  {
    texels = MaximumTexelsOverride;
  }
  return texels;
}

//------------------------------------------------------------------------------
bool vtkTetBufferTexture::IsReady(vtkOpenGLRenderWindow* context) const
{
  return this->Texture != 0 && this->Context == context;
}

//------------------------------------------------------------------------------
bool vtkTetBufferTexture::Upload(
  vtkOpenGLRenderWindow* context, const void* data, size_t texels, int format)
{
  this->LastError.clear();
  if (this->Context && this->Context != context)
  {
    this->ReleaseGraphicsResources(this->Context); // makes the old context current
    context->MakeCurrent();
  }
  if (!this->Context)
  {
    this->Buffer = this->Texture = 0; // died with their context
  }
  this->Context = context;
  const vtkIdType limit = GetMaximumTexels(context);
  if (texels > static_cast<size_t>(limit))
  {
    std::ostringstream msg;
    msg << "needs " << texels << " texels in one buffer texture, but this GL allows "
        << limit << " (GL_MAX_TEXTURE_BUFFER_SIZE)";
    this->LastError = msg.str();
    return false;
  }
  // Errors other code left behind must not pass for ours.
  vtkTetGLUtilities::DrainErrors();
  if (!this->Buffer)
  {
    glGenBuffers(1, &this->Buffer);
    glGenTextures(1, &this->Texture);
  }
  // An empty buffer still gets one texel so the sampler is complete.
  const size_t bytes = std::max<size_t>(texels, 1) * GetTexelBytes(format);
  glBindBuffer(GL_TEXTURE_BUFFER, this->Buffer);
  glBufferData(GL_TEXTURE_BUFFER, bytes, texels ? data : nullptr, GL_STATIC_DRAW);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  glBindTexture(GL_TEXTURE_BUFFER, this->Texture);
  glTexBuffer(GL_TEXTURE_BUFFER, InternalFormat(format), this->Buffer);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  if (glGetError() != GL_NO_ERROR)
  {
    this->LastError = "the GL could not allocate the buffer (out of GPU memory?)";
    this->ReleaseGraphicsResources(context);
    return false;
  }
  this->Bytes = static_cast<vtkIdType>(bytes);
  return true;
}

//------------------------------------------------------------------------------
void vtkTetBufferTexture::Activate()
{
  if (!this->Context || !this->Texture)
  {
    return;
  }
  if (this->TextureUnit < 0)
  {
    this->TextureUnit = this->Context->GetTextureUnitManager()->Allocate();
  }
  if (this->TextureUnit < 0)
  {
    vtkErrorMacro("No free texture unit.");
    return;
  }
  this->Context->GetState()->vtkglActiveTexture(GL_TEXTURE0 + this->TextureUnit);
  glBindTexture(GL_TEXTURE_BUFFER, this->Texture);
}

//------------------------------------------------------------------------------
void vtkTetBufferTexture::Deactivate()
{
  if (!this->Context || this->TextureUnit < 0)
  {
    return;
  }
  this->Context->GetState()->vtkglActiveTexture(GL_TEXTURE0 + this->TextureUnit);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  this->Context->GetTextureUnitManager()->Free(this->TextureUnit);
  this->TextureUnit = -1;
}

//------------------------------------------------------------------------------
void vtkTetBufferTexture::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Context && window && window != this->Context)
  {
    return; // another window's resources; ours live on
  }
  if (this->TextureUnit >= 0)
  {
    this->Deactivate();
  }
  // GL objects can only be deleted in their own, current context.
  if (window && this->Context && (this->Buffer || this->Texture))
  {
    window->MakeCurrent();
    glDeleteTextures(1, &this->Texture);
    glDeleteBuffers(1, &this->Buffer);
  }
  this->Buffer = this->Texture = 0;
  this->Bytes = 0;
  this->Context = nullptr;
}

//------------------------------------------------------------------------------
void vtkTetBufferTexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Bytes: " << this->Bytes << "\n";
  os << indent << "TextureUnit: " << this->TextureUnit << "\n";
}
