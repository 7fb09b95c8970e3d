/**
 * @class   vtkTetPreIntegrationTable
 * @brief   Pre-integrated ray-segment colour and opacity on the GPU.
 *
 * Partial pre-integration (Moreland & Angel 2004) rather than a Röttger/Engel
 * 3D (sf, sb, l) table: on a piece of a segment where colour c and
 * attenuation tau are linear, with optical depths Df = tau_f l and Db = tau_b l
 * at its ends, the exact emission-absorption integral is
 *
 *   opacity = 1 - T,  T = exp(-(Df + Db) / 2)
 *   colour  = cf - cb T + (cb - cf) Psi(Df, Db),
 *   Psi     = integral_0^1 exp(-Df u - (Db - Df) u^2 / 2) du,
 *
 * and Psi depends on neither the scalars, the transfer function nor l.  So
 * one 2D table of Psi serves every transfer function and never needs
 * rebuilding, while the shader splits each segment at the transfer
 * function's nodes (vtkTetTransferFunction) and composites the pieces.  A 3D
 * table would bake the TF in at a fixed scalar resolution, blurring narrow
 * opacity peaks, and cost 16 MB or more per rebuild; this stays exact for
 * piecewise-linear TFs up to the Psi table's interpolation error (under
 * 1e-4).  Psi is tabulated at gamma = D / (1 + D) for D up to 64; thicker
 * pieces are integrated in parts of depth 64 (after the first, the ray is
 * opaque).
 *
 * The class owns the Psi table, on the CPU and as a texture; the transfer
 * function uploads its own intervals (vtkTetTransferFunction), and
 * vtkTetSegmentIntegral runs the shader's integral on the CPU.
 */

#ifndef vtkTetPreIntegrationTable_h
#define vtkTetPreIntegrationTable_h

#include "vtkObject.h"
#include "vtkRenderingTetVolumeModule.h" // For export macro
#include "vtkSmartPointer.h"             // For ivars

class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class VTKRENDERINGTETVOLUME_EXPORT vtkTetPreIntegrationTable : public vtkObject
{
public:
  static vtkTetPreIntegrationTable* New();
  vtkTypeMacro(vtkTetPreIntegrationTable, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Side of the square Psi table. */
  static constexpr int TableSize = 512;
  /** Optical depth of a piece above which it is split. */
  static constexpr double MaximumDepth = 64.0;

  /** Psi(Df, Db), computed to double precision by Gauss-Legendre quadrature. */
  static double Psi(double df, double db);

  /** Psi as the GPU reads it: bilinear interpolation of the float table. */
  static double LookupPsi(double df, double db);

  /** The float table, built once per process (TableSize^2 values). */
  static const float* GetPsiTable();

  /**
   * Upload the Psi texture (once per context).  Returns false with an error
   * if the GL lacks what it needs.
   */
  bool Update(vtkOpenGLRenderWindow* context);

  /**
   * Bind the texture and set the table's uniforms of the shaders' integral
   * (the transfer function's are vtkTetTransferFunction::Activate's).
   */
  void Activate(vtkShaderProgram* program);
  void Deactivate();

  void ReleaseGraphicsResources(vtkWindow* window);

  /** Bytes this table holds on the GPU. */
  vtkIdType GetGPUMemoryBytes() const;

protected:
  vtkTetPreIntegrationTable();
  ~vtkTetPreIntegrationTable() override;

  vtkSmartPointer<vtkTextureObject> PsiTexture;

private:
  vtkTetPreIntegrationTable(const vtkTetPreIntegrationTable&) = delete;
  void operator=(const vtkTetPreIntegrationTable&) = delete;
};

#endif
