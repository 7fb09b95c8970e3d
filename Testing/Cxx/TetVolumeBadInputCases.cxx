// The bad-input cases both mappers' tests share (TetVolumeTestUtilities.h,
// CheckBadInput): empty grid, points without cells, no scalars, an
// all-degenerate mesh, NaN and Inf scalars, inverted tets, hexahedra, a mesh
// beyond the GPU's buffer limit.
#include "TetVolumeTestUtilities.h"

#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkTetBufferTexture.h"
#include "vtkTetVolumeMapper.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <iostream>
#include <limits>

namespace tetvolume_test
{
int CheckBadInput(
  const std::string& dataDir, const std::function<vtkSmartPointer<vtkTetVolumeMapper>()>& make)
{
  vtkSmartPointer<vtkDataSet> post = LoadDataset(dataDir, "post");
  int failures = 0;
  // Renders data (TF from tfData) into image: no error, and the exact picture.
  auto expectCleanAndCorrect = [&](const char* what, vtkDataSet* data, vtkDataSet* tfData,
                                 vtkImageData* image) {
    const Counter c = RenderFrames(make(), data, tfData, image);
    if (c.Errors)
    {
      std::cerr << "FAILED: " << what << " raised " << c.Errors << " error(s)\n";
      ++failures;
    }
    failures += ExpectCorrect(what, data, tfData, image);
  };
  {
    vtkSmartPointer<vtkTetVolumeMapper> mapper = make();
    vtkNew<vtkUnstructuredGrid> empty;
    failures += ExpectOneError("empty grid", RenderFrames(mapper, empty, post), "no points");
  }
  {
    vtkSmartPointer<vtkTetVolumeMapper> mapper = make();
    vtkNew<vtkUnstructuredGrid> points;
    points->SetPoints(vtkUnstructuredGrid::SafeDownCast(post)->GetPoints());
    failures +=
      ExpectOneError("points without cells", RenderFrames(mapper, points, post), "no cells");
  }
  {
    vtkSmartPointer<vtkTetVolumeMapper> mapper = make();
    vtkSmartPointer<vtkUnstructuredGrid> bare = Copy(post);
    while (bare->GetPointData()->GetNumberOfArrays() > 0)
    {
      bare->GetPointData()->RemoveArray(0);
    }
    failures += ExpectOneError("no scalars", RenderFrames(mapper, bare, post), "no scalars");
  }
  {
    // All tets flat: four coplanar points each.
    vtkNew<vtkPoints> pts;
    for (int i = 0; i < 40; ++i)
    {
      pts->InsertNextPoint(i % 7, i / 7, 0.0);
    }
    vtkNew<vtkUnstructuredGrid> flat;
    flat->SetPoints(pts);
    for (vtkIdType i = 0; i + 8 < 40; ++i)
    {
      const vtkIdType ids[4] = { i, i + 1, i + 7, i + 8 };
      flat->InsertNextCell(VTK_TETRA, 4, ids);
    }
    vtkNew<vtkDoubleArray> s;
    s->SetName("s");
    s->SetNumberOfTuples(40);
    s->FillValue(1.0);
    flat->GetPointData()->SetScalars(s);
    vtkSmartPointer<vtkTetVolumeMapper> mapper = make();
    failures +=
      ExpectOneError("all-degenerate mesh", RenderFrames(mapper, flat, post), "non-zero volume");
  }
  {
    // NaN and Inf scalars in part of the mesh: those tets are transparent.
    vtkSmartPointer<vtkUnstructuredGrid> holes = Copy(post);
    vtkDataArray* s = holes->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < s->GetNumberOfTuples(); i += 7)
    {
      s->SetComponent(i, 0, i % 2 ? std::numeric_limits<double>::quiet_NaN()
                                  : std::numeric_limits<double>::infinity());
    }
    vtkNew<vtkImageData> image;
    expectCleanAndCorrect("NaN and Inf scalars", holes, post, image);
    // ...and the holes really show: the picture is not the intact mesh's.
    vtkSmartPointer<vtkImageData> intact = tetvolume_test::RenderReference(
      post, tetvolume_test::MakeProperty(post), tetvolume_test::OBLIQUE, 96, 96);
    const double psnr = tetvolume_test::CompareImages(image, intact).PSNR;
    std::cout << "NaN holes vs intact mesh: PSNR " << psnr << " dB\n";
    if (psnr > 40.0)
    {
      std::cerr << "FAILED: the NaN and Inf tets were not left out\n";
      ++failures;
    }
  }
  {
    // Inverted tets render as if they were not.
    vtkSmartPointer<vtkUnstructuredGrid> inverted = Copy(post);
    vtkNew<vtkUnstructuredGrid> flipped;
    flipped->SetPoints(inverted->GetPoints());
    flipped->GetPointData()->ShallowCopy(inverted->GetPointData());
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < inverted->GetNumberOfCells(); ++c)
    {
      inverted->GetCellPoints(c, ids);
      const vtkIdType f[4] = { ids->GetId(0), ids->GetId(2), ids->GetId(1), ids->GetId(3) };
      flipped->InsertNextCell(VTK_TETRA, 4, f);
    }
    vtkSmartPointer<vtkTetVolumeMapper> mapper = make();
    vtkNew<vtkImageData> image;
    RenderFrames(mapper, flipped, post, image);
    failures += ExpectCorrect("inverted tets", post, post, image);
  }
  {
    // Mixed linear cells: a hexahedral grid with some tets; split exactly.
    vtkSmartPointer<vtkImageData> block = tetvolume_test::MakeHexahedralBlock();
    vtkNew<vtkImageData> image;
    expectCleanAndCorrect("hexahedra (split into tets)", block, block, image);
  }
  {
    // A mesh too large for the GPU's buffer limit (lowered for the test).
    vtkTetBufferTexture::SetMaximumTexelsOverride(1000);
    vtkSmartPointer<vtkTetVolumeMapper> mapper = make();
    failures += ExpectOneError("mesh beyond the GPU limit", RenderFrames(mapper, post, post),
      "GL_MAX_TEXTURE_BUFFER_SIZE");
    vtkTetBufferTexture::SetMaximumTexelsOverride(0);
  }
  return failures;
}
}
