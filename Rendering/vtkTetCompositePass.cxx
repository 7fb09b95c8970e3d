#include "vtkTetCompositePass.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h"
#include "vtkTetPreIntegrationTable.h"
#include "vtkTetTransferFunction.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

vtkStandardNewMacro(vtkTetCompositePass);

//------------------------------------------------------------------------------
vtkTetCompositePass::vtkTetCompositePass() = default;

vtkTetCompositePass::~vtkTetCompositePass() = default;

//------------------------------------------------------------------------------
bool vtkTetCompositePass::Prepare(vtkOpenGLRenderWindow* context, const std::string& source)
{
  // A program the window released is built again.
  if (this->Quad && this->Quad->Program && this->Context == context && this->Source == source)
  {
    return true;
  }
  this->ReleaseGraphicsResources(this->Context);
  this->Context = context;
  this->Source = source;
  this->Quad = std::make_unique<vtkOpenGLQuadHelper>(context, nullptr, source.c_str(), "");
  return this->Quad->Program != nullptr;
}

//------------------------------------------------------------------------------
void vtkTetCompositePass::Render(vtkOpenGLRenderWindow* context, vtkTextureObject* image,
  vtkTextureObject* maxScalars, int channel, vtkTetPreIntegrationTable* table,
  vtkTetTransferFunction* tf)
{
  if (!this->Quad || !this->Quad->Program)
  {
    return;
  }
  vtkOpenGLState* ostate = context->GetState();
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  vtkShaderProgram* program = this->Quad->Program;
  context->GetShaderCache()->ReadyShaderProgram(program);
  this->Quad->VAO->Bind();
  const bool second = maxScalars != image;
  image->Activate();
  if (second)
  {
    maxScalars->Activate();
  }
  program->SetUniformi("tetAccum", image->GetTextureUnit());
  program->SetUniformi("tetMaxScalars", maxScalars->GetTextureUnit());
  program->SetUniformi("tetMaxScalarChannel", channel);
  table->Activate(program);
  tf->Activate(program);
  this->Quad->Render();
  tf->Deactivate();
  table->Deactivate();
  if (second)
  {
    maxScalars->Deactivate();
  }
  image->Deactivate();
}

//------------------------------------------------------------------------------
void vtkTetCompositePass::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Quad && this->Context && (!window || window == this->Context))
  {
    this->Quad->ReleaseGraphicsResources(this->Context);
  }
  this->Quad.reset();
  this->Source.clear();
  this->Context = nullptr;
}

//------------------------------------------------------------------------------
void vtkTetCompositePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Context: " << this->Context.Get() << "\n";
  os << indent << "Source: " << this->Source.size() << " characters\n";
  os << indent << "Ready: " << (this->Quad && this->Quad->Program ? "yes" : "no") << "\n";
}
