// The pre-integrated transfer function (Psi table + node splitting, as the
// shaders evaluate it) against the exact double-precision segment integral
// of vtkTetVolumeReference, on thousands of random segments over real
// transfer functions with many interior opacity nodes, both conventions.
#include "TetVolumeTestUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataSet.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkTetPreIntegrationTable.h"
#include "vtkTetSegmentIntegral.h"
#include "vtkTetTransferFunction.h"
#include "vtkTetVolumeReference.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

namespace
{
// A transfer function with many random nodes, colour and opacity apart.
vtkSmartPointer<vtkVolumeProperty> RandomProperty(vtkMinimalStandardRandomSequence* rng)
{
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  for (int i = 0; i < 12; ++i)
  {
    color->AddRGBPoint(rng->GetNextRangeValue(0, 10), rng->GetNextRangeValue(0, 1),
      rng->GetNextRangeValue(0, 1), rng->GetNextRangeValue(0, 1));
  }
  for (int i = 0; i < 40; ++i)
  {
    opacity->AddPoint(rng->GetNextRangeValue(0, 10), std::pow(rng->GetNextRangeValue(0, 1), 2));
  }
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(rng->GetNextRangeValue(0.2, 3.0));
  return property;
}

int CheckProperty(vtkVolumeProperty* property, int convention, double smin, double smax,
  double typicalLength, vtkMinimalStandardRandomSequence* rng, const char* name,
  int segments = 4000)
{
  vtkNew<vtkTetTransferFunction> tf;
  if (!tf->Update(property, convention))
  {
    std::cerr << name << ": " << tf->GetLastError() << "\n";
    return 1;
  }
  double worstColor = 0.0, worstOpacity = 0.0;
  for (int i = 0; i < segments; ++i)
  {
    // Scalars beyond the range too (clamped), lengths from tiny to thick.
    const double sf = rng->GetNextRangeValue(smin - 0.1 * (smax - smin), smax + 0.1 * (smax - smin));
    double sb = rng->GetNextRangeValue(smin - 0.1 * (smax - smin), smax + 0.1 * (smax - smin));
    if (i % 10 == 0)
    {
      sb = sf; // constant segments (cell scalars)
    }
    const double length = typicalLength * std::pow(10.0, rng->GetNextRangeValue(-3, 1.3));
    double exact[4], table[4];
    vtkTetVolumeReference::IntegrateSegment(property, convention, sf, sb, length, exact);
    vtkTetSegmentIntegral::Integrate(tf, sf, sb, length, table);
    for (int c = 0; c < 3; ++c)
    {
      worstColor = std::max(worstColor, std::abs(exact[c] - table[c]));
    }
    worstOpacity = std::max(worstOpacity, std::abs(exact[3] - table[3]));
  }
  std::cout << name << " convention " << convention << ": " << tf->GetNumberOfNodes()
            << " nodes, worst colour error " << worstColor * 255 << "/255, opacity "
            << worstOpacity * 255 << "/255\n";
  if (worstColor > 1.0 / 255 || worstOpacity > 1.0 / 255)
  {
    std::cerr << "FAILED: " << name << " exceeds 1/255\n";
    return 1;
  }
  return 0;
}
}

int TestTetPreIntegration(int argc, char* argv[])
{
  int failures = 0;
  // The table itself: bilinear lookup against quadrature.
  vtkNew<vtkMinimalStandardRandomSequence> rng;
  rng->SetSeed(1234);
  double worstPsi = 0.0;
  for (int i = 0; i < 20000; ++i)
  {
    const double df = std::pow(10.0, rng->GetNextRangeValue(-4, std::log10(64.0)));
    const double db = std::pow(10.0, rng->GetNextRangeValue(-4, std::log10(64.0)));
    worstPsi = std::max(worstPsi,
      std::abs(vtkTetPreIntegrationTable::LookupPsi(df, db) - vtkTetPreIntegrationTable::Psi(df, db)));
  }
  std::cout << "worst Psi table error " << worstPsi << "\n";
  // Colour error from the table is at most |cb - cf| times this: 1e-4 is
  // 40 times below the 1/255 the segments must meet.
  if (worstPsi > 1e-4)
  {
    std::cerr << "FAILED: Psi table error " << worstPsi << "\n";
    ++failures;
  }
  // Closed forms: constant colour c and attenuation tau over length l.
  {
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(0, 0.2, 0.4, 0.8);
    color->AddRGBPoint(1, 0.2, 0.4, 0.8);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(0, 0.5);
    opacity->AddPoint(1, 0.5);
    vtkNew<vtkVolumeProperty> property;
    property->SetColor(color);
    property->SetScalarOpacity(opacity);
    property->SetScalarOpacityUnitDistance(2.0);
    vtkNew<vtkTetTransferFunction> tf;
    tf->Update(property, vtkTetTransferFunction::UNSTRUCTURED_GRID);
    double rgba[4];
    vtkTetSegmentIntegral::Integrate(tf, 0.1, 0.9, 3.0, rgba);
    const double a = 1.0 - std::exp(-0.25 * 3.0);
    if (std::abs(rgba[3] - a) > 1e-6 || std::abs(rgba[2] - 0.8 * a) > 1e-5)
    {
      std::cerr << "FAILED: constant TF: " << rgba[3] << " vs " << a << "\n";
      ++failures;
    }
    tf->Update(property, vtkTetTransferFunction::GPU_RAY_CAST);
    vtkTetSegmentIntegral::Integrate(tf, 0.1, 0.9, 3.0, rgba);
    const double b = 1.0 - std::pow(1.0 - 0.5, 3.0 / 2.0);
    if (std::abs(rgba[3] - b) > 1e-6)
    {
      std::cerr << "FAILED: GPU ray cast convention: " << rgba[3] << " vs " << b << "\n";
      ++failures;
    }
  }

  // The project's real transfer functions on real data ranges.
  const std::string dir = tetvolume_test::DataDirectory(argc, argv);
  for (const char* name : { "lox", "bluntfin", "spx" })
  {
    vtkSmartPointer<vtkDataSet> data = tetvolume_test::LoadDataset(dir, name);
    vtkSmartPointer<vtkVolumeProperty> property = tetvolume_test::MakeProperty(data);
    double range[2];
    property->GetScalarOpacity()->GetRange(range);
    for (int convention = 0; convention < 2; ++convention)
    {
      failures += CheckProperty(property, convention, range[0], range[1],
        property->GetScalarOpacityUnitDistance(), rng, name);
    }
  }
  for (int k = 0; k < 4; ++k)
  {
    vtkSmartPointer<vtkVolumeProperty> property = RandomProperty(rng);
    for (int convention = 0; convention < 2; ++convention)
    {
      failures += CheckProperty(property, convention, 0, 10,
        property->GetScalarOpacityUnitDistance(), rng, "random");
    }
  }
  // A colour map of 256 nodes in Lab space, as ParaView's matplotlib
  // presets (Viridis and its kin) are: it used to need 32 x 255 nodes and
  // was refused as too many.
  {
    vtkNew<vtkColorTransferFunction> color;
    color->SetColorSpaceToLab();
    for (int i = 0; i < 256; ++i)
    {
      const double t = i / 255.0;
      color->AddRGBPoint(10.0 * t, 0.27 + 0.7 * t * t, 0.9 * std::sin(3.0 * t) * 0.8 + 0.05,
        0.33 + 0.3 * std::cos(5.0 * t) * (1.0 - t));
    }
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(10.0, 0.8);
    vtkNew<vtkVolumeProperty> property;
    property->SetColor(color);
    property->SetScalarOpacity(opacity);
    property->SetScalarOpacityUnitDistance(1.0);
    for (int convention = 0; convention < 2; ++convention)
    {
      // Fewer segments: each crosses thousands of nodes.
      failures += CheckProperty(property, convention, 0, 10, 1.0, rng, "256 Lab nodes", 400);
    }
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
