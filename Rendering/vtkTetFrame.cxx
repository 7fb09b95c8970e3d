#include "vtkTetFrame.h"

#include "vtkCamera.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTetGLM.h"
#include "vtkTetGLUtilities.h"
#include "vtkVolume.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
vtkTetFrame vtkTetFrame::Compute(vtkRenderer* ren, vtkVolume* vol, const double center[3],
  double scale, int width, int height, double aspect)
{
  auto maxAbs = [](const auto& m, int n) {
    double v = 0.0;
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < n; ++j)
      {
        v = std::max(v, std::abs(m[i][j]));
      }
    }
    return v > 0.0 && std::isfinite(v) ? v : 1.0;
  };
  vtkTetFrame f;
  f.Width = width;
  f.Height = height;
  const glm::dmat4 normToData(
    scale, 0, 0, 0, 0, scale, 0, 0, 0, 0, scale, 0, center[0], center[1], center[2], 1);
  f.DataToWorld = vtkTetToGLM(vol->GetMatrix());
  const glm::dmat4 worldToClip =
    vtkTetToGLM(ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      aspect > 0.0 ? aspect : static_cast<double>(width) / height, -1, 1));
  f.MVP = worldToClip * f.DataToWorld * normToData;
  f.MVP /= maxAbs(f.MVP, 4);
  f.InverseMVP = glm::inverse(f.MVP);
  f.InverseMVP /= maxAbs(f.InverseMVP, 4);
  const glm::dmat3 linear(f.DataToWorld * normToData);
  f.LengthScale = maxAbs(linear, 3);
  f.LengthMatrix = linear / f.LengthScale;
  f.Eye = f.InverseMVP * glm::dvec4(0.0, 0.0, -1.0, 0.0);
  if (ren->GetActiveCamera()->GetParallelProjection())
  {
    f.Eye.w = 0.0;
  }
  f.Eye /= glm::length(f.Eye);
  const glm::dvec4 eyeData = normToData * f.Eye;
  f.EyeData = f.Eye.w > 0.0 ? glm::dvec3(eyeData) / eyeData.w : glm::dvec3(0.0);
  return f;
}

//------------------------------------------------------------------------------
void vtkTetFrame::SetRayUniforms(vtkShaderProgram* program) const
{
  vtkTetGLUtilities::SetUniformMatrix(program, "tetInvMVP", this->InverseMVP);
  // The pixel ray's near point and near-to-far vector are affine in NDC
  // (x, y) (a plane's points share one homogeneous w); evaluated here in
  // double, since dividing the float inverse MVP's points in the shader moves
  // rays by 1e-4 of the mesh when the near plane is far closer than the far
  // one, enough to lift a ray grazing a boundary face out of the mesh.
  auto point = [&](double x, double y, double z) {
    const glm::dvec4 p = this->InverseMVP * glm::dvec4(x, y, z, 1.0);
    return glm::dvec3(p) / p.w;
  };
  const glm::dvec3 near0 = point(0, 0, -1), far0 = point(0, 0, 1);
  const glm::dvec3 nearX = point(1, 0, -1) - near0, nearY = point(0, 1, -1) - near0;
  const glm::dvec3 dirX = point(1, 0, 1) - far0 - nearX, dirY = point(0, 1, 1) - far0 - nearY;
  glm::mat3 rayNear(glm::dmat3(near0, nearX, nearY));
  glm::mat3 rayDir(glm::dmat3(far0 - near0, dirX, dirY));
  program->SetUniformMatrix3x3("tetRayNear", glm::value_ptr(rayNear));
  program->SetUniformMatrix3x3("tetRayDir", glm::value_ptr(rayDir));
  const float viewport[2] = { static_cast<float>(this->Width), static_cast<float>(this->Height) };
  program->SetUniform2f("tetViewportSize", viewport);
}

//------------------------------------------------------------------------------
void vtkTetFrame::SetLengthUniforms(vtkShaderProgram* program) const
{
  glm::mat3 lengthMatrix(this->LengthMatrix);
  program->SetUniformMatrix3x3("tetLengthMatrix", glm::value_ptr(lengthMatrix));
  program->SetUniformf("tetLengthScale", static_cast<float>(this->LengthScale));
}
