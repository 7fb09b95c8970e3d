// Watertight traversal of vtkGPUTetraRayCastMapper: the box of tets of
// TetVolumeWatertightBox.h seen by cameras whose rays run through grid
// vertices and along and across tet edges; a skipped or doubled tet
// anywhere shows as a pixel off.
#include "TetVolumeWatertightBox.h"

#include "vtkGPUTetraRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkVolumeProperty.h"

#include <cstdlib>
#include <iostream>

namespace
{
int CheckView(vtkImageData* box, vtkVolumeProperty* property, const char* name, bool parallel,
  const double position[3], const double focal[3], double scale)
{
  vtkNew<vtkGPUTetraRayCastMapper> mapper;
  mapper->SetOpacityThreshold(1.0);
  if (tetvolume_test::CheckWatertightView(
        mapper, box, property, name, parallel, position, focal, scale, 0.01, 8.0))
  {
    return 1;
  }
  std::cout << "  tets visited " << mapper->GetLastTetsVisited() << ", entry passes "
            << mapper->GetLastEntryPasses() << "\n";
  // Every boundary face of a box is on its convex hull: rays that leave are
  // done, and no second entry pass is drawn.
  if (mapper->GetLastEntryPasses() != 1)
  {
    std::cerr << "FAILED: " << name << ": " << mapper->GetLastEntryPasses()
              << " entry passes on a convex mesh (expected 1)\n";
    return 1;
  }
  return 0;
}
}

int TestGPUTetraRayCastWatertight(int, char*[])
{
  vtkSmartPointer<vtkImageData> box = tetvolume_test::MakeWatertightBox();
  vtkSmartPointer<vtkVolumeProperty> property = tetvolume_test::MakeWatertightProperty();
  const double Lo = tetvolume_test::WatertightLo, Hi = tetvolume_test::WatertightHi;
  int failures = 0;
  const double c[3] = { 3.78125, 3.78125, 3.78125 };
  // Pixel centres on the grid's vertex columns: rays along vertical edges.
  const double top[3] = { 4.0, 4.0, 30.0 };
  const double focal[3] = { 4.0, 4.0, 3.78125 };
  failures += CheckView(box, property, "parallel along z, through vertices", true, top, focal, 4.0);
  // Along the cube diagonal: rays through vertices and across edges.
  const double diagonal[3] = { c[0] + 20, c[1] + 20, c[2] + 20 };
  failures += CheckView(box, property, "parallel along the diagonal", true, diagonal, c, 6.5);
  const double corner[3] = { c[0] + 9, c[1] + 7, c[2] + 11 };
  failures += CheckView(box, property, "perspective from a corner", false, corner, c, 1.0);
  // The eye 1e-5 of the box's size outside a face: the entry faces around
  // it cross the eye plane, where the clipper cuts shared edges on its own
  // for each face (11 pixels lost before those faces grew in their plane).
  const double hugging[3] = { c[0] + 0.3, c[1] - 0.2, Hi + 0.000075 };
  const double inward[3] = { c[0] - 2.0, c[1] + 1.5, Lo + 1.0 };
  failures +=
    CheckView(box, property, "perspective, eye hugging a face", false, hugging, inward, 1.0);
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
