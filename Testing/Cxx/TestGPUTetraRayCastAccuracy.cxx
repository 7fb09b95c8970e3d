// vtkGPUTetraRayCastMapper against the exact CPU reference on the real data:
// LOX post, Blunt Fin and SPX, each with an oblique perspective camera, a
// parallel camera and a close-up whose near plane cuts the mesh.  The
// issue's bounds are PSNR >= 50 dB and no channel off by more than 16/255;
// the mapper reaches 1/255, so the test holds it to 2/255, where a single
// wrong pixel shows.  Plus two scenes that once had one bad pixel each: LOX
// post's parallel view at 512x512, where a ray missing a silhouette edge by
// a rounding error got in through the relaxed entry test (21/255), and
// SPX's at 400x400, where the entry pass's grown triangle of a needle-thin
// boundary face did not cover the pixel its ray enters (7/255 dark).  And
// transformed volumes, mirrored too (shared with the cell projection's test),
// and the eye on the mesh's boundary (on a face or a vertex, or just off).
#include "TetVolumeTestUtilities.h"

#include "vtkCamera.h"
#include "vtkDataSet.h"
#include "vtkGPUTetraRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointDataToCellData.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

int TestGPUTetraRayCastAccuracy(int argc, char* argv[])
{
  const std::string dir = tetvolume_test::DataDirectory(argc, argv);
  const std::string tmp = tetvolume_test::TempDirectory(argc, argv);
  int size = 128;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "--size") == 0)
    {
      size = std::atoi(argv[i + 1]);
    }
  }
  const char* cameraNames[] = { "oblique", "parallel", "closeup" };
  struct Scene
  {
    const char* Name;
    int Camera;
    int Size;
  };
  std::vector<Scene> scenes;
  for (const char* name : { "lox", "bluntfin", "spx" })
  {
    for (int camera = 0; camera < 3; ++camera)
    {
      scenes.push_back({ name, camera, size });
    }
  }
  scenes.push_back({ "lox", tetvolume_test::PARALLEL, 512 });
  scenes.push_back({ "spx", tetvolume_test::PARALLEL, 400 });
  int failures = 0;
  auto report = [&](std::string name, vtkImageData* gpu, vtkImageData* ref, const char* more) {
    const tetvolume_test::ImageError e = tetvolume_test::CompareImages(gpu, ref);
    const bool ok = e.PSNR >= 50.0 && e.MaxError <= 2.0;
    std::cout << name << ": PSNR " << e.PSNR << " dB, max error " << e.MaxError << "/255" << more
              << (ok ? "" : "  FAILED") << "\n";
    if (!ok)
    {
      ++failures;
      std::replace(name.begin(), name.end(), ' ', '-');
      tetvolume_test::WritePNG(gpu, tmp + "/accuracy-" + name + "-gpu.png");
      tetvolume_test::WritePNG(ref, tmp + "/accuracy-" + name + "-ref.png");
    }
  };
  std::string loaded;
  vtkSmartPointer<vtkDataSet> data;
  vtkSmartPointer<vtkVolumeProperty> property;
  for (const Scene& scene : scenes)
  {
    if (loaded != scene.Name)
    {
      loaded = scene.Name;
      data = tetvolume_test::LoadDataset(dir, scene.Name);
      property = tetvolume_test::MakeProperty(data);
    }
    vtkNew<vtkGPUTetraRayCastMapper> mapper;
    mapper->SetOpacityThreshold(1.0); // the reference does not terminate early
    vtkSmartPointer<vtkImageData> gpu = tetvolume_test::RenderWithMapper(
      mapper, data, property, scene.Camera, scene.Size, scene.Size);
    vtkSmartPointer<vtkImageData> ref =
      tetvolume_test::RenderReference(data, property, scene.Camera, scene.Size, scene.Size);
    const std::string more = ", passes " + std::to_string(mapper->GetLastPasses()) +
      ", tets visited " + std::to_string(mapper->GetLastTetsVisited());
    report(std::string(scene.Name) + " " + cameraNames[scene.Camera] + " " +
        std::to_string(scene.Size),
      gpu, ref, more.c_str());
  }
  // Under model transforms, mirrored too: the entry pass keeps only faces
  // whose outer side holds the eye, found through the inverse transform.
  for (const tetvolume_test::RenderedScene& scene :
    tetvolume_test::RenderTransformedVolumes(dir, size, [] {
      auto mapper = vtkSmartPointer<vtkGPUTetraRayCastMapper>::New();
      mapper->SetOpacityThreshold(1.0);
      return mapper;
    }))
  {
    report(scene.Name + " " + std::to_string(size), scene.Rendered, scene.Reference, "");
  }
  // The eye on the mesh's boundary to rounding (cameras from a random
  // sweep, which found up to 90% of these pictures black): 1e-9 of the
  // mesh's size outside a boundary face of tetraMesh.vtk, on a boundary
  // vertex of post.vtk, 2e-8 below LOX post's bottom face (cell scalars).
  struct BoundaryEye
  {
    const char* Name;
    const char* Data;
    bool CellScalars;
    int Size;
    double Position[3];
    double Focal[3];
    double Up[3];
    double Angle;
    double Clip[2];
  };
  const BoundaryEye eyes[] = {
    { "tetra eye just outside a boundary face", "tetra", false, 64,
      { -0.513230046273788, -7.215903456195788, 2.9636472714018205 },
      { 2.82630964571885, 1.3700487181686856, -1.4092883103108294 },
      { 0.35054978243605817, -0.5297134795891657, -0.7723460879525258 }, 76.73148811637955,
      { 0.04097565339061168, 40.97565339061168 } },
    { "post eye on a boundary vertex", "post", false, 64,
      { 0.2679133713245392, -0.4221639335155487, 1.1255464553833008 },
      { 0.518272020072926, -0.1716877123696598, 0.42276386510953723 },
      { -0.0013281779200195417, -0.9418108843858936, -0.3361405866533731 }, 31.034368661921047,
      { 0.005058586467617407, 5.058586467617407 } },
    { "lox eye just below its bottom face, cell scalars", "lox", true, 64,
      { -0.08008212472001712, -0.49435781439145404, -2.134275865193433e-08 },
      { 1.9162497137429129, -2.023265060087553, 21.194113517550885 },
      { -0.9842376441860076, -0.15701381157159017, 0.08138134149139539 }, 45.38936480013832,
      { 0.002134275865193433, 12.73603255161187 } },
  };
  for (const BoundaryEye& eye : eyes)
  {
    vtkSmartPointer<vtkDataSet> mesh = tetvolume_test::LoadDataset(dir, eye.Data);
    vtkSmartPointer<vtkVolumeProperty> tf = tetvolume_test::MakeProperty(mesh);
    if (eye.CellScalars)
    {
      vtkNew<vtkPointDataToCellData> toCells;
      toCells->SetInputData(mesh);
      toCells->PassPointDataOff();
      toCells->Update();
      mesh = toCells->GetOutput();
    }
    vtkNew<vtkCamera> camera;
    camera->SetPosition(eye.Position);
    camera->SetFocalPoint(eye.Focal);
    camera->SetViewUp(eye.Up);
    camera->SetViewAngle(eye.Angle);
    camera->SetClippingRange(eye.Clip);
    vtkNew<vtkGPUTetraRayCastMapper> mapper;
    mapper->SetOpacityThreshold(1.0);
    vtkSmartPointer<vtkImageData> gpu =
      tetvolume_test::RenderWithCamera(mapper, mesh, tf, eye.Size, camera, nullptr);
    vtkSmartPointer<vtkImageData> ref =
      tetvolume_test::RenderReferenceWithCamera(mesh, tf, eye.Size, camera, nullptr);
    report(eye.Name, gpu, ref, "");
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
