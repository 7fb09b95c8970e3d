// Watertight cell projection: the box of tets of TetVolumeWatertightBox.h
// drawn by vtkGPUCellProjectionMapper.  Rays run through grid vertices,
// along and across tet edges and in layers of faces seen edge-on, and the
// eye sits inside the box, on a vertex and on an edge: a tet lost or counted
// twice anywhere shows as a pixel off.
#include "TetVolumeWatertightBox.h"

#include "vtkGPUCellProjectionMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkVolumeProperty.h"

#include <cstdlib>

namespace
{
int CheckView(vtkImageData* box, vtkVolumeProperty* property, const char* name, bool parallel,
  const double position[3], const double focal[3], double scale)
{
  vtkNew<vtkGPUCellProjectionMapper> mapper;
  return tetvolume_test::CheckWatertightView(
    mapper, box, property, name, parallel, position, focal, scale, 0.001, 12.0);
}
}

int TestGPUCellProjectionWatertight(int, char*[])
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
  // Along x through vertices, rows and columns of pixel centres in layers
  // of faces seen edge-on (every face of the grid in those planes).
  const double side[3] = { 30.0, 4.0, 4.0 };
  const double sideFocal[3] = { 3.78125, 4.0, 4.0 };
  failures += CheckView(box, property, "parallel along x, edge-on layers", true, side, sideFocal, 4.0);
  // Perspective with the eye in a plane of grid faces, outside the box:
  // every face of that layer is seen edge-on, projected to a line.
  const double level[3] = { c[0] + 9.0, 4.03125, c[2] + 7.0 };
  const double levelFocal[3] = { c[0], 4.03125, c[2] };
  failures += CheckView(box, property, "perspective, eye in a layer of faces", false, level,
    levelFocal, 1.0);
  // The eye inside: in a tet, exactly on a grid vertex, on an edge.
  const double inside[3] = { 3.3, 4.1, 5.2 };
  const double away[3] = { 0.5, 1.0, 2.0 };
  failures += CheckView(box, property, "perspective, eye inside", false, inside, away, 1.0);
  const double vertex[3] = { 4.03125, 4.03125, 4.53125 };
  failures += CheckView(box, property, "perspective, eye on a vertex", false, vertex, away, 1.0);
  const double edge[3] = { 4.03125, 4.28125, 4.53125 };
  failures += CheckView(box, property, "perspective, eye on an edge", false, edge, c, 1.0);
  // The eye 7.5e-5 outside a face: faces around it cross the eye plane.
  const double hugging[3] = { c[0] + 0.3, c[1] - 0.2, Hi + 0.000075 };
  const double inward[3] = { c[0] - 2.0, c[1] + 1.5, Lo + 1.0 };
  failures +=
    CheckView(box, property, "perspective, eye hugging a face", false, hugging, inward, 1.0);
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
