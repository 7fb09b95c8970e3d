// Checks vtkTetVolumeReference against closed forms and brute force: it is
// the yardstick of every GPU accuracy test, so it must be right on its own.

#include "vtkTetVolumeReference.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>

namespace
{
int Failures = 0;
// The mappers' float rays move a ray by float rounding (about 6e-8 of the
// mesh); the oblique cube's colours change by 5e-7 at most there.
constexpr double MATCHED_TOLERANCE = 2e-6;

void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++Failures;
  }
}

void CheckNear(double got, double expected, double tol, const std::string& what)
{
  if (!(std::abs(got - expected) <= tol))
  {
    std::cerr << "FAILED: " << what << ": got " << got << ", expected " << expected
              << " (difference " << got - expected << ", tolerance " << tol << ")\n";
    ++Failures;
  }
}

void CheckRGBA(const double got[4], const double expected[4], double tol, const std::string& what)
{
  static const char* names[4] = { "r", "g", "b", "a" };
  for (int k = 0; k < 4; ++k)
  {
    CheckNear(got[k], expected[k], tol, what + " " + names[k]);
  }
}

vtkSmartPointer<vtkVolumeProperty> MakeProperty(double unit)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetScalarOpacityUnitDistance(unit);
  return property;
}

// Front-to-back slabs of length h, each with the transfer function at its
// midpoint: independent of the class's splitting and quadrature, O(h^2).
void BruteForce(vtkVolumeProperty* property, int convention, double sf, double sb, double length,
  int steps, double rgba[4])
{
  vtkColorTransferFunction* ctf = property->GetRGBTransferFunction(0);
  vtkPiecewiseFunction* otf = property->GetScalarOpacity(0);
  const double unit = property->GetScalarOpacityUnitDistance(0);
  const double h = length / steps;
  double color[3] = { 0.0, 0.0, 0.0 };
  double transmittance = 1.0;
  for (int k = 0; k < steps; ++k)
  {
    const double s = sf + (sb - sf) * ((k + 0.5) / steps);
    double c[3];
    ctf->GetColor(s, c);
    double a = otf->GetValue(s);
    double tau = a / unit;
    if (convention == 1)
    {
      a = std::min(a, 1.0 - 1e-6);
      tau = -std::log(1.0 - a) / unit;
    }
    const double slab = -std::expm1(-tau * h);
    for (int i = 0; i < 3; ++i)
    {
      color[i] += transmittance * c[i] * slab;
    }
    transmittance *= 1.0 - slab;
  }
  rgba[0] = color[0];
  rgba[1] = color[1];
  rgba[2] = color[2];
  rgba[3] = 1.0 - transmittance;
}

// Colour nodes at 0 and 100 only; opacity nodes in between that are not
// colour nodes (what vtkUnstructuredGridPartialPreIntegration drops).
vtkSmartPointer<vtkVolumeProperty> ManyNodeProperty()
{
  auto property = MakeProperty(0.8);
  vtkColorTransferFunction* ctf = property->GetRGBTransferFunction(0);
  ctf->RemoveAllPoints();
  ctf->AddRGBPoint(0.0, 0.1, 0.2, 0.9);
  ctf->AddRGBPoint(100.0, 1.0, 0.5, 0.1);
  vtkPiecewiseFunction* otf = property->GetScalarOpacity(0);
  otf->RemoveAllPoints();
  const double nodes[][2] = { { 0, 0.0 }, { 10, 0.8 }, { 13, 0.05 }, { 25, 0.9 }, { 40, 0.0 },
    { 41, 1.0 }, { 60, 0.3 }, { 77, 0.6 }, { 90, 0.02 }, { 100, 0.4 } };
  for (const auto& n : nodes)
  {
    otf->AddPoint(n[0], n[1]);
  }
  return property;
}

// Composite b behind a.
void Over(const double a[4], const double b[4], double out[4])
{
  for (int k = 0; k < 4; ++k)
  {
    out[k] = a[k] + (1.0 - a[3]) * b[k];
  }
}

void TestSegments()
{
  double rgba[4];
  double expected[4];

  // (a) constant colour and opacity: closed form, and constant scalar alike.
  {
    auto property = MakeProperty(0.7);
    vtkColorTransferFunction* ctf = property->GetRGBTransferFunction(0);
    ctf->RemoveAllPoints();
    ctf->AddRGBPoint(0.0, 0.2, 0.4, 0.6);
    ctf->AddRGBPoint(100.0, 0.2, 0.4, 0.6);
    vtkPiecewiseFunction* otf = property->GetScalarOpacity(0);
    otf->RemoveAllPoints();
    otf->AddPoint(0.0, 0.3);
    otf->AddPoint(100.0, 0.3);
    const double length = 2.5;
    const double opacity = 1.0 - std::exp(-0.3 * length / 0.7);
    expected[0] = 0.2 * opacity;
    expected[1] = 0.4 * opacity;
    expected[2] = 0.6 * opacity;
    expected[3] = opacity;
    vtkTetVolumeReference::IntegrateSegment(property, 0, 10.0, 70.0, length, rgba);
    CheckRGBA(rgba, expected, 1e-12, "(a) constant TF, varying scalar");
    vtkTetVolumeReference::IntegrateSegment(property, 0, 42.0, 42.0, length, rgba);
    CheckRGBA(rgba, expected, 1e-12, "(a) constant TF, constant scalar");
    // Outside the nodes the functions clamp.
    vtkTetVolumeReference::IntegrateSegment(property, 0, -50.0, 250.0, length, rgba);
    CheckRGBA(rgba, expected, 1e-12, "(a) constant TF, scalar beyond the nodes");

    // (b) convention 1: opacity 1 - (1 - a)^(L/u).
    const double opacity1 = 1.0 - std::pow(1.0 - 0.3, length / 0.7);
    expected[0] = 0.2 * opacity1;
    expected[1] = 0.4 * opacity1;
    expected[2] = 0.6 * opacity1;
    expected[3] = opacity1;
    vtkTetVolumeReference::IntegrateSegment(property, 1, 10.0, 70.0, length, rgba);
    CheckRGBA(rgba, expected, 1e-12, "(b) convention 1, constant TF");
    vtkTetVolumeReference::IntegrateSegment(property, 1, 5.0, 5.0, length, rgba);
    CheckRGBA(rgba, expected, 1e-12, "(b) convention 1, constant scalar");

    // Transparent cases.
    const double zero[4] = { 0.0, 0.0, 0.0, 0.0 };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    vtkTetVolumeReference::IntegrateSegment(property, 0, 10.0, 70.0, 0.0, rgba);
    CheckRGBA(rgba, zero, 0.0, "zero-length segment");
    vtkTetVolumeReference::IntegrateSegment(property, 0, nan, 70.0, 1.0, rgba);
    CheckRGBA(rgba, zero, 0.0, "NaN scalar");
    vtkTetVolumeReference::IntegrateSegment(property, 0, 10.0, inf, 1.0, rgba);
    CheckRGBA(rgba, zero, 0.0, "infinite scalar");
    vtkTetVolumeReference::IntegrateSegment(nullptr, 0, 10.0, 20.0, 1.0, rgba);
    CheckRGBA(rgba, zero, 0.0, "no property");
  }

  // Constant colour, piecewise-linear opacity: C = c (1 - T) and the optical
  // depth is the exact area under the opacity.
  {
    auto property = ManyNodeProperty();
    vtkColorTransferFunction* ctf = property->GetRGBTransferFunction(0);
    ctf->RemoveAllPoints();
    ctf->AddRGBPoint(0.0, 0.5, 0.25, 1.0);
    // Area under the opacity from 0 to 100, node by node (trapezoids).
    vtkPiecewiseFunction* otf = property->GetScalarOpacity(0);
    double area = 0.0;
    for (int i = 0; i + 1 < otf->GetSize(); ++i)
    {
      double v[4], w[4];
      otf->GetNodeValue(i, v);
      otf->GetNodeValue(i + 1, w);
      area += 0.5 * (v[1] + w[1]) * (w[0] - v[0]);
    }
    const double length = 1.7;
    const double depth = area / 100.0 * length / 0.8;
    const double opacity = -std::expm1(-depth);
    expected[0] = 0.5 * opacity;
    expected[1] = 0.25 * opacity;
    expected[2] = 1.0 * opacity;
    expected[3] = opacity;
    vtkTetVolumeReference::IntegrateSegment(property, 0, 0.0, 100.0, length, rgba);
    CheckRGBA(rgba, expected, 1e-12, "piecewise-linear opacity, constant colour");
    vtkTetVolumeReference::IntegrateSegment(property, 0, 100.0, 0.0, length, rgba);
    CheckRGBA(rgba, expected, 1e-12, "piecewise-linear opacity, constant colour, backwards");
  }

  // (c) many interior opacity nodes against 1e6-step brute force, both
  // conventions, both directions, and a nearly opaque one.
  {
    auto property = ManyNodeProperty();
    struct Case
    {
      int Convention;
      double Sf, Sb, Length;
    };
    const Case cases[] = { { 0, -5.0, 105.0, 3.0 }, { 0, 95.0, 2.0, 0.6 }, { 1, -5.0, 105.0, 3.0 },
      { 1, 88.0, 11.0, 0.4 }, { 0, 20.0, 61.0, 25.0 }, { 1, 39.0, 45.0, 2.0 } };
    for (const Case& c : cases)
    {
      vtkTetVolumeReference::IntegrateSegment(property, c.Convention, c.Sf, c.Sb, c.Length, rgba);
      BruteForce(property, c.Convention, c.Sf, c.Sb, c.Length, 1000000, expected);
      CheckRGBA(rgba, expected, 1e-6,
        "(c) interior opacity nodes, convention " + std::to_string(c.Convention) + ", " +
          std::to_string(c.Sf) + " -> " + std::to_string(c.Sb));
    }

    // Non-linear interpolation (midpoints, sharpness, HSV) goes through the
    // VTK functions at the quadrature points.
    auto curved = ManyNodeProperty();
    curved->GetRGBTransferFunction(0)->SetColorSpaceToHSV();
    curved->GetRGBTransferFunction(0)->AddRGBPoint(55.0, 0.0, 1.0, 0.2, 0.3, 0.0);
    vtkPiecewiseFunction* otf = curved->GetScalarOpacity(0);
    otf->RemoveAllPoints();
    otf->AddPoint(0.0, 0.1, 0.3, 0.0);
    otf->AddPoint(30.0, 0.9, 0.7, 0.5);
    otf->AddPoint(70.0, 0.2, 0.5, 1.0);
    otf->AddPoint(100.0, 0.6);
    for (int convention = 0; convention < 2; ++convention)
    {
      vtkTetVolumeReference::IntegrateSegment(curved, convention, -3.0, 104.0, 2.0, rgba);
      BruteForce(curved, convention, -3.0, 104.0, 2.0, 1000000, expected);
      CheckRGBA(rgba, expected, 1e-6,
        "(c) midpoints, sharpness and HSV, convention " + std::to_string(convention));
    }
  }

  // (d) additivity: sf -> sm then sm -> sb equals sf -> sb.
  {
    auto property = ManyNodeProperty();
    const double sf = 3.0, sm = 47.3, sb = 93.0, length = 2.0;
    const double first = length * (sm - sf) / (sb - sf);
    for (int convention = 0; convention < 2; ++convention)
    {
      double a[4], b[4], joined[4];
      vtkTetVolumeReference::IntegrateSegment(property, convention, sf, sm, first, a);
      vtkTetVolumeReference::IntegrateSegment(property, convention, sm, sb, length - first, b);
      Over(a, b, joined);
      vtkTetVolumeReference::IntegrateSegment(property, convention, sf, sb, length, rgba);
      CheckRGBA(rgba, joined, 1e-10, "(d) additivity, convention " + std::to_string(convention));
      // Ten pieces, backwards.
      double acc[4] = { 0.0, 0.0, 0.0, 0.0 };
      for (int k = 0; k < 10; ++k)
      {
        const double s0 = sb + (sf - sb) * k / 10.0;
        const double s1 = sb + (sf - sb) * (k + 1) / 10.0;
        double piece[4], next[4];
        vtkTetVolumeReference::IntegrateSegment(property, convention, s0, s1, length / 10.0, piece);
        Over(acc, piece, next);
        std::copy(next, next + 4, acc);
      }
      vtkTetVolumeReference::IntegrateSegment(property, convention, sb, sf, length, rgba);
      CheckRGBA(rgba, acc, 1e-10,
        "(d) additivity in ten, convention " + std::to_string(convention));
    }
  }
}

// A unit cube [0,1]^3 as 6 tets around its main diagonal (their faces lie in
// the planes x = y, y = z, x = z, which pixel rays hit exactly).
vtkSmartPointer<vtkUnstructuredGrid> KuhnCube()
{
  vtkNew<vtkPoints> points;
  for (int k = 0; k < 8; ++k)
  {
    points->InsertNextPoint(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->Allocate(6);
  // Paths 0 -> 7 along x, y, z in each order.
  const int orders[6][3] = { { 1, 2, 4 }, { 1, 4, 2 }, { 2, 1, 4 }, { 2, 4, 1 }, { 4, 1, 2 },
    { 4, 2, 1 } };
  for (const auto& o : orders)
  {
    const vtkIdType ids[4] = { 0, o[0], o[0] + o[1], 7 };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
  }
  return grid;
}

// s = 10 + 20 x + 60 z, linear so that any tet split reproduces it exactly.
double LinearField(double x, double, double z)
{
  return 10.0 + 20.0 * x + 60.0 * z;
}

void AddLinearField(vtkDataSet* data, double dx)
{
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    s->InsertNextValue(LinearField(p[0] + dx, p[1], p[2]));
  }
  data->GetPointData()->SetScalars(s);
}

vtkSmartPointer<vtkCamera> TopCamera(double cx, double cy)
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->ParallelProjectionOn();
  camera->SetPosition(cx, cy, 5.0);
  camera->SetFocalPoint(cx, cy, 0.5);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(1.0);
  camera->SetClippingRange(1.0, 10.0);
  return camera;
}

void GetPixel(vtkImageData* image, int i, int j, double rgba[4])
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  const int* dims = image->GetDimensions();
  a->GetTuple(static_cast<vtkIdType>(j) * dims[0] + i, rgba);
}

// (e) parallel camera straight down z: each pixel in the cube's footprint
// sees a chord of length 1 from z = 1 to z = 0.
void TestParallelCube()
{
  const int n = 32;
  auto property = ManyNodeProperty();
  struct Input
  {
    const char* Name;
    vtkSmartPointer<vtkDataSet> Data;
  };
  vtkNew<vtkImageData> voxel;
  voxel->SetDimensions(3, 3, 3);
  voxel->SetSpacing(0.5, 0.5, 0.5);
  const Input inputs[] = { { "Kuhn cube", KuhnCube() }, { "split image", voxel.Get() } };
  for (const Input& in : inputs)
  {
    AddLinearField(in.Data, 0.0);
    for (int convention = 0; convention < 2; ++convention)
    {
      vtkNew<vtkTetVolumeReference> ref;
      ref->SetInputData(in.Data);
      ref->SetProperty(property);
      ref->SetCamera(TopCamera(0.5, 0.5));
      ref->SetSize(n, n);
      ref->SetOpacityConvention(convention);
      if (!ref->Render())
      {
        Check(false, std::string("(e) Render ") + in.Name);
        continue;
      }
      vtkImageData* image = ref->GetOutput();
      const int* dims = image->GetDimensions();
      Check(dims[0] == n && dims[1] == n && dims[2] == 1, "(e) output dimensions");
      Check(image->GetPointData()->GetScalars()->GetNumberOfComponents() == 4 &&
          vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars()) != nullptr,
        "(e) output is 4-component float");
      double worst = 0.0;
      int covered = 0;
      for (int j = 0; j < n; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          // Parallel scale 1, aspect 1: the view spans [-0.5, 1.5] in x, y.
          const double x = 0.5 + (2.0 * (i + 0.5) / n - 1.0);
          const double y = 0.5 + (2.0 * (j + 0.5) / n - 1.0);
          double expected[4] = { 0.0, 0.0, 0.0, 0.0 };
          if (x > 0.0 && x < 1.0 && y > 0.0 && y < 1.0)
          {
            vtkTetVolumeReference::IntegrateSegment(property, convention,
              LinearField(x, y, 1.0), LinearField(x, y, 0.0), 1.0, expected);
            ++covered;
          }
          double got[4];
          GetPixel(image, i, j, got);
          for (int k = 0; k < 4; ++k)
          {
            worst = std::max(worst, std::abs(got[k] - expected[k]));
          }
        }
      }
      // The output is float: compare to float precision.
      CheckNear(worst, 0.0, 2e-7,
        std::string("(e) worst pixel error, ") + in.Name + ", convention " +
          std::to_string(convention));
      Check(ref->GetLastRenderSegments() >= covered, "(e) segment count");
    }
  }

  // The volume matrix moves the data: shift the cube by 2 in x.
  {
    auto grid = KuhnCube();
    AddLinearField(grid, 2.0); // the field of the shifted cube
    vtkNew<vtkMatrix4x4> shift;
    shift->SetElement(0, 3, 2.0);
    vtkNew<vtkTetVolumeReference> ref;
    ref->SetInputData(grid);
    ref->SetProperty(property);
    ref->SetCamera(TopCamera(2.5, 0.5));
    ref->SetVolumeMatrix(shift);
    ref->SetSize(n, n);
    Check(ref->Render() == 1, "(e) Render with a volume matrix");
    const int i = 21, j = 12;
    const double x = 2.5 + (2.0 * (i + 0.5) / n - 1.0);
    const double y = 0.5 + (2.0 * (j + 0.5) / n - 1.0);
    double expected[4], got[4];
    vtkTetVolumeReference::IntegrateSegment(
      property, 0, LinearField(x, y, 1.0), LinearField(x, y, 0.0), 1.0, expected);
    GetPixel(ref->GetOutput(), i, j, got);
    CheckRGBA(got, expected, 2e-7, "(e) volume matrix");
  }

  // Cell scalars, and a 3-component array rendered as its magnitude.
  {
    auto grid = KuhnCube();
    vtkNew<vtkDoubleArray> cellScalars;
    cellScalars->SetName("c");
    vtkNew<vtkDoubleArray> vectors;
    vectors->SetName("v");
    vectors->SetNumberOfComponents(3);
    for (int k = 0; k < 6; ++k)
    {
      cellScalars->InsertNextValue(57.0);
    }
    for (int k = 0; k < 8; ++k)
    {
      vectors->InsertNextTuple3(30.0, 40.0, 0.0);
    }
    grid->GetCellData()->AddArray(cellScalars);
    grid->GetPointData()->AddArray(vectors);
    struct Mode
    {
      const char* Array;
      int ScalarMode;
      int Component;
      double Value;
    };
    const Mode modes[] = { { "c", VTK_SCALAR_MODE_USE_CELL_FIELD_DATA, -1, 57.0 },
      { "c", VTK_SCALAR_MODE_DEFAULT, -1, 57.0 },
      { "v", VTK_SCALAR_MODE_USE_POINT_FIELD_DATA, -1, 50.0 },
      { "v", VTK_SCALAR_MODE_USE_POINT_FIELD_DATA, 1, 40.0 } };
    for (const Mode& m : modes)
    {
      vtkNew<vtkTetVolumeReference> ref;
      ref->SetInputData(grid);
      ref->SetScalarArrayName(m.Array);
      ref->SetScalarMode(m.ScalarMode);
      ref->SetVectorComponent(m.Component);
      ref->SetProperty(property);
      ref->SetCamera(TopCamera(0.5, 0.5));
      ref->SetSize(n, n);
      Check(ref->Render() == 1, std::string("Render array ") + m.Array);
      double expected[4], got[4];
      vtkTetVolumeReference::IntegrateSegment(property, 0, m.Value, m.Value, 1.0, expected);
      GetPixel(ref->GetOutput(), 9, 20, got);
      CheckRGBA(got, expected, 2e-7, std::string("array ") + m.Array);
    }
  }
}

// A perspective camera at an oblique angle onto a split image grid with a
// linear field: every pixel equals one segment over the exact chord through
// the cube, so the tets' segments tile each ray with no gap or overlap.
void TestObliqueCube()
{
  auto property = ManyNodeProperty();
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(5, 5, 5);
  grid->SetSpacing(0.25, 0.25, 0.25);
  AddLinearField(grid, 0.0);

  const int w = 48, h = 40;
  const double eye[3] = { 2.2, 1.7, 2.9 };
  const double focal[3] = { 0.5, 0.45, 0.55 };
  const double angle = 40.0;
  vtkNew<vtkCamera> camera;
  camera->SetPosition(eye);
  camera->SetFocalPoint(focal);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(angle);
  camera->SetClippingRange(0.5, 20.0);
  double forward[3], up[3], right[3];
  camera->GetDirectionOfProjection(forward);
  camera->GetViewUp(up);
  camera->OrthogonalizeViewUp();
  camera->GetViewUp(up);
  vtkMath::Cross(forward, up, right);

  for (int convention = 0; convention < 2; ++convention)
  {
    vtkNew<vtkTetVolumeReference> ref;
    ref->SetInputData(grid);
    ref->SetProperty(property);
    ref->SetCamera(camera);
    ref->SetSize(w, h);
    ref->SetOpacityConvention(convention);
    Check(ref->Render() == 1, "oblique Render");
    const double tanHalf = std::tan(vtkMath::RadiansFromDegrees(angle / 2.0));
    double worst = 0.0;
    int covered = 0;
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const double px = (2.0 * (i + 0.5) / w - 1.0) * tanHalf * w / h;
        const double py = (2.0 * (j + 0.5) / h - 1.0) * tanHalf;
        double d[3];
        for (int k = 0; k < 3; ++k)
        {
          d[k] = forward[k] + px * right[k] + py * up[k];
        }
        // Slab intersection with [0, 1]^3.
        double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 3; ++k)
        {
          const double a = (0.0 - eye[k]) / d[k];
          const double b = (1.0 - eye[k]) / d[k];
          t0 = std::max(t0, std::min(a, b));
          t1 = std::min(t1, std::max(a, b));
        }
        double expected[4] = { 0.0, 0.0, 0.0, 0.0 };
        if (t0 < t1)
        {
          const double pIn[3] = { eye[0] + t0 * d[0], eye[1] + t0 * d[1], eye[2] + t0 * d[2] };
          const double pOut[3] = { eye[0] + t1 * d[0], eye[1] + t1 * d[1], eye[2] + t1 * d[2] };
          const double length = (t1 - t0) * vtkMath::Norm(d);
          vtkTetVolumeReference::IntegrateSegment(property, convention,
            LinearField(pIn[0], pIn[1], pIn[2]), LinearField(pOut[0], pOut[1], pOut[2]), length,
            expected);
          ++covered;
        }
        double got[4];
        GetPixel(ref->GetOutput(), i, j, got);
        for (int k = 0; k < 4; ++k)
        {
          worst = std::max(worst, std::abs(got[k] - expected[k]));
        }
      }
    }
    Check(covered > w * h / 4, "oblique view covers the image");
    CheckNear(worst, 0.0, 2e-7,
      "oblique perspective worst pixel error, convention " + std::to_string(convention));
  }
}

// (f) a perspective camera at the centre of a cube [-1,1]^3 of tets: the near
// plane cuts the mesh, every pixel sees the chord from the near plane to the
// cube's wall.
void TestCameraInside()
{
  auto property = MakeProperty(1.0);
  vtkColorTransferFunction* ctf = property->GetRGBTransferFunction(0);
  ctf->RemoveAllPoints();
  ctf->AddRGBPoint(0.0, 0.9, 0.6, 0.3);
  vtkPiecewiseFunction* otf = property->GetScalarOpacity(0);
  otf->RemoveAllPoints();
  otf->AddPoint(0.0, 0.5);

  vtkNew<vtkImageData> cube;
  cube->SetDimensions(5, 5, 5);
  cube->SetOrigin(-1.0, -1.0, -1.0);
  cube->SetSpacing(0.5, 0.5, 0.5);
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  s->SetNumberOfTuples(cube->GetNumberOfPoints());
  s->Fill(1.0);
  cube->GetPointData()->SetScalars(s);

  const int w = 33, h = 25;
  const double angle = 60.0, nearDistance = 0.01;
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.0, 0.0, 0.0);
  camera->SetFocalPoint(0.0, 0.0, -1.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(angle);
  camera->SetClippingRange(nearDistance, 10.0);

  vtkNew<vtkTetVolumeReference> ref;
  ref->SetInputData(cube);
  ref->SetProperty(property);
  ref->SetCamera(camera);
  ref->SetSize(w, h);
  Check(ref->Render() == 1, "(f) Render with the camera inside");
  const double tanHalf = std::tan(vtkMath::RadiansFromDegrees(angle / 2.0));
  const double aspect = w / static_cast<double>(h);
  double worst = 0.0;
  int empty = 0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      double got[4];
      GetPixel(ref->GetOutput(), i, j, got);
      empty += got[3] > 0.0 ? 0 : 1;
      // Ray direction with z = -1; near point at t = near, wall at the
      // smallest 1 / |d_k|.
      const double d[3] = { (2.0 * (i + 0.5) / w - 1.0) * tanHalf * aspect,
        (2.0 * (j + 0.5) / h - 1.0) * tanHalf, -1.0 };
      double wall = 1.0;
      for (double dk : d)
      {
        wall = std::min(wall, 1.0 / std::abs(dk));
      }
      const double length =
        (wall - nearDistance) * std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const double opacity = -std::expm1(-0.5 * length);
      const double expected[4] = { 0.9 * opacity, 0.6 * opacity, 0.3 * opacity, opacity };
      for (int k = 0; k < 4; ++k)
      {
        worst = std::max(worst, std::abs(got[k] - expected[k]));
      }
    }
  }
  Check(empty == 0, "(f) " + std::to_string(empty) + " empty pixels with the camera inside");
  CheckNear(worst, 0.0, 2e-7, "(f) worst pixel error with the camera inside");
}

// (h) maximum intensity: the largest scalar on the ray is at z = 1.
void TestMIP()
{
  const int n = 32;
  auto property = ManyNodeProperty();
  auto grid = KuhnCube();
  AddLinearField(grid, 0.0);
  vtkNew<vtkTetVolumeReference> ref;
  ref->SetInputData(grid);
  ref->SetProperty(property);
  ref->SetCamera(TopCamera(0.5, 0.5));
  ref->SetSize(n, n);
  ref->SetBlendMode(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
  Check(ref->Render() == 1, "(h) Render MIP");
  double worst = 0.0;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double x = 0.5 + (2.0 * (i + 0.5) / n - 1.0);
      const double y = 0.5 + (2.0 * (j + 0.5) / n - 1.0);
      double expected[4] = { 0.0, 0.0, 0.0, 0.0 };
      if (x > 0.0 && x < 1.0 && y > 0.0 && y < 1.0)
      {
        const double smax = LinearField(x, y, 1.0);
        double c[3];
        property->GetRGBTransferFunction(0)->GetColor(smax, c);
        const double a = property->GetScalarOpacity(0)->GetValue(smax);
        expected[0] = c[0] * a;
        expected[1] = c[1] * a;
        expected[2] = c[2] * a;
        expected[3] = a;
      }
      double got[4];
      GetPixel(ref->GetOutput(), i, j, got);
      for (int k = 0; k < 4; ++k)
      {
        worst = std::max(worst, std::abs(got[k] - expected[k]));
      }
    }
  }
  CheckNear(worst, 0.0, 2e-7, "(h) worst MIP pixel error");
}

void CountError(vtkObject*, unsigned long, void* clientData, void*)
{
  ++*static_cast<int*>(clientData);
}

// (g) bad input returns 0, reports an error and leaves an empty output.
void TestBadInput()
{
  auto property = ManyNodeProperty();
  int errors = 0;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(CountError);
  observer->SetClientData(&errors);

  auto expectFailure = [&](vtkDataSet* input, vtkCamera* camera, const std::string& what) {
    vtkNew<vtkTetVolumeReference> ref;
    ref->AddObserver(vtkCommand::ErrorEvent, observer);
    ref->SetInputData(input);
    ref->SetProperty(property);
    ref->SetCamera(camera);
    ref->SetSize(8, 8);
    errors = 0;
    Check(ref->Render() == 0, "(g) Render fails with " + what);
    Check(errors > 0, "(g) an error is reported for " + what);
    Check(ref->GetOutput()->GetNumberOfPoints() == 0, "(g) empty output for " + what);
  };
  auto camera = TopCamera(0.5, 0.5);
  expectFailure(nullptr, camera, "no input");
  auto noScalars = KuhnCube();
  expectFailure(noScalars, camera, "no scalars");
  vtkNew<vtkUnstructuredGrid> noPoints;
  expectFailure(noPoints, camera, "no points");
  auto noCamera = KuhnCube();
  AddLinearField(noCamera, 0.0);
  expectFailure(noCamera, nullptr, "no camera");

  vtkNew<vtkPolyData> triangles;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.0, 0.0, 0.0);
  points->InsertNextPoint(1.0, 0.0, 0.0);
  points->InsertNextPoint(0.0, 1.0, 0.0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType tri[3] = { 0, 1, 2 };
  polys->InsertNextCell(3, tri);
  triangles->SetPoints(points);
  triangles->SetPolys(polys);
  AddLinearField(triangles, 0.0);
  expectFailure(triangles, camera, "no tetrahedra");
}

void TestComposite()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(2, 1, 1);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetNumberOfComponents(4);
  rgba->InsertNextTuple4(0.2, 0.1, 0.0, 0.5);
  rgba->InsertNextTuple4(0.0, 0.0, 0.0, 0.0);
  image->GetPointData()->SetScalars(rgba);
  const double background[3] = { 0.4, 0.2, 0.8 };
  vtkNew<vtkImageData> rgb;
  vtkTetVolumeReference::CompositeOverBackground(image, background, rgb);
  auto* out = vtkUnsignedCharArray::SafeDownCast(rgb->GetPointData()->GetScalars());
  Check(out && out->GetNumberOfComponents() == 3 && out->GetNumberOfTuples() == 2,
    "CompositeOverBackground output type");
  if (out)
  {
    // 0.2 + 0.5 * 0.4 = 0.4 -> 102; 0.1 + 0.5 * 0.2 = 0.2 -> 51; 0.5 * 0.8 -> 102.
    Check(out->GetValue(0) == 102 && out->GetValue(1) == 51 && out->GetValue(2) == 102,
      "CompositeOverBackground partly covered pixel");
    Check(out->GetValue(3) == 102 && out->GetValue(4) == 51 && out->GetValue(5) == 204,
      "CompositeOverBackground empty pixel shows the background");
  }
}

// (i) MatchMapperRounding: the mappers' float rays among float-rounded
// vertices stay within float rounding of the exact picture, and a ray lying
// exactly in a plane of faces goes to the side the walk's tie-break picks
// (its origin moved along rayE1 = n x (1, 0, 0) for a ray direction n), where
// the exact rays' tie-break picks the other.
void TestMatchMapperRounding()
{
  // The oblique cube of TestObliqueCube, exact rays against the mappers'.
  {
    auto property = ManyNodeProperty();
    vtkNew<vtkImageData> grid;
    grid->SetDimensions(5, 5, 5);
    grid->SetSpacing(0.25, 0.25, 0.25);
    AddLinearField(grid, 0.0);
    vtkNew<vtkCamera> camera;
    camera->SetPosition(2.2, 1.7, 2.9);
    camera->SetFocalPoint(0.5, 0.45, 0.55);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetViewAngle(40.0);
    camera->SetClippingRange(0.5, 20.0);
    vtkNew<vtkTetVolumeReference> exact;
    vtkNew<vtkTetVolumeReference> matched;
    for (vtkTetVolumeReference* ref : { exact.Get(), matched.Get() })
    {
      ref->SetInputData(grid);
      ref->SetProperty(property);
      ref->SetCamera(camera);
      ref->SetSize(48, 40);
    }
    matched->MatchMapperRoundingOn();
    Check(exact->Render() == 1 && matched->Render() == 1, "(i) oblique Render");
    vtkDataArray* a = exact->GetOutput()->GetPointData()->GetScalars();
    vtkDataArray* b = matched->GetOutput()->GetPointData()->GetScalars();
    double worst = 0.0;
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      worst = std::max(worst, std::abs(a->GetVariantValue(i).ToDouble() -
                                b->GetVariantValue(i).ToDouble()));
    }
    std::cout << "(i) mappers' rays against exact ones: worst " << worst << "\n";
    CheckNear(worst, 0.0, MATCHED_TOLERANCE, "(i) the mappers' rays against the exact ones");
  }

  // Cell scalars 0 below y = 0.5 and 1 above, maximum intensity, seen
  // straight down z (parallel; every matrix entry dyadic, so the middle
  // pixel row's rays lie exactly in y = 0.5, in both frames).
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(5, 5, 5);
  grid->SetSpacing(0.25, 0.25, 0.25);
  vtkNew<vtkDoubleArray> c;
  c->SetName("c");
  for (vtkIdType id = 0; id < grid->GetNumberOfCells(); ++id)
  {
    c->InsertNextValue((id / 4) % 4 >= 2 ? 1.0 : 0.0); // voxel row j = (id / 4) % 4
  }
  grid->GetCellData()->SetScalars(c);
  auto property = MakeProperty(1.0);
  property->GetRGBTransferFunction(0)->AddRGBPoint(0.0, 0.0, 0.0, 1.0);
  property->GetRGBTransferFunction(0)->AddRGBPoint(1.0, 1.0, 0.0, 0.0);
  property->GetScalarOpacity(0)->AddPoint(0.0, 0.5);
  property->GetScalarOpacity(0)->AddPoint(1.0, 0.5);
  vtkNew<vtkCamera> camera;
  camera->ParallelProjectionOn();
  camera->SetPosition(0.5, 0.5, 4.0);
  camera->SetFocalPoint(0.5, 0.5, 0.5);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(0.75);
  camera->SetClippingRange(2.0, 6.0);
  const int n = 33; // odd: row 16's rays are at y = 0.5
  for (bool match : { false, true })
  {
    vtkNew<vtkTetVolumeReference> ref;
    ref->SetInputData(grid);
    ref->SetScalarMode(VTK_SCALAR_MODE_USE_CELL_DATA);
    ref->SetBlendMode(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
    ref->SetProperty(property);
    ref->SetCamera(camera);
    ref->SetSize(n, n);
    ref->SetMatchMapperRounding(match);
    Check(ref->Render() == 1, "(i) Render the tie");
    // Rays along -z: rayE1 = (0, -1, 0), below the plane; the exact rays'
    // tie-break moves them along +y.
    const int side = match ? 15 : 17;
    int same = 0, other = 0;
    for (int i = 10; i <= 22; ++i)
    {
      double row[4], below[4], above[4];
      GetPixel(ref->GetOutput(), i, 16, row);
      GetPixel(ref->GetOutput(), i, 15, below);
      GetPixel(ref->GetOutput(), i, 17, above);
      const double* expected = side == 15 ? below : above;
      const double* unexpected = side == 15 ? above : below;
      same += std::equal(row, row + 4, expected);
      other += std::equal(row, row + 4, unexpected);
    }
    const std::string what = match ? "(i) mappers' rays" : "(i) exact rays";
    Check(same == 13 && other == 0, what + ": the tie row takes row " + std::to_string(side) +
        "'s cells (" + std::to_string(same) + " of 13 pixels)");
  }
}
} // anonymous namespace

int TestTetVolumeReference(int, char*[])
{
  TestSegments();
  TestParallelCube();
  TestObliqueCube();
  TestCameraInside();
  TestMIP();
  TestBadInput();
  TestComposite();
  TestMatchMapperRounding();
  if (Failures > 0)
  {
    std::cerr << Failures << " check(s) failed.\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
