// Interactive frames (AutoAdjustSampleDistances and the image sample
// distances), the checks both mappers share: TetVolumeInteractiveCases.cxx.
#ifndef TetVolumeInteractiveCases_h
#define TetVolumeInteractiveCases_h

#include "vtkSmartPointer.h"

#include <functional>
#include <string>

class vtkTetVolumeMapper;

namespace tetvolume_test
{
/** The bounds a mapper's coarse frames are held to (measured, with a margin). */
struct InteractiveBounds
{
  double MinPSNR2 = 0.0;       // LOX post at image sample distance 2 vs the exact reference
  double MinPSNR4 = 0.0;       // ... at 4
  double MinPSNRSphere2 = 0.0; // an opaque sphere in LOX post at 2 vs the mapper's full frame
  double MinPSNRGallery2 = 0.0; // the eight-viewport gallery at 2 vs its still render
};

/**
 * Set/get and clamping; the eight-viewport gallery with the feature on and
 * off the same to the bit, every frame a full one; a short allocated time
 * (a high desired update rate) giving a coarse frame, and the still render
 * after it the full frame to the bit; coarse frames at fixed distances
 * against the bounds.  Mappers from `make`.  Returns the number of failures.
 */
int CheckInteractiveFrames(const std::string& dataDir, const std::string& tempDir,
  const std::function<vtkSmartPointer<vtkTetVolumeMapper>()>& make,
  const InteractiveBounds& bounds);
}

#endif
