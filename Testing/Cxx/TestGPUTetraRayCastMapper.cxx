// Regression image of vtkGPUTetraRayCastMapper's modes, one viewport each:
// convex LOX post, non-convex SPX, a TetGen torus (a mesh with a hole), the
// camera inside Blunt Fin, opaque geometry cutting LOX post, maximum
// intensity on SPX, cell scalars on post.vtk, and a parallel projection.
// Also checks what moving the camera and changing the data upload.
#include "TetVolumeTestUtilities.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataSet.h"
#include "vtkFloatArray.h"
#include "vtkGPUTetraRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPointDataToCellData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkRenderWindow.h"
#include "vtkSphereSource.h"
#include "vtkTetBufferTexture.h"
#include "vtkTetMesh.h"
#include "vtkTetMeshBuffers.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <cstdlib>
#include <iostream>

int TestGPUTetraRayCastMapper(int argc, char* argv[])
{
  const std::string dir = tetvolume_test::DataDirectory(argc, argv);
  tetvolume_test::Gallery g = tetvolume_test::RenderGallery(
    dir, [] { return vtkSmartPointer<vtkGPUTetraRayCastMapper>::New(); });
  vtkRenderWindow* window = g.Window;
  vtkDataSet* lox = g.Lox;
  struct
  {
    vtkRenderer* Renderer;
    vtkGPUTetraRayCastMapper* Mapper;
  } convex{ g.Renderers[0], vtkGPUTetraRayCastMapper::SafeDownCast(g.Mappers[0]) },
    inside{ g.Renderers[3], vtkGPUTetraRayCastMapper::SafeDownCast(g.Mappers[3]) },
    cells{ g.Renderers[6], vtkGPUTetraRayCastMapper::SafeDownCast(g.Mappers[6]) };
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
  if (!cells.Mapper->GetMesh() || std::string(cells.Mapper->GetLastInputError()) != "")
  {
    std::cerr << "FAILED: cell scalars: " << cells.Mapper->GetLastInputError() << "\n";
    ++failures;
  }
  const double bytesPerTet = convex.Mapper->GetGPUBytesPerTet();
  std::cout << "LOX post: " << bytesPerTet << " GPU bytes per tet, " << convex.Mapper->GetLastPasses()
            << " passes, " << convex.Mapper->GetLastTetsVisited() << " tets visited\n";
  // The issue asks at most 32; the packed layouts give 16.3 here (20.3
  // without 3-channel buffer textures): keep it.
  const double bound =
    vtkTetBufferTexture::SupportsRGB32I(vtkOpenGLRenderWindow::SafeDownCast(window)) ? 16.5 : 20.5;
  if (!(bytesPerTet > 0.0 && bytesPerTet <= bound))
  {
    std::cerr << "FAILED: " << bytesPerTet << " GPU bytes per tet (at most " << bound << ")\n";
    ++failures;
  }
  if (!tetvolume_test::MatchesBaseline(window, argc, argv, 40.0, 64.0))
  {
    ++failures;
  }
  // The packed topology (12 or 16 bytes, or 20 unpacked) changes the bytes,
  // never the picture.
  const int extraBytesPerTet[2] = { 4, 8 };
  failures += tetvolume_test::CheckCompactLayouts(g, extraBytesPerTet);

  // The entry passes' face lists change how much is drawn, never the image
  // (non-convex SPX and the torus need several peels).
  {
    vtkGPUTetraRayCastMapper* spx = vtkGPUTetraRayCastMapper::SafeDownCast(g.Mappers[1]);
    vtkGPUTetraRayCastMapper* torus = vtkGPUTetraRayCastMapper::SafeDownCast(g.Mappers[2]);
    vtkSmartPointer<vtkImageData> images[2];
    vtkIdType visited[2];
    int passes[2];
    for (int off = 0; off < 2; ++off)
    {
      const int mode = off ? vtkGPUTetraRayCastMapper::ENTRY_FACE_LISTS_OFF
                           : vtkGPUTetraRayCastMapper::ENTRY_FACE_LISTS_ON;
      spx->SetEntryFaceLists(mode);
      torus->SetEntryFaceLists(mode);
      window->Render();
      images[off] = tetvolume_test::GrabWindow(window);
      visited[off] = spx->GetLastTetsVisited() + torus->GetLastTetsVisited();
      passes[off] = spx->GetLastEntryPasses() + torus->GetLastEntryPasses();
    }
    const tetvolume_test::ImageError e = tetvolume_test::CompareImages(images[0], images[1]);
    std::cout << "entry face lists on / off: max difference " << e.MaxError << "/255, tets visited "
              << visited[0] << " / " << visited[1] << ", entry passes " << passes[0] << " / "
              << passes[1] << "\n";
    if (e.MaxError != 0 || visited[0] != visited[1] || passes[0] != passes[1] || passes[0] < 4)
    {
      std::cerr << "FAILED: the entry face lists changed the picture or the passes\n";
      ++failures;
    }
    // A list the GL cannot hold (its buffer limit lowered after the mesh
    // went up): one warning per mapper, every face drawn, the same picture.
    spx->SetEntryFaceLists(vtkGPUTetraRayCastMapper::ENTRY_FACE_LISTS_ON);
    torus->SetEntryFaceLists(vtkGPUTetraRayCastMapper::ENTRY_FACE_LISTS_ON);
    int warnings = 0;
    vtkNew<vtkCallbackCommand> countWarnings;
    countWarnings->SetClientData(&warnings);
    countWarnings->SetCallback([](vtkObject*, unsigned long, void* count, void* text) {
      const std::string message = text ? static_cast<const char*>(text) : "";
      *static_cast<int*>(count) += message.find("list the boundary faces") != std::string::npos;
    });
    spx->AddObserver(vtkCommand::WarningEvent, countWarnings);
    torus->AddObserver(vtkCommand::WarningEvent, countWarnings);
    vtkTetBufferTexture::SetMaximumTexelsOverride(64);
    window->Render();
    window->Render();
    vtkTetBufferTexture::SetMaximumTexelsOverride(0);
    const double unlisted =
      tetvolume_test::CompareImages(images[0], tetvolume_test::GrabWindow(window)).MaxError;
    std::cout << "face lists beyond the GL's limit: " << warnings << " warning(s), " << unlisted
              << "/255 from the listed picture\n";
    if (warnings != 2 || unlisted != 0)
    {
      std::cerr << "FAILED: a face list the GL cannot hold\n";
      ++failures;
    }
    spx->RemoveObserver(countWarnings);
    torus->RemoveObserver(countWarnings);
    spx->SetEntryFaceLists(vtkGPUTetraRayCastMapper::ENTRY_FACE_LISTS_AUTOMATIC);
    torus->SetEntryFaceLists(vtkGPUTetraRayCastMapper::ENTRY_FACE_LISTS_AUTOMATIC);
  }

  // Moving the camera uploads nothing; new scalars upload only the scalars.
  convex.Renderer->GetActiveCamera()->Azimuth(20);
  window->Render();
  if (convex.Mapper->GetLastBytesUploaded() != 0)
  {
    std::cerr << "FAILED: moving the camera uploaded " << convex.Mapper->GetLastBytesUploaded()
              << " bytes\n";
    ++failures;
  }
  const vtkSmartPointer<vtkImageData> before = tetvolume_test::GrabWindow(window);
  vtkDataArray* scalars = lox->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    scalars->SetComponent(i, 0, scalars->GetComponent(i, 0) * 0.8);
  }
  scalars->Modified();
  window->Render();
  const vtkIdType expected = 4 * lox->GetNumberOfPoints();
  if (convex.Mapper->GetLastBytesUploaded() != expected)
  {
    std::cerr << "FAILED: new scalars uploaded " << convex.Mapper->GetLastBytesUploaded()
              << " bytes, expected " << expected << " (the scalars alone)\n";
    ++failures;
  }
  // The GPU put them into the points buffer (vtkTetScalarMerge): the same
  // picture as after a full upload, and not the old one.
  const vtkSmartPointer<vtkImageData> merged = tetvolume_test::GrabWindow(window);
  convex.Mapper->ReleaseGraphicsResources(window);
  window->Render();
  const vtkSmartPointer<vtkImageData> full = tetvolume_test::GrabWindow(window);
  const double changed = tetvolume_test::CompareImages(before, merged).MaxError;
  const double sameAsFull = tetvolume_test::CompareImages(merged, full).MaxError;
  std::cout << "new scalars: " << changed << "/255 from the old picture, " << sameAsFull
            << "/255 from a full upload's\n";
  if (!(changed > 16) || sameAsFull != 0)
  {
    std::cerr << "FAILED: the scalars merged on the GPU give a different picture\n";
    ++failures;
  }
  // Without the GPU pass the points travel with the scalars: same picture.
  vtkTetMeshBuffers::SetGPUScalarMerge(false);
  scalars->Modified();
  window->Render();
  vtkTetMeshBuffers::SetGPUScalarMerge(true);
  const vtkIdType fallbackBytes = convex.Mapper->GetLastBytesUploaded();
  const double fallbackError =
    tetvolume_test::CompareImages(full, tetvolume_test::GrabWindow(window)).MaxError;
  std::cout << "scalar merge off: " << fallbackBytes << " bytes uploaded, " << fallbackError
            << "/255 from a full upload's picture\n";
  if (fallbackBytes != 4 * expected + expected || fallbackError != 0)
  {
    std::cerr << "FAILED: the fallback for the scalar merge\n";
    ++failures;
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
