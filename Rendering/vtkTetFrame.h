/**
 * @class   vtkTetFrame
 * @brief   The transforms one frame of a TetVolume mapper needs, in double
 *          precision, and the uniforms every pass's rays read from them.
 *
 * MVP: the normalized mesh frame of vtkTetMeshBuffers to clip space, scaled
 * so its entries are near 1 (homogeneous coordinates do not care, and float
 * clip coordinates of meshes at 1e-30 would otherwise vanish in the
 * rasterizer); InverseMVP its inverse; DataToWorld the volume's matrix; the
 * linear part of normalized frame to world split as LengthScale *
 * LengthMatrix, so float lengths neither overflow nor underflow.  Eye: the
 * centre of projection in the normalized frame, homogeneous, of unit
 * length: w > 0 for a perspective projection, w = 0 and xyz toward the
 * viewer for a parallel one (the clip-space point (0, 0, -1, 0) mapped back,
 * so view shear and stereo are honoured).
 *
 * Private to the module (GLM in the interface): neither installed nor
 * wrapped.
 */

#ifndef vtkTetFrame_h
#define vtkTetFrame_h

#include <glm/glm.hpp> // For the transforms

class vtkRenderer;
class vtkShaderProgram;
class vtkVolume;

class vtkTetFrame
{
public:
  /**
   * The frame of `vol` seen by `ren`'s camera in a width x height target,
   * for buffers whose normalized frame has this centre and scale.  The
   * projection's aspect ratio is width / height unless `aspect` is given
   * (a coarse target covering a viewport of another shape, to rounding).
   */
  static vtkTetFrame Compute(vtkRenderer* ren, vtkVolume* vol, const double center[3],
    double scale, int width, int height, double aspect = 0.0);

  /** tetInvMVP, tetRayNear, tetRayDir and tetViewportSize: what tetPixelRay() reads. */
  void SetRayUniforms(vtkShaderProgram* program) const;

  /** tetLengthMatrix and tetLengthScale: ray parameter to world length. */
  void SetLengthUniforms(vtkShaderProgram* program) const;

  glm::dmat4 MVP;
  glm::dmat4 InverseMVP;
  glm::dmat4 DataToWorld;
  glm::dmat3 LengthMatrix;
  double LengthScale = 1.0;
  glm::dvec4 Eye;
  glm::dvec3 EyeData; // perspective: the eye in data coordinates
  int Width = 0;
  int Height = 0;
};

#endif
