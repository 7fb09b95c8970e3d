// vtkGPUCellProjectionMapper's interactive frames: AutoAdjustSampleDistances and the image
// sample distances (TetVolumeInteractiveCases.cxx): still renders the same
// to the bit with the feature on or off, a coarse frame when the allocated
// time is short, coarse frames against the exact reference.
#include "TetVolumeInteractiveCases.h"
#include "TetVolumeTestUtilities.h"

#include "vtkGPUCellProjectionMapper.h"

#include <cstdlib>

int TestGPUCellProjectionInteractive(int argc, char* argv[])
{
  tetvolume_test::InteractiveBounds bounds;
  // Measured 58.2, 51.6, 57.1 and 43.8 dB (llvmpipe), less 2 to 3 dB for
  // other rasterizers' rounding.
  bounds.MinPSNR2 = 56.0;
  bounds.MinPSNR4 = 49.0;
  bounds.MinPSNRSphere2 = 54.0;
  bounds.MinPSNRGallery2 = 41.0;
  const int failures = tetvolume_test::CheckInteractiveFrames(
    tetvolume_test::DataDirectory(argc, argv), tetvolume_test::TempDirectory(argc, argv),
    [] { return vtkSmartPointer<vtkGPUCellProjectionMapper>::New(); },
    bounds);
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
