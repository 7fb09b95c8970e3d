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
// transformed volumes, mirrored too (shared with the cell projection's test).
#include "TetVolumeTestUtilities.h"

#include "vtkDataSet.h"
#include "vtkGPUTetraRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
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
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
