/**
 * @class   vtkTetTransferFunction
 * @brief   A vtkVolumeProperty's colour and opacity as one piecewise-linear
 *          table of (scalar, colour, attenuation) nodes.
 *
 * Both TetVolume mappers integrate a ray segment exactly over each piece of
 * this table (see vtkTetPreIntegrationTable); the table's intervals reach
 * the GPU through Upload() and Activate().  The nodes are the union of the
 * colour function's and the opacity function's nodes, so every interior
 * opacity node counts (VTK 9.1's vtkUnstructuredGridPartialPreIntegration
 * drops those that are not also colour nodes).  Functions that are not
 * piecewise linear between their nodes (midpoint/sharpness, non-RGB colour
 * spaces) are resampled finely enough to be.
 *
 * Two opacity conventions:
 *  - UNSTRUCTURED_GRID (default): the attenuation coefficient is the TF
 *    opacity divided by the unit distance, as vtkProjectedTetrahedraMapper
 *    and vtkUnstructuredGridPartialPreIntegration read it.
 *  - GPU_RAY_CAST: the opacity is what accumulates over one unit distance,
 *    as in vtkGPUVolumeRayCastMapper: attenuation = -ln(1 - a) / unit.  This
 *    is not linear in the scalar, so extra nodes are inserted until linear
 *    interpolation of the attenuation is within 0.05 % of it.  Opacities of
 *    1 are clamped to 1 - 1e-6.
 */

#ifndef vtkTetTransferFunction_h
#define vtkTetTransferFunction_h

#include "vtkObject.h"
#include "vtkRenderingTetVolumeModule.h" // For export macro
#include "vtkSmartPointer.h"             // For ivars

#include <string> // For std::string
#include <vector> // For std::vector

class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTetBufferTexture;
class vtkVolumeProperty;
class vtkWindow;

class VTKRENDERINGTETVOLUME_EXPORT vtkTetTransferFunction : public vtkObject
{
public:
  static vtkTetTransferFunction* New();
  vtkTypeMacro(vtkTetTransferFunction, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OpacityConventions
  {
    UNSTRUCTURED_GRID = 0,
    GPU_RAY_CAST = 1
  };

  /**
   * Rebuild the nodes from component 0 of the property, when the property
   * or the convention changed since the last call.  Returns false (with
   * GetLastError()) when the property lacks a colour or opacity function.
   */
  bool Update(vtkVolumeProperty* property, int convention);

  const char* GetLastError() const { return this->LastError.c_str(); }

  int GetNumberOfNodes() const { return static_cast<int>(this->Scalar.size()); }

  /**
   * Evaluate the table at s: colour, attenuation (per world length) and
   * the TF's own opacity (for maximum intensity blending).
   */
  void Evaluate(double s, double rgb[3], double* attenuation, double* opacity) const;

  /**
   * The table as intervals between consecutive nodes, what the shaders and
   * the CPU emulation walk: interval j (0 to n) runs from node j - 1 to
   * node j, the first and the last reach out to -/+IntervalBound with the
   * end node's value (or zero where the TF is zero outside its range).
   * Twelve values per interval: (lo, hi, attenuation at lo, its slope in
   * s), (colour and opacity at lo), (their slopes in s), so that the value
   * at s is the one at lo plus (s - lo) times the slope.  Empty when the
   * table is.  Carrying the outside behaviour in the table keeps it out
   * of the shaders' inner loop.
   */
  const std::vector<double>& GetIntervals() const { return this->Intervals; }
  /** The intervals as GPU floats, three RGBA texels each. */
  const std::vector<float>& GetPackedIntervals() const { return this->Packed; }
  int GetNumberOfIntervals() const { return static_cast<int>(this->Intervals.size() / 12); }
  /** Where the outer intervals end: beyond every finite scalar the GPU sees. */
  static constexpr double IntervalBound = 2.0e38;

  ///@{
  /**
   * Whether the opacity and the colour are zero outside the nodes' range
   * (their functions' Clamping off) rather than held at the end values.
   */
  bool GetZeroOpacityOutside() const { return this->ZeroOpacityOutside; }
  bool GetZeroColorOutside() const { return this->ZeroColorOutside; }
  ///@}

  /** The largest attenuation of any node (per world length). */
  double GetMaximumAttenuation() const { return this->MaximumAttenuation; }

  /**
   * Upload the intervals (GetPackedIntervals) when they changed since the
   * last upload or the context did.  Returns false with an error if the GL
   * cannot hold them.
   */
  bool Upload(vtkOpenGLRenderWindow* context);

  /** Bind the intervals and set their uniforms of the shaders' integral. */
  void Activate(vtkShaderProgram* program);
  void Deactivate();

  void ReleaseGraphicsResources(vtkWindow* window);

  /** Node access for tests and the CPU emulation. */
  const std::vector<double>& GetNodeScalars() const { return this->Scalar; }
  const std::vector<double>& GetNodeColors() const { return this->Color; }
  const std::vector<double>& GetNodeAttenuations() const { return this->Attenuation; }
  const std::vector<double>& GetNodeOpacities() const { return this->Opacity; }

protected:
  vtkTetTransferFunction();
  ~vtkTetTransferFunction() override;

  vtkVolumeProperty* LastProperty = nullptr;
  vtkMTimeType LastPropertyTime = 0;
  int LastConvention = -1;
  std::string LastError;

  std::vector<double> Scalar;
  std::vector<double> Color; // 3 per node
  std::vector<double> Attenuation;
  std::vector<double> Opacity;
  std::vector<double> Intervals;
  std::vector<float> Packed;
  bool ZeroOpacityOutside = false;
  bool ZeroColorOutside = false;
  double MaximumAttenuation = 0.0;

  vtkSmartPointer<vtkTetBufferTexture> IntervalBuffer;
  vtkMTimeType IntervalBufferTime = 0;
  int UploadedIntervals = 0;

private:
  vtkTetTransferFunction(const vtkTetTransferFunction&) = delete;
  void operator=(const vtkTetTransferFunction&) = delete;
};

#endif
