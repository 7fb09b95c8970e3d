// Watertight cell projection: TestGPUTetraRayCastWatertight's box of tets
// (a voxel grid split into tets, constant scalar and transfer function, so
// each pixel's opacity is 1 - exp(-tau L) for the ray's chord L through the
// box) drawn by vtkGPUCellProjectionMapper.  Rays run through grid vertices,
// along and across tet edges and in layers of faces seen edge-on, and the
// eye sits inside the box, on a vertex and on an edge: a tet lost or counted
// twice anywhere shows as a pixel off.
#include "TetVolumeTestUtilities.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkGPUCellProjectionMapper.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

namespace
{
// Box [Lo, Hi]^3, vertices every 0.5; with the first camera, pixel centres sit at
// (i + 0.5) / 16, so columns i = 8k run exactly through vertices.
const double Lo = 0.03125, Hi = 7.53125;
const double Tau = 0.05;               // attenuation per unit length

// Chord of the ray through the closed box, or the open one (a ray lying in
// a boundary plane is inside the first and outside the second).
double Chord(const glm::dvec3& o, const glm::dvec3& d, bool open = false)
{
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 3; ++i)
  {
    if (d[i] == 0.0)
    {
      if (open ? (o[i] <= Lo || o[i] >= Hi) : (o[i] < Lo || o[i] > Hi))
      {
        return 0.0;
      }
      continue;
    }
    double a = (Lo - o[i]) / d[i], b = (Hi - o[i]) / d[i];
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b));
  }
  return t1 > t0 ? (t1 - t0) * glm::length(d) : 0.0;
}

int CheckView(vtkImageData* box, vtkVolumeProperty* property, const char* name, bool parallel,
  const double position[3], const double focal[3], double scale)
{
  const int size = 128;
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->SetSize(size, size);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0, 0, 0);
  window->AddRenderer(ren);
  vtkNew<vtkGPUCellProjectionMapper> mapper;
  mapper->SetInputData(box);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  ren->AddVolume(volume);
  vtkCamera* camera = ren->GetActiveCamera();
  camera->SetParallelProjection(parallel);
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
  camera->SetViewUp(0, 1, 0.01);
  camera->SetParallelScale(scale);
  camera->SetViewAngle(40);
  const double dist = camera->GetDistance();
  camera->SetClippingRange(std::max(0.001, dist - 12.0), dist + 12.0);
  window->Render();
  vtkSmartPointer<vtkImageData> image = tetvolume_test::GrabWindow(window);
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());

  vtkMatrix4x4* worldToClip = camera->GetCompositeProjectionTransformMatrix(1.0, -1, 1);
  vtkNew<vtkMatrix4x4> inv;
  vtkMatrix4x4::Invert(worldToClip, inv);
  auto unproject = [&](double x, double y, double z) {
    double in[4] = { x, y, z, 1.0 }, out[4];
    inv->MultiplyPoint(in, out);
    return glm::dvec3(out[0], out[1], out[2]) / out[3];
  };
  int bad = 0, covered = 0;
  double worst = 0.0;
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      const double x = 2.0 * (i + 0.5) / size - 1.0, y = 2.0 * (j + 0.5) / size - 1.0;
      const glm::dvec3 o = unproject(x, y, -1.0);
      const glm::dvec3 d = unproject(x, y, 1.0) - o;
      const double expected = 255.0 * (1.0 - std::exp(-Tau * Chord(o, d)));
      const double grazing = 255.0 * (1.0 - std::exp(-Tau * Chord(o, d, true)));
      const double got = pixels->GetValue(3 * (j * size + i));
      covered += expected > 0.0 ? 1 : 0;
      // 8-bit rounding only.  A ray lying exactly in a face of the box's
      // surface (measure zero: its whole length grazes the boundary) may
      // come out anywhere between outside and inside: a known limitation.
      const double error = expected != grazing
        ? std::max(0.0, std::max(grazing - got, got - expected))
        : std::abs(got - expected);
      worst = std::max(worst, error);
      bad += error > 1.0 ? 1 : 0;
      if (error > 1.0 && bad <= 12 && std::getenv("TETVOLUME_DEBUG"))
      {
        std::cout << "  pixel " << i << "," << j << ": " << got << " expected " << expected << "\n";
      }
    }
  }
  std::cout << name << ": " << covered << " pixels in the box, " << bad
            << " off by more than 1/255, worst " << worst << "\n";
  return bad == 0 && covered > size * size / 8 ? 0 : 1;
}
}

int TestGPUCellProjectionWatertight(int, char*[])
{
  vtkNew<vtkImageData> box;
  box->SetOrigin(Lo, Lo, Lo);
  box->SetSpacing(0.5, 0.5, 0.5);
  box->SetDimensions(16, 16, 16);
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  s->SetNumberOfTuples(box->GetNumberOfPoints());
  s->FillValue(1.0);
  box->GetPointData()->SetScalars(s);

  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1, 1, 1);
  color->AddRGBPoint(2.0, 1, 1, 1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, Tau);
  opacity->AddPoint(2.0, Tau);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(1.0);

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
