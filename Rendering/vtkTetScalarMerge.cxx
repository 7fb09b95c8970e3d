#include "vtkTetScalarMerge.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h"
#include "vtkTetBufferTexture.h"
#include "vtkTetGLUtilities.h"
#include "vtkTransformFeedback.h"
#include "vtk_glew.h"

#include "vtkTetScalarMergeFS.h"
#include "vtkTetScalarMergeVS.h"

vtkStandardNewMacro(vtkTetScalarMerge);

//------------------------------------------------------------------------------
vtkTetScalarMerge::vtkTetScalarMerge() = default;
vtkTetScalarMerge::~vtkTetScalarMerge() = default;

//------------------------------------------------------------------------------
bool vtkTetScalarMerge::Merge(vtkOpenGLRenderWindow* context, vtkTetBufferTexture* points,
  vtkTetBufferTexture* scalars, vtkTetBufferTexture* target, vtkIdType count)
{
  this->LastError.clear();
  if (this->Context != context)
  {
    this->ReleaseGraphicsResources(this->Context);
    this->Context = context;
  }
  if (!this->Capture)
  {
    this->Capture = vtkSmartPointer<vtkTransformFeedback>::New();
    this->Capture->AddVarying(vtkTransformFeedback::Color_RGBA_F, "tetMerged");
  }
  vtkShaderProgram* program = context->GetShaderCache()->ReadyShaderProgram(
    vtkTetScalarMergeVS, vtkTetScalarMergeFS, "", this->Capture);
  if (!program)
  {
    this->LastError = "could not build the scalar merge shader";
    return false;
  }
  if (!this->VAO)
  {
    this->VAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  }
  vtkTetGLUtilities::DrainErrors();
  points->Activate();
  scalars->Activate();
  program->SetUniformi("tetOldPoints", points->GetTextureUnit());
  program->SetUniformi("tetNewScalars", scalars->GetTextureUnit());
  this->VAO->Bind();
  glEnable(GL_RASTERIZER_DISCARD);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, target->GetBufferHandle());
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(count));
  glEndTransformFeedback();
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  glDisable(GL_RASTERIZER_DISCARD);
  this->VAO->Release();
  points->Deactivate();
  scalars->Deactivate();
  if (glGetError() != GL_NO_ERROR)
  {
    this->LastError = "the GL failed to merge the scalars into the points buffer";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkTetScalarMerge::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Context && window && window != this->Context)
  {
    return;
  }
  if (this->VAO)
  {
    this->VAO->ReleaseGraphicsResources();
  }
  this->VAO = nullptr;
  this->Context = nullptr;
}

//------------------------------------------------------------------------------
void vtkTetScalarMerge::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Context: " << this->Context.Get() << "\n";
}
