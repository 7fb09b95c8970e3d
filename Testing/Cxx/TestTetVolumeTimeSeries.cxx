// A time series: the same mesh with new point scalars at each step.  Each
// step's picture is exactly a fresh mapper's of that step, and the mesh is
// built once, its topology uploaded once: for both mappers, on a tets-only
// grid (SPX) and on one the mapper splits (a block of hexahedra), with new
// values written into the array and with a new array.
#include "TetVolumeTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkGPUCellProjectionMapper.h"
#include "vtkGPUTetraRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTetMesh.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdlib>
#include <functional>
#include <iostream>

namespace
{
const int Size = 160;

vtkSmartPointer<vtkDataSet> DeepCopy(vtkDataSet* data)
{
  vtkSmartPointer<vtkDataSet> copy = vtkSmartPointer<vtkDataSet>::Take(data->NewInstance());
  copy->DeepCopy(data);
  return copy;
}

// Step k's values from the first step's: scaled towards the low end of the
// range, so that other opacity peaks light up.
void SetStep(vtkDataSet* data, vtkDataArray* base, int k)
{
  const double f = 1.0 - 0.18 * k;
  vtkDataArray* scalars = data->GetPointData()->GetScalars();
  if (k % 2 == 0)
  {
    // A new array in the point data.
    vtkNew<vtkDoubleArray> fresh;
    fresh->SetName(base->GetName());
    fresh->SetNumberOfTuples(base->GetNumberOfTuples());
    for (vtkIdType i = 0; i < base->GetNumberOfTuples(); ++i)
    {
      fresh->SetValue(i, f * base->GetComponent(i, 0));
    }
    data->GetPointData()->SetScalars(fresh);
    return;
  }
  // New values in the same array.
  for (vtkIdType i = 0; i < base->GetNumberOfTuples(); ++i)
  {
    scalars->SetComponent(i, 0, f * base->GetComponent(i, 0));
  }
  scalars->Modified();
}

int RunSeries(const char* what, vtkDataSet* original,
  const std::function<vtkSmartPointer<vtkTetVolumeMapper>()>& make)
{
  int failures = 0;
  vtkSmartPointer<vtkDataSet> data = DeepCopy(original);
  vtkSmartPointer<vtkDataArray> base =
    vtkSmartPointer<vtkDataArray>::Take(data->GetPointData()->GetScalars()->NewInstance());
  base->DeepCopy(data->GetPointData()->GetScalars());
  vtkSmartPointer<vtkVolumeProperty> property = tetvolume_test::MakeProperty(data);

  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->SetSize(Size, Size);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  window->AddRenderer(renderer);
  vtkSmartPointer<vtkTetVolumeMapper> mapper = make();
  mapper->SetInputData(data);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);
  tetvolume_test::SetCamera(renderer->GetActiveCamera(), data, tetvolume_test::OBLIQUE);
  window->Render();
  vtkSmartPointer<vtkImageData> previous = tetvolume_test::GrabWindow(window);

  for (int k = 1; k <= 3; ++k)
  {
    SetStep(data, base, k);
    window->Render();
    const vtkIdType uploaded = mapper->GetLastBytesUploaded();
    vtkSmartPointer<vtkImageData> step = tetvolume_test::GrabWindow(window);
    vtkSmartPointer<vtkTetVolumeMapper> fresh = make();
    vtkSmartPointer<vtkImageData> expected = tetvolume_test::RenderWithMapper(
      fresh, DeepCopy(data), property, tetvolume_test::OBLIQUE, Size, Size);
    const double error = tetvolume_test::CompareImages(step, expected).MaxError;
    const double change = tetvolume_test::CompareImages(step, previous).MaxError;
    const vtkIdType scalarBytes = 4 * data->GetNumberOfPoints();
    // The cell projection leaves out tets the transfer function makes
    // transparent, so new scalars can change its drawn order too (4 bytes a
    // drawn tet, uploaded only when the set changed).
    auto* projection = vtkGPUCellProjectionMapper::SafeDownCast(mapper);
    const vtkIdType orderBytes = projection ? 4 * projection->GetLastTetsDrawn() : 0;
    std::cout << what << ", step " << k << (k % 2 ? " (same array)" : " (new array)") << ": "
              << error << "/255 from a fresh mapper's picture, " << change
              << "/255 from the last step's, " << uploaded << " bytes uploaded, "
              << mapper->GetMesh()->GetNumberOfBuilds() << " mesh build(s)\n";
    if (error != 0 || !(change > 8))
    {
      std::cerr << "FAILED: " << what << ", step " << k << ": not the step's exact picture\n";
      ++failures;
    }
    if (uploaded != scalarBytes && uploaded != scalarBytes + orderBytes)
    {
      std::cerr << "FAILED: " << what << ", step " << k << ": uploaded " << uploaded
                << " bytes, expected " << scalarBytes << " (the scalars alone) or "
                << scalarBytes + orderBytes << " (and the drawn order)\n";
      ++failures;
    }
    previous = step;
  }
  if (mapper->GetMesh()->GetNumberOfBuilds() != 1)
  {
    std::cerr << "FAILED: " << what << ": the mesh was built "
              << mapper->GetMesh()->GetNumberOfBuilds() << " times for one geometry\n";
    ++failures;
  }
  // A new geometry still rebuilds it.
  vtkImageData* block = vtkImageData::SafeDownCast(data);
  if (block)
  {
    block->SetSpacing(0.31, 0.35, 0.4);
    window->Render();
    if (mapper->GetMesh()->GetNumberOfBuilds() != 2)
    {
      std::cerr << "FAILED: " << what << ": new spacing did not rebuild the mesh\n";
      ++failures;
    }
  }
  return failures;
}
}

int TestTetVolumeTimeSeries(int argc, char* argv[])
{
  const std::string dir = tetvolume_test::DataDirectory(argc, argv);
  vtkSmartPointer<vtkDataSet> spx = tetvolume_test::LoadDataset(dir, "spx");
  vtkSmartPointer<vtkImageData> block = tetvolume_test::MakeHexahedralBlock();
  const std::function<vtkSmartPointer<vtkTetVolumeMapper>()> rayCast = [] {
    return vtkSmartPointer<vtkGPUTetraRayCastMapper>::New();
  };
  const std::function<vtkSmartPointer<vtkTetVolumeMapper>()> projection = [] {
    return vtkSmartPointer<vtkGPUCellProjectionMapper>::New();
  };
  int failures = 0;
  failures += RunSeries("ray caster, SPX", spx, rayCast);
  failures += RunSeries("ray caster, hexahedra", block, rayCast);
  failures += RunSeries("cell projection, SPX", spx, projection);
  failures += RunSeries("cell projection, hexahedra", block, projection);
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
