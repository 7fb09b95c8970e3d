#include "TetVolumeWatertightBox.h"

#include "TetVolumeTestUtilities.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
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

namespace tetvolume_test
{
// With the first camera of the tests, pixel centres sit at (i + 0.5) / 16, so
// columns i = 8k run exactly through vertices.
const double WatertightLo = 0.03125, WatertightHi = 7.53125;

namespace
{
const double Tau = 0.05; // attenuation per unit length

// Chord of the ray through the closed box, or the open one (a ray lying in
// a boundary plane is inside the first and outside the second).
double Chord(const glm::dvec3& o, const glm::dvec3& d, bool open = false)
{
  const double lo = WatertightLo, hi = WatertightHi;
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 3; ++i)
  {
    if (d[i] == 0.0)
    {
      if (open ? (o[i] <= lo || o[i] >= hi) : (o[i] < lo || o[i] > hi))
      {
        return 0.0;
      }
      continue;
    }
    double a = (lo - o[i]) / d[i], b = (hi - o[i]) / d[i];
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b));
  }
  return t1 > t0 ? (t1 - t0) * glm::length(d) : 0.0;
}
}

vtkSmartPointer<vtkImageData> MakeWatertightBox()
{
  auto box = vtkSmartPointer<vtkImageData>::New();
  box->SetOrigin(WatertightLo, WatertightLo, WatertightLo);
  box->SetSpacing(0.5, 0.5, 0.5);
  box->SetDimensions(16, 16, 16);
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  s->SetNumberOfTuples(box->GetNumberOfPoints());
  s->FillValue(1.0);
  box->GetPointData()->SetScalars(s);
  return box;
}

vtkSmartPointer<vtkVolumeProperty> MakeWatertightProperty()
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1, 1, 1);
  color->AddRGBPoint(2.0, 1, 1, 1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, Tau);
  opacity->AddPoint(2.0, Tau);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(1.0);
  return property;
}

int CheckWatertightView(vtkAbstractVolumeMapper* mapper, vtkImageData* box,
  vtkVolumeProperty* property, const char* name, bool parallel, const double position[3],
  const double focal[3], double scale, double nearMin, double depth)
{
  const int size = 128;
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->SetSize(size, size);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0, 0, 0);
  window->AddRenderer(ren);
  mapper->SetInputDataObject(box);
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
  camera->SetClippingRange(std::max(nearMin, dist - depth), dist + depth);
  window->Render();
  vtkSmartPointer<vtkImageData> image = GrabWindow(window);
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
