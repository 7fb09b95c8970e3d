// vtkGPUTetraRayCastMapper's life in a scene: the steps both mappers share
// (TetVolumeLifecycleCases.cxx: two windows, resizing, removing and
// re-adding, releasing, the camera inside, multisampled windows with opaque
// geometry).  After each step the picture is checked against the exact
// reference.
#include "TetVolumeTestUtilities.h"

#include "vtkGPUTetraRayCastMapper.h"

#include <cstdlib>

int TestGPUTetraRayCastLifecycle(int argc, char* argv[])
{
  const std::string dir = tetvolume_test::DataDirectory(argc, argv);
  const int failures = tetvolume_test::CheckLifecycle(dir, [] {
    auto mapper = vtkSmartPointer<vtkGPUTetraRayCastMapper>::New();
    mapper->SetOpacityThreshold(1.0); // compared with the exact reference: no early end
    return mapper;
  });
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
