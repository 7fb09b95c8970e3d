// Bad input for vtkGPUTetraRayCastMapper: each case either renders the
// correct picture (checked against the exact reference) or reports exactly
// one clear error over several frames, and never crashes or leaves the GL in
// an error state.  The cases both mappers share are in
// TetVolumeBadInputCases.cxx; the peel bound is the ray caster's own.
#include "TetVolumeTestUtilities.h"

#include "vtkDataSet.h"
#include "vtkGPUTetraRayCastMapper.h"
#include "vtkNew.h"

#include <cstdlib>
#include <iostream>

int TestGPUTetraRayCastBadInput(int argc, char* argv[])
{
  const std::string dir = tetvolume_test::DataDirectory(argc, argv);
  int failures = tetvolume_test::CheckBadInput(dir, [] {
    auto mapper = vtkSmartPointer<vtkGPUTetraRayCastMapper>::New();
    mapper->SetOpacityThreshold(1.0); // compared with the exact reference: no early end
    return mapper;
  });
  {
    // The peel bound: warned once, not every frame.
    vtkSmartPointer<vtkDataSet> spx = tetvolume_test::LoadDataset(dir, "spx");
    vtkNew<vtkGPUTetraRayCastMapper> mapper;
    mapper->SetMaximumPeels(1);
    const tetvolume_test::Counter c = tetvolume_test::RenderFrames(mapper, spx, spx);
    std::cout << "peel bound: " << c.Warnings << " warning(s)\n";
    if (c.Warnings != 1 || !mapper->GetLastPeelLimitReached())
    {
      std::cerr << "FAILED: the peel bound should warn exactly once\n";
      ++failures;
    }
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
