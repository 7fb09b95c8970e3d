// vtkGPUCellProjectionMapper against the exact CPU reference on the real
// data: LOX post, Blunt Fin and SPX, each with an oblique perspective
// camera, a parallel camera and a close-up whose near plane cuts the mesh.
// Bounds: PSNR >= 45 dB everywhere, and no channel off by more than 32/255
// on LOX post and Blunt Fin.  SPX is non-convex, so its figures are printed
// with MPVONC (bounded) and with vtkCellCenterDepthSort (printed only).
// The other modes against the same reference (maximum intensity, cell
// scalars, the GPU ray cast opacity convention), and opaque geometry against
// vtkGPUTetraRayCastMapper (the reference has none).  Harder cameras: a
// parallel projection whose near plane cuts the mesh, a rotated and
// non-uniformly scaled volume, the eye exactly on a mesh vertex, and a pixel
// row whose rays lie in a plane of faces.  Also checks what a
// frame uploads: the order alone, 4 bytes per tet, and nothing when the
// camera did not move.
#include "TetVolumeTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellCenterDepthSort.h"
#include "vtkDataSet.h"
#include "vtkGPUCellProjectionMapper.h"
#include "vtkGPUTetraRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkMPVONCVisibilitySort.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointDataToCellData.h"
#include "vtkPointSet.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTetMesh.h"
#include "vtkTetVolumeReference.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdlib>
#include <cstring>
#include <iostream>

namespace
{
// A volume cut by an opaque sphere, RGB.
vtkSmartPointer<vtkImageData> RenderWithSphere(
  vtkUnstructuredGridVolumeMapper* mapper, vtkDataSet* data, vtkVolumeProperty* property, int size)
{
  double b[6];
  data->GetBounds(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]) + 0.2 * (b[3] - b[2]),
    0.5 * (b[4] + b[5]) };
  vtkNew<vtkCamera> camera;
  tetvolume_test::SetCamera(camera, data, tetvolume_test::OBLIQUE);
  return tetvolume_test::RenderWithCamera(mapper, data, property, size, camera, nullptr,
    tetvolume_test::MakeSphereActor(c, 0.22 * data->GetLength()));
}

int Report(const char* what, vtkImageData* gpu, vtkImageData* ref, double minPSNR,
  double maxError, const std::string& tmp, bool writeAll)
{
  const tetvolume_test::ImageError e = tetvolume_test::CompareImages(gpu, ref);
  const bool ok = e.PSNR >= minPSNR && e.MaxError <= maxError;
  std::cout << what << ": PSNR " << e.PSNR << " dB, max error " << e.MaxError << "/255"
            << (ok ? "" : "  FAILED") << "\n";
  if (!ok || writeAll)
  {
    std::string base = tmp + "/projection-accuracy-";
    for (const char* c = what; *c; ++c)
    {
      base += (*c == ' ' || *c == ',') ? '-' : *c;
    }
    tetvolume_test::WritePNG(gpu, base + "-gpu.png");
    tetvolume_test::WritePNG(ref, base + "-ref.png");
  }
  return ok ? 0 : 1;
}

// Renders a dataset, then moves the camera, then renders again unmoved, and
// checks the bytes each frame uploaded.
bool CheckUploads(vtkDataSet* data, vtkVolumeProperty* property)
{
  vtkNew<vtkRenderWindow> renWin;
  renWin->SetMultiSamples(0);
  renWin->SetOffScreenRendering(1);
  renWin->SetSize(96, 96);
  vtkNew<vtkRenderer> ren;
  renWin->AddRenderer(ren);
  vtkNew<vtkGPUCellProjectionMapper> mapper;
  mapper->SetInputDataObject(data);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  ren->AddVolume(volume);
  tetvolume_test::SetCamera(ren->GetActiveCamera(), data, tetvolume_test::OBLIQUE);
  renWin->Render();
  const vtkIdType first = mapper->GetLastBytesUploaded();
  ren->GetActiveCamera()->Azimuth(20.0);
  renWin->Render();
  const vtkIdType moved = mapper->GetLastBytesUploaded();
  renWin->Render();
  const vtkIdType still = mapper->GetLastBytesUploaded();
  const vtkIdType tets = mapper->GetMesh()->GetNumberOfTets();
  // Only the tets the transfer function leaves some opacity in are drawn,
  // so only their order is uploaded.
  const vtkIdType drawn = mapper->GetLastTetsDrawn();
  std::cout << "uploads: first frame " << first << " bytes (mesh " << mapper->GetGPUMemoryBytes()
            << " + order), moved camera " << moved << " bytes for " << drawn << " of " << tets
            << " tets drawn, unmoved camera " << still << " bytes; "
            << mapper->GetLastFrameMilliseconds() << " ms per frame\n";
  bool ok = true;
  if (!(drawn > 0 && drawn <= tets))
  {
    std::cerr << "statistics: " << drawn << " tets drawn of " << tets << "\n";
    ok = false;
  }
  if (first != mapper->GetGPUMemoryBytes() + 4 * drawn)
  {
    std::cerr << "first frame should upload the mesh and the order\n";
    ok = false;
  }
  if (moved != 4 * drawn)
  {
    std::cerr << "a moved camera should upload the order alone, 4 bytes per drawn tet\n";
    ok = false;
  }
  if (still != 0)
  {
    std::cerr << "an unmoved camera should upload nothing\n";
    ok = false;
  }
  if (mapper->GetLastTetsVisited() != tets || mapper->GetLastPasses() != 1)
  {
    std::cerr << "statistics: " << mapper->GetLastTetsVisited() << " tets drawn, "
              << mapper->GetLastPasses() << " passes\n";
    ok = false;
  }
  return ok;
}
}

int TestGPUCellProjectionAccuracy(int argc, char* argv[])
{
  const std::string dir = tetvolume_test::DataDirectory(argc, argv);
  const std::string tmp = tetvolume_test::TempDirectory(argc, argv);
  int size = 128;
  bool writeAll = false; // --write-images: keep every image in -T, to look at
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--size") == 0 && i + 1 < argc)
    {
      size = std::atoi(argv[i + 1]);
    }
    writeAll = writeAll || std::strcmp(argv[i], "--write-images") == 0;
  }
  const char* cameraNames[] = { "oblique", "parallel", "closeup" };
  int failures = 0;
  for (const char* name : { "lox", "bluntfin", "spx" })
  {
    vtkSmartPointer<vtkDataSet> data = tetvolume_test::LoadDataset(dir, name);
    if (!data)
    {
      std::cerr << "cannot read " << name << "\n";
      return EXIT_FAILURE;
    }
    vtkSmartPointer<vtkVolumeProperty> property = tetvolume_test::MakeProperty(data);
    const bool spx = std::strcmp(name, "spx") == 0;
    for (int camera = 0; camera < 3; ++camera)
    {
      vtkSmartPointer<vtkImageData> ref =
        tetvolume_test::RenderReference(data, property, camera, size, size);
      for (int sortKind = 0; sortKind < (spx ? 2 : 1); ++sortKind)
      {
        vtkNew<vtkGPUCellProjectionMapper> mapper;
        if (sortKind == 1)
        {
          vtkNew<vtkCellCenterDepthSort> sort;
          mapper->SetVisibilitySort(sort);
        }
        vtkSmartPointer<vtkImageData> gpu =
          tetvolume_test::RenderWithMapper(mapper, data, property, camera, size, size);
        const tetvolume_test::ImageError e = tetvolume_test::CompareImages(gpu, ref);
        const bool bounded = sortKind == 0;
        const bool ok = !bounded || (e.PSNR >= 45.0 && (spx || e.MaxError <= 32.0));
        std::cout << name << " " << cameraNames[camera] << " "
                  << (sortKind == 0 ? "MPVONC" : "cell-centre sort") << ": PSNR " << e.PSNR
                  << " dB, max error " << e.MaxError << "/255, tets sorted "
                  << mapper->GetLastTetsVisited() << ", drawn " << mapper->GetLastTetsDrawn();
        if (sortKind == 0)
        {
          std::cout << ", cycles broken "
                    << mapper->GetMPVONCVisibilitySort()->GetNumberOfCyclesBroken();
        }
        std::cout << (bounded ? "" : " (not bounded)") << (ok ? "" : "  FAILED") << "\n";
        failures += ok ? 0 : 1;
        if (!ok || writeAll)
        {
          const std::string base = tmp + "/projection-accuracy-" + name + "-" +
            cameraNames[camera] + (sortKind == 0 ? "" : "-ccsort");
          tetvolume_test::WritePNG(gpu, base + "-gpu.png");
          tetvolume_test::WritePNG(ref, base + "-ref.png");
        }
      }
    }
    if (std::strcmp(name, "bluntfin") == 0 && !CheckUploads(data, property))
    {
      ++failures;
    }
  }

  // The other modes, against the exact reference.
  const int mipBlend = vtkUnstructuredGridVolumeMapper::MAXIMUM_INTENSITY_BLEND;
  for (const char* name : { "lox", "spx" })
  {
    vtkSmartPointer<vtkDataSet> data = tetvolume_test::LoadDataset(dir, name);
    vtkSmartPointer<vtkVolumeProperty> property = tetvolume_test::MakeProperty(data);
    for (int camera : { tetvolume_test::OBLIQUE, tetvolume_test::CLOSE_UP })
    {
      vtkNew<vtkGPUCellProjectionMapper> mapper;
      mapper->SetBlendModeToMaximumIntensity();
      vtkSmartPointer<vtkImageData> gpu =
        tetvolume_test::RenderWithMapper(mapper, data, property, camera, size, size);
      vtkSmartPointer<vtkImageData> ref =
        tetvolume_test::RenderReference(data, property, camera, size, size, 0, mipBlend);
      const std::string what = std::string(name) + " maximum intensity " + cameraNames[camera];
      failures += Report(what.c_str(), gpu, ref, 45.0, 32.0, tmp, writeAll);
    }
  }
  {
    vtkSmartPointer<vtkDataSet> data = tetvolume_test::LoadDataset(dir, "bluntfin");
    vtkSmartPointer<vtkVolumeProperty> property = tetvolume_test::MakeProperty(data);
    vtkNew<vtkGPUCellProjectionMapper> mapper;
    mapper->SetOpacityConventionToGPURayCast();
    vtkSmartPointer<vtkImageData> gpu = tetvolume_test::RenderWithMapper(
      mapper, data, property, tetvolume_test::CLOSE_UP, size, size);
    vtkSmartPointer<vtkImageData> ref = tetvolume_test::RenderReference(
      data, property, tetvolume_test::CLOSE_UP, size, size, 1);
    failures +=
      Report("bluntfin GPU ray cast opacity closeup", gpu, ref, 45.0, 32.0, tmp, writeAll);
  }
  {
    // Cell scalars: post.vtk's point scalars averaged onto its cells (and
    // the point scalars dropped, so the reference uses the cells too).
    vtkSmartPointer<vtkDataSet> post = tetvolume_test::LoadDataset(dir, "post");
    vtkNew<vtkPointDataToCellData> toCells;
    toCells->SetInputData(post);
    toCells->PassPointDataOff();
    toCells->Update();
    vtkDataSet* cells = toCells->GetOutput();
    vtkSmartPointer<vtkVolumeProperty> property = tetvolume_test::MakeProperty(post);
    for (int camera = 0; camera < 3; ++camera)
    {
      vtkNew<vtkGPUCellProjectionMapper> mapper;
      mapper->SetScalarModeToUseCellData();
      vtkSmartPointer<vtkImageData> gpu =
        tetvolume_test::RenderWithMapper(mapper, cells, property, camera, size, size);
      vtkSmartPointer<vtkImageData> ref =
        tetvolume_test::RenderReference(cells, property, camera, size, size);
      const std::string what = std::string("post cell scalars ") + cameraNames[camera];
      failures += Report(what.c_str(), gpu, ref, 45.0, 32.0, tmp, writeAll);
    }
  }
  {
    // Opaque geometry: the ray caster is exact there (and the reference has none).
    vtkSmartPointer<vtkDataSet> data = tetvolume_test::LoadDataset(dir, "lox");
    vtkSmartPointer<vtkVolumeProperty> property = tetvolume_test::MakeProperty(data);
    vtkNew<vtkGPUCellProjectionMapper> mapper;
    vtkNew<vtkGPUTetraRayCastMapper> rayCaster;
    rayCaster->SetOpacityThreshold(1.0);
    vtkSmartPointer<vtkImageData> gpu = RenderWithSphere(mapper, data, property, size);
    vtkSmartPointer<vtkImageData> ref = RenderWithSphere(rayCaster, data, property, size);
    failures += Report("lox opaque sphere vs ray caster", gpu, ref, 45.0, 32.0, tmp, writeAll);
  }

  // Harder cameras.
  {
    // Parallel projection, the near plane through the middle of the mesh.
    vtkSmartPointer<vtkDataSet> data = tetvolume_test::LoadDataset(dir, "bluntfin");
    vtkSmartPointer<vtkVolumeProperty> property = tetvolume_test::MakeProperty(data);
    vtkNew<vtkCamera> camera;
    tetvolume_test::SetCamera(camera, data, tetvolume_test::PARALLEL);
    const double dist = camera->GetDistance();
    camera->SetClippingRange(dist, dist + 0.6 * data->GetLength());
    vtkNew<vtkGPUCellProjectionMapper> mapper;
    vtkSmartPointer<vtkImageData> gpu =
      tetvolume_test::RenderWithCamera(mapper, data, property, size, camera, nullptr);
    vtkSmartPointer<vtkImageData> ref =
      tetvolume_test::RenderReferenceWithCamera(data, property, size, camera, nullptr);
    failures += Report("bluntfin parallel near plane cutting", gpu, ref, 45.0, 32.0, tmp, writeAll);
  }
  for (const tetvolume_test::RenderedScene& scene : tetvolume_test::RenderTransformedVolumes(
         dir, size, [] { return vtkSmartPointer<vtkGPUCellProjectionMapper>::New(); }))
  {
    failures +=
      Report(scene.Name.c_str(), scene.Rendered, scene.Reference, 45.0, 32.0, tmp, writeAll);
  }
  for (const char* name : { "lox", "bluntfin" })
  {
    // The eye exactly on a mesh vertex inside the mesh: every tet around it
    // has the eye on three of its face planes.
    vtkSmartPointer<vtkDataSet> data = tetvolume_test::LoadDataset(dir, name);
    vtkSmartPointer<vtkVolumeProperty> property = tetvolume_test::MakeProperty(data);
    vtkNew<vtkCamera> camera;
    tetvolume_test::SetCamera(camera, data, tetvolume_test::CLOSE_UP);
    double eye[3];
    camera->GetPosition(eye);
    data->GetPoint(data->FindPoint(eye), eye);
    camera->SetPosition(eye);
    vtkNew<vtkGPUCellProjectionMapper> mapper;
    vtkSmartPointer<vtkImageData> gpu =
      tetvolume_test::RenderWithCamera(mapper, data, property, size, camera, nullptr);
    vtkSmartPointer<vtkImageData> ref =
      tetvolume_test::RenderReferenceWithCamera(data, property, size, camera, nullptr);
    const std::string what = std::string(name) + " eye on a vertex";
    failures += Report(what.c_str(), gpu, ref, 45.0, 32.0, tmp, writeAll);
  }
  {
    // post.vtk seen along one of its layers of faces (z = 0.28167): at 65
    // pixels the middle row's rays lie in that plane to rounding, and their
    // faces' bounds were noise (a random camera sweep found the row lost,
    // 186/255 off).
    vtkSmartPointer<vtkDataSet> data = tetvolume_test::LoadDataset(dir, "post");
    vtkSmartPointer<vtkVolumeProperty> property = tetvolume_test::MakeProperty(data);
    vtkNew<vtkCamera> camera;
    camera->SetPosition(-0.5539126396179199, 9.63737198873979, 0.2816700041294098);
    camera->SetFocalPoint(-0.5539126396179199, 0.0, 0.2816700041294098);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(23.390356750169595);
    camera->SetClippingRange(7.795562782110463, 16.938338006755625);
    vtkNew<vtkGPUCellProjectionMapper> mapper;
    vtkSmartPointer<vtkImageData> gpu =
      tetvolume_test::RenderWithCamera(mapper, data, property, 65, camera, nullptr);
    vtkSmartPointer<vtkImageData> ref =
      tetvolume_test::RenderReferenceWithCamera(data, property, 65, camera, nullptr);
    failures += Report("post rays along a layer of faces", gpu, ref, 45.0, 32.0, tmp, writeAll);
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
