// Bad input for vtkGPUCellProjectionMapper (the cases both mappers share,
// TetVolumeBadInputCases.cxx, plus mixed cell types and sorts that return
// cell ids: dropped cells, split cells, a sort that leaves tets out): each
// case either renders the correct picture (checked against the exact
// reference) or reports exactly one clear error (or warning) over several
// frames, and never crashes or leaves the GL in an error state.
#include "TetVolumeTestUtilities.h"

#include "vtkCellCenterDepthSort.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkGPUCellProjectionMapper.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkTetMesh.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVisibilitySort.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace
{
using tetvolume_test::Copy;
using tetvolume_test::Counter;
using tetvolume_test::ExpectCorrect;
using tetvolume_test::RenderFrames;
// A broken sort: returns only the first half of the cells, in id order.
class HalfSort : public vtkVisibilitySort
{
public:
  static HalfSort* New();
  vtkTypeMacro(HalfSort, vtkVisibilitySort);
  void InitTraversal() override { this->Done = false; }
  vtkIdTypeArray* GetNextCells() override
  {
    if (this->Done || !this->Input)
    {
      return nullptr;
    }
    this->Done = true;
    this->Cells->SetNumberOfTuples(this->Input->GetNumberOfCells() / 2);
    for (vtkIdType i = 0; i < this->Cells->GetNumberOfTuples(); ++i)
    {
      this->Cells->SetValue(i, i);
    }
    return this->Cells;
  }

protected:
  HalfSort() = default;
  ~HalfSort() override = default;
  bool Done = true;
  vtkNew<vtkIdTypeArray> Cells;
};
vtkStandardNewMacro(HalfSort);

}

int TestGPUCellProjectionBadInput(int argc, char* argv[])
{
  const std::string dir = tetvolume_test::DataDirectory(argc, argv);
  vtkSmartPointer<vtkDataSet> post = tetvolume_test::LoadDataset(dir, "post");
  int failures = 0;

  failures += tetvolume_test::CheckBadInput(
    dir, [] { return vtkSmartPointer<vtkGPUCellProjectionMapper>::New(); });
  {
    // Mixed cells in one grid: hexahedra, wedges, a separate tet, and a
    // triangle and a vertex (ignored).
    vtkNew<vtkPoints> pts;
    vtkNew<vtkDoubleArray> s;
    s->SetName("s");
    const int nx = 7, ny = 6, nz = 5;
    auto id = [&](int i, int j, int k) { return static_cast<vtkIdType>(i + nx * (j + ny * k)); };
    for (int k = 0; k < nz; ++k)
    {
      for (int j = 0; j < ny; ++j)
      {
        for (int i = 0; i < nx; ++i)
        {
          const double p[3] = { 0.3 * i, 0.35 * j, 0.4 * k };
          pts->InsertNextPoint(p);
          s->InsertNextValue(std::sin(2 * p[0]) + p[1] * p[2]);
        }
      }
    }
    vtkNew<vtkUnstructuredGrid> mixed;
    mixed->SetPoints(pts);
    for (int k = 0; k + 1 < nz; ++k)
    {
      for (int j = 0; j + 1 < ny; ++j)
      {
        for (int i = 0; i + 1 < nx; ++i)
        {
          const vtkIdType a = id(i, j, k), b = id(i + 1, j, k), c = id(i + 1, j + 1, k),
                          d = id(i, j + 1, k);
          const vtkIdType e = id(i, j, k + 1), f = id(i + 1, j, k + 1),
                          g = id(i + 1, j + 1, k + 1), h = id(i, j + 1, k + 1);
          if (i < 3)
          {
            const vtkIdType hex[8] = { a, b, c, d, e, f, g, h };
            mixed->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
          }
          else
          {
            const vtkIdType w0[6] = { a, b, c, e, f, g };
            const vtkIdType w1[6] = { a, c, d, e, g, h };
            mixed->InsertNextCell(VTK_WEDGE, 6, w0);
            mixed->InsertNextCell(VTK_WEDGE, 6, w1);
          }
        }
      }
    }
    const double apex[4][3] = { { 2.6, 0, 0 }, { 3.2, 0, 0 }, { 2.6, 0.6, 0 }, { 2.6, 0, 0.6 } };
    vtkIdType tet[4];
    for (int v = 0; v < 4; ++v)
    {
      tet[v] = pts->InsertNextPoint(apex[v]);
      s->InsertNextValue(0.5 * v);
    }
    mixed->InsertNextCell(VTK_TETRA, 4, tet);
    mixed->InsertNextCell(VTK_TRIANGLE, 3, tet);
    mixed->InsertNextCell(VTK_VERTEX, 1, tet);
    mixed->GetPointData()->SetScalars(s);
    vtkNew<vtkGPUCellProjectionMapper> mapper;
    vtkNew<vtkImageData> image;
    const Counter c = RenderFrames(mapper, mixed, mixed, image);
    std::cout << "mixed cells: " << mapper->GetMesh()->GetNumberOfTets() << " tets, "
              << mapper->GetMesh()->GetNumberOfIgnoredCells() << " cells ignored\n";
    if (c.Errors || mapper->GetMesh()->GetNumberOfIgnoredCells() != 2)
    {
      std::cerr << "FAILED: mixed cells raised " << c.Errors << " error(s)\n";
      ++failures;
    }
    failures += ExpectCorrect("mixed cells", mixed, mixed, image);
  }
  {
    // Hexahedra again, ordered by vtkCellCenterDepthSort: its cell ids are
    // cells of the split grid, mapped to tets.
    vtkSmartPointer<vtkImageData> block = tetvolume_test::MakeHexahedralBlock();
    vtkNew<vtkGPUCellProjectionMapper> mapper;
    vtkNew<vtkCellCenterDepthSort> sort;
    mapper->SetVisibilitySort(sort);
    vtkNew<vtkImageData> image;
    const Counter c = RenderFrames(mapper, block, block, image);
    if (c.Errors || mapper->GetLastSkippedCells() != 0 ||
      mapper->GetLastTetsVisited() != mapper->GetMesh()->GetNumberOfTets())
    {
      std::cerr << "FAILED: hexahedra with the cell-centre sort: " << c.Errors << " error(s), "
                << mapper->GetLastSkippedCells() << " cells skipped, "
                << mapper->GetLastTetsVisited() << " tets drawn\n";
      ++failures;
    }
    failures += ExpectCorrect("hexahedra, cell-centre sort", block, block, image);
  }
  {
    // Zero-volume tets among good ones: vtkTetMesh drops them, a cell-id
    // sort still returns them; they are skipped, the picture is right.
    vtkSmartPointer<vtkUnstructuredGrid> withFlat = Copy(post);
    vtkNew<vtkIdList> ids;
    withFlat->GetCellPoints(0, ids);
    const vtkIdType flat[4] = { ids->GetId(0), ids->GetId(1), ids->GetId(0), ids->GetId(2) };
    withFlat->InsertNextCell(VTK_TETRA, 4, flat);
    vtkNew<vtkGPUCellProjectionMapper> mapper;
    vtkNew<vtkCellCenterDepthSort> sort;
    mapper->SetVisibilitySort(sort);
    vtkNew<vtkImageData> image;
    const Counter c = RenderFrames(mapper, withFlat, post, image);
    std::cout << "a zero-volume tet with the cell-centre sort: " << mapper->GetLastSkippedCells()
              << " cell(s) skipped\n";
    if (c.Errors || mapper->GetLastSkippedCells() != 1)
    {
      std::cerr << "FAILED: the dropped cell should be skipped without errors\n";
      ++failures;
    }
    failures += ExpectCorrect("a zero-volume tet, cell-centre sort", post, post, image);
  }
  {
    // A sort that leaves tets out: warned once, the rest still drawn.
    vtkNew<vtkGPUCellProjectionMapper> mapper;
    vtkNew<HalfSort> sort;
    mapper->SetVisibilitySort(sort);
    const Counter c = RenderFrames(mapper, post, post);
    std::cout << "half a sort: " << c.Warnings << " warning(s), " << c.Errors << " error(s), "
              << mapper->GetLastTetsVisited() << " of " << mapper->GetMesh()->GetNumberOfTets()
              << " tets drawn: " << c.Last << "\n";
    if (c.Warnings != 1 || c.Errors != 0 ||
      2 * mapper->GetLastTetsVisited() > mapper->GetMesh()->GetNumberOfTets())
    {
      std::cerr << "FAILED: a sort leaving tets out should be warned about once\n";
      ++failures;
    }
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
