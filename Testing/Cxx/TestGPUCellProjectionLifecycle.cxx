// vtkGPUCellProjectionMapper's life in a scene: the steps both mappers share
// (TetVolumeLifecycleCases.cxx) and, midway, swapping the visibility sort
// and back.  After each step the picture is checked against the exact
// reference.
#include "TetVolumeTestUtilities.h"

#include "vtkCellCenterDepthSort.h"
#include "vtkGPUCellProjectionMapper.h"
#include "vtkMPVONCVisibilitySort.h"
#include "vtkNew.h"

#include <cstdlib>
#include <iostream>

int TestGPUCellProjectionLifecycle(int argc, char* argv[])
{
  const std::string dir = tetvolume_test::DataDirectory(argc, argv);
  const int failures = tetvolume_test::CheckLifecycle(
    dir, [] { return vtkSmartPointer<vtkGPUCellProjectionMapper>::New(); },
    [](vtkTetVolumeMapper* mapper, const std::function<int(const char*)>& check) {
      auto* m = vtkGPUCellProjectionMapper::SafeDownCast(mapper);
      int failed = 0;
      // Another sort, then the default again.
      vtkNew<vtkCellCenterDepthSort> sort;
      m->SetVisibilitySort(sort);
      failed += check("cell-centre sort");
      if (m->GetVisibilitySort() != sort.Get())
      {
        std::cerr << "FAILED: GetVisibilitySort\n";
        ++failed;
      }
      m->SetVisibilitySort(nullptr);
      failed += check("MPVONC again");
      if (m->GetVisibilitySort() != m->GetMPVONCVisibilitySort())
      {
        std::cerr << "FAILED: GetVisibilitySort after SetVisibilitySort(nullptr)\n";
        ++failed;
      }
      return failed;
    });
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
