/**
 * @class   vtkTetSegmentIntegral
 * @brief   The shaders' segment integral (tetIntegrateSegment in
 *          vtkTetPreIntegration.glsl), step for step on the CPU.
 *
 * Premultiplied colour and opacity of a ray segment over the transfer
 * function's intervals (vtkTetTransferFunction), each piece integrated with
 * the Psi table as the GPU reads it (vtkTetPreIntegrationTable::LookupPsi),
 * in double precision.  The unit tests check it against the exact
 * reference, and so the algorithm the GPU runs.
 *
 * Private to the module: neither installed nor wrapped.
 */

#ifndef vtkTetSegmentIntegral_h
#define vtkTetSegmentIntegral_h

#include "vtkRenderingTetVolumeModule.h" // For export macro

class vtkTetTransferFunction;

class VTKRENDERINGTETVOLUME_EXPORT vtkTetSegmentIntegral
{
public:
  /**
   * A segment of world length `length` whose scalar runs linearly from sf to
   * sb: its premultiplied colour and opacity in rgba.
   */
  static void Integrate(
    vtkTetTransferFunction* tf, double sf, double sb, double length, double rgba[4]);
};

#endif
