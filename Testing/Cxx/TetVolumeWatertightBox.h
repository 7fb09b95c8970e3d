// The watertight tests' scene, shared by both mappers' tests: a box of tets
// (a 16^3 voxel grid split into tets) with a constant scalar and transfer
// function, so each pixel's opacity is 1 - exp(-tau L) for the ray's chord L
// through the box, known exactly.  Pixel centres of the tests' cameras run
// through grid vertices, along and across tet edges and in layers of faces,
// so a tet lost or counted twice anywhere shows as a pixel off.
#ifndef TetVolumeWatertightBox_h
#define TetVolumeWatertightBox_h

#include "vtkSmartPointer.h"

class vtkImageData;
class vtkAbstractVolumeMapper;
class vtkVolumeProperty;

namespace tetvolume_test
{
/** The box [WatertightLo, WatertightHi]^3, vertices every 0.5. */
extern const double WatertightLo, WatertightHi;

/** The box with its scalar "s" (1 everywhere). */
vtkSmartPointer<vtkImageData> MakeWatertightBox();

/** White, attenuation 0.05 per unit length at every scalar. */
vtkSmartPointer<vtkVolumeProperty> MakeWatertightProperty();

/**
 * Render `box` with `mapper` at 128x128 from this camera (view up (0, 1,
 * 0.01), the clipping range `depth` either side of the focal distance, the
 * near plane at least `nearMin`), and compare every pixel with the exact
 * chord: 0 when every pixel is within 1/255 (8-bit rounding) and the box
 * covers an eighth of the picture, else 1, saying so.
 */
int CheckWatertightView(vtkAbstractVolumeMapper* mapper, vtkImageData* box,
  vtkVolumeProperty* property, const char* name, bool parallel, const double position[3],
  const double focal[3], double scale, double nearMin, double depth);
}

#endif
