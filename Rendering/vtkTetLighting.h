/**
 * @class   vtkTetLighting
 * @brief   The lighting of one TetVolume frame: which shader variant it
 *          needs and the uniforms of vtkTetShading.glsl.
 *
 * Shading is on when component 0 of the volume property shades, the blend
 * is composite and the scalars are point scalars (a cell scalar has no
 * gradient inside its tet).  The renderer's switched-on lights count, up to
 * MaxLights, as directional lights along their transformed position to
 * focal point (positional lights included: the integral is exact only for
 * a light direction constant along a segment).  vtkTetVolumeReference
 * models the same lighting in double precision.
 *
 * Private to the module (GLM in the interface): neither installed nor
 * wrapped.
 */
#ifndef vtkTetLighting_h
#define vtkTetLighting_h

#include <glm/glm.hpp> // For the light vectors

#include <string> // For the defines
#include <vector> // For the lights

class vtkRenderer;
class vtkShaderProgram;
class vtkTetFrame;
class vtkVolumeProperty;

class vtkTetLighting
{
public:
  static constexpr int MaxLights = 8;

  /**
   * This frame's lighting.  scalarScale: the largest scalar magnitude of
   * the mesh (a tet whose scalars differ by at most 1e-4 of it is unlit).
   */
  void Update(vtkRenderer* ren, vtkVolumeProperty* property, bool composite, bool cellScalars,
    double scalarScale);

  bool IsOn() const { return this->On; }

  /** Switched-on lights beyond MaxLights, left out (the mapper warns). */
  int GetNumberOfIgnoredLights() const { return this->IgnoredLights; }

  /** TET_SHADE, TET_LIGHTS and TET_TWO_SIDED when on; "" when off. */
  std::string GetDefines() const;

  /** The uniforms of vtkTetShading.glsl (nothing when off). */
  void SetUniforms(vtkShaderProgram* program, const vtkTetFrame& frame) const;

private:
  bool On = false;
  bool TwoSided = true;
  int IgnoredLights = 0;
  float Ambient = 0.0f;
  float SpecularPower = 1.0f;
  float FlatBelow = 0.0f;
  std::vector<glm::vec3> Directions;
  std::vector<glm::vec3> Diffuse;
  std::vector<glm::vec3> Specular;
};

#endif
