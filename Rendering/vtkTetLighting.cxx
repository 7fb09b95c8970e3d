#include "vtkTetLighting.h"

#include "vtkCollection.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTetFrame.h"
#include "vtkVolumeProperty.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
void vtkTetLighting::Update(vtkRenderer* ren, vtkVolumeProperty* property, bool composite,
  bool cellScalars, double scalarScale)
{
  this->On = property && property->GetShade(0) && composite && !cellScalars;
  this->Directions.clear();
  this->Diffuse.clear();
  this->Specular.clear();
  this->IgnoredLights = 0;
  if (!this->On)
  {
    return;
  }
  this->TwoSided = ren->GetTwoSidedLighting() != 0;
  this->Ambient = static_cast<float>(property->GetAmbient(0));
  this->SpecularPower = static_cast<float>(property->GetSpecularPower(0));
  this->FlatBelow = static_cast<float>(1e-4 * scalarScale);
  const double kd = property->GetDiffuse(0);
  const double ks = property->GetSpecular(0);
  vtkLightCollection* lights = ren->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    double p[3], f[3], dc[3], sc[3];
    light->GetTransformedPosition(p);
    light->GetTransformedFocalPoint(f);
    const glm::dvec3 d = glm::dvec3(p[0], p[1], p[2]) - glm::dvec3(f[0], f[1], f[2]);
    const double intensity = light->GetIntensity();
    if (!light->GetSwitch() || !(glm::dot(d, d) > 0.0) || intensity == 0.0)
    {
      continue;
    }
    if (static_cast<int>(this->Directions.size()) == MaxLights)
    {
      ++this->IgnoredLights;
      continue;
    }
    light->GetDiffuseColor(dc);
    light->GetSpecularColor(sc);
    this->Directions.emplace_back(glm::normalize(d));
    this->Diffuse.emplace_back(kd * intensity * glm::dvec3(dc[0], dc[1], dc[2]));
    this->Specular.emplace_back(ks * intensity * glm::dvec3(sc[0], sc[1], sc[2]));
  }
  if (this->Directions.empty())
  {
    // No light: ambient only (an unused black slot, GLSL has no empty arrays).
    this->Directions.emplace_back(0.0f, 0.0f, 1.0f);
    this->Diffuse.emplace_back(0.0f);
    this->Specular.emplace_back(0.0f);
  }
}

//------------------------------------------------------------------------------
std::string vtkTetLighting::GetDefines() const
{
  if (!this->On)
  {
    return "";
  }
  return "#define TET_SHADE\n#define TET_LIGHTS " + std::to_string(this->Directions.size()) +
    "\n" + (this->TwoSided ? "#define TET_TWO_SIDED\n" : "");
}

//------------------------------------------------------------------------------
void vtkTetLighting::SetUniforms(vtkShaderProgram* program, const vtkTetFrame& frame) const
{
  if (!this->On)
  {
    return;
  }
  // Gradients transform with the inverse transpose; only their direction
  // matters, so its entries are scaled to about 1.
  glm::dmat3 normal = glm::transpose(glm::inverse(frame.LengthMatrix));
  double largest = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      largest = std::max(largest, std::abs(normal[i][j]));
    }
  }
  glm::mat3 normalMatrix(largest > 0.0 && std::isfinite(largest) ? normal / largest : normal);
  program->SetUniformMatrix3x3("tetNormalMatrix", glm::value_ptr(normalMatrix));
  program->SetUniformf("tetAmbient", this->Ambient);
  program->SetUniformf("tetSpecularPower", this->SpecularPower);
  program->SetUniformf("tetFlatBelow", this->FlatBelow);
  const int n = static_cast<int>(this->Directions.size());
  auto vec3s = [](const std::vector<glm::vec3>& v) {
    return reinterpret_cast<const float(*)[3]>(glm::value_ptr(v[0]));
  };
  program->SetUniform3fv("tetLightDirection", n, vec3s(this->Directions));
  program->SetUniform3fv("tetLightDiffuse", n, vec3s(this->Diffuse));
  program->SetUniform3fv("tetLightSpecular", n, vec3s(this->Specular));
}
