// Regression image of vtkGPUCellProjectionMapper's modes, one viewport each
// (the layout of TestGPUTetraRayCastMapper): convex LOX post, non-convex
// SPX, a TetGen torus (a mesh with a hole), the camera inside Blunt Fin,
// opaque geometry cutting LOX post, maximum intensity on SPX, cell scalars
// on post.vtk, and a parallel projection.  Compared with vtkTesting's
// vtkRegressionTestImageThreshold.  Also checks what moving the camera and
// changing the data upload.
#include "TetVolumeTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkGPUCellProjectionMapper.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPointDataToCellData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkTetMesh.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeCollection.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <vector>

int TestGPUCellProjectionMapper(int argc, char* argv[])
{
  const std::string dir = tetvolume_test::DataDirectory(argc, argv);
  tetvolume_test::Gallery g = tetvolume_test::RenderGallery(
    dir, [] { return vtkSmartPointer<vtkGPUCellProjectionMapper>::New(); });
  vtkRenderWindow* window = g.Window;
  vtkDataSet* lox = g.Lox;
  struct
  {
    vtkRenderer* Renderer;
    vtkGPUCellProjectionMapper* Mapper;
  } convex{ g.Renderers[0], vtkGPUCellProjectionMapper::SafeDownCast(g.Mappers[0]) },
    inside{ g.Renderers[3], vtkGPUCellProjectionMapper::SafeDownCast(g.Mappers[3]) },
    cells{ g.Renderers[6], vtkGPUCellProjectionMapper::SafeDownCast(g.Mappers[6]) };
  int failures = 0;

  // The camera-inside view really starts inside the mesh.
  {
    double eye[3];
    inside.Renderer->GetActiveCamera()->GetPosition(eye);
    if (inside.Mapper->GetMesh()->FindTet(eye) < 0)
    {
      std::cerr << "FAILED: the camera-inside scene's eye is not inside Blunt Fin\n";
      ++failures;
    }
  }
  if (std::string(cells.Mapper->GetLastInputError()) != "")
  {
    std::cerr << "FAILED: cell scalars: " << cells.Mapper->GetLastInputError() << "\n";
    ++failures;
  }
  const vtkIdType loxTets = convex.Mapper->GetMesh()->GetNumberOfTets();
  std::cout << "LOX post: " << convex.Mapper->GetGPUBytesPerTet() << " GPU bytes per tet (mesh), "
            << convex.Mapper->GetLastPasses() << " pass, " << convex.Mapper->GetLastTetsVisited()
            << " tets drawn, " << convex.Mapper->GetLastFrameMilliseconds() << " ms\n";
  if (convex.Mapper->GetLastTetsVisited() != loxTets || convex.Mapper->GetLastPasses() != 1)
  {
    std::cerr << "FAILED: statistics\n";
    ++failures;
  }
  // The test transfer function has no opacity up to 12% of the scalar range
  // (MakeProperty): the tets whose scalars all lie below that node add
  // nothing and are not drawn.
  const auto transparentTets = [](vtkGPUCellProjectionMapper* mapper, vtkDataSet* data) {
    double range[2];
    data->GetPointData()->GetScalars()->GetRange(range);
    const float node = static_cast<float>(range[0] + 0.12 * (range[1] - range[0]));
    vtkDataArray* values = data->GetPointData()->GetScalars();
    const std::vector<int>& map = mapper->GetMesh()->GetPointMap();
    std::vector<float> byPoint(static_cast<size_t>(mapper->GetMesh()->GetNumberOfPoints()));
    for (size_t i = 0; i < map.size(); ++i)
    {
      if (map[i] >= 0)
      {
        byPoint[static_cast<size_t>(map[i])] = static_cast<float>(values->GetComponent(i, 0));
      }
    }
    vtkIdType count = 0;
    for (const auto& tet : mapper->GetMesh()->GetTets())
    {
      float hi = byPoint[tet[0]];
      for (int k = 1; k < 4; ++k)
      {
        hi = std::max(hi, byPoint[tet[k]]);
      }
      count += hi < node ? 1 : 0;
    }
    return count;
  };
  const vtkIdType loxDrawn = loxTets - transparentTets(convex.Mapper, lox);
  std::cout << "LOX post: " << convex.Mapper->GetLastTetsDrawn() << " tets drawn, "
            << loxTets - loxDrawn << " transparent over their whole scalar range\n";
  if (convex.Mapper->GetLastTetsDrawn() != loxDrawn || !(loxDrawn < loxTets))
  {
    std::cerr << "FAILED: " << convex.Mapper->GetLastTetsDrawn() << " tets drawn, expected "
              << loxDrawn << "\n";
    ++failures;
  }
  if (!vtkRegressionTestImageThreshold(window, 0.15))
  {
    ++failures;
  }
  // Packed vertex ids (12 bytes a tet, else 16) change the bytes, never the
  // picture.
  const int extraBytesPerTet[2] = { 4, 4 };
  failures += tetvolume_test::CheckCompactLayouts(g, extraBytesPerTet);

  // Moving the camera uploads the order alone; new scalars the scalars alone.
  convex.Renderer->GetActiveCamera()->Azimuth(20);
  window->Render();
  if (convex.Mapper->GetLastBytesUploaded() != 4 * loxDrawn)
  {
    std::cerr << "FAILED: moving the camera uploaded " << convex.Mapper->GetLastBytesUploaded()
              << " bytes, expected " << 4 * loxDrawn << " (the order of the drawn tets alone)\n";
    ++failures;
  }
  vtkDataArray* scalars = lox->GetPointData()->GetScalars();
  scalars->SetComponent(0, 0, scalars->GetComponent(0, 0) * 1.5);
  scalars->Modified();
  window->Render();
  const vtkIdType expected = 4 * lox->GetNumberOfPoints();
  if (convex.Mapper->GetLastBytesUploaded() != expected)
  {
    std::cerr << "FAILED: new scalars uploaded " << convex.Mapper->GetLastBytesUploaded()
              << " bytes, expected " << expected << " (the scalars alone)\n";
    ++failures;
  }

  // Opacity at the bottom of the range too: every tet is drawn again, and
  // the order of all of them is uploaded.
  vtkVolumeCollection* volumes = convex.Renderer->GetVolumes();
  volumes->InitTraversal();
  vtkPiecewiseFunction* opacity = volumes->GetNextVolume()->GetProperty()->GetScalarOpacity();
  double node[4];
  opacity->GetNodeValue(0, node);
  node[1] = 0.05;
  opacity->SetNodeValue(0, node);
  window->Render();
  if (convex.Mapper->GetLastTetsDrawn() != loxTets ||
    convex.Mapper->GetLastBytesUploaded() != 4 * loxTets)
  {
    std::cerr << "FAILED: with opacity everywhere " << convex.Mapper->GetLastTetsDrawn()
              << " tets drawn and " << convex.Mapper->GetLastBytesUploaded()
              << " bytes uploaded, expected " << loxTets << " and " << 4 * loxTets << "\n";
    ++failures;
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
