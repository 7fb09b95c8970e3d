#include "TetVolumeInteractiveCases.h"
#include "TetVolumeTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTetVolumeMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <iostream>

namespace tetvolume_test
{
namespace
{
vtkSmartPointer<vtkImageData> Grab(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff(); // the frame drawn, not one more
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

int Expect(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
  }
  return ok ? 0 : 1;
}

int CheckSettings(vtkTetVolumeMapper* m)
{
  int failures = 0;
  failures +=
    Expect(m->GetAutoAdjustSampleDistances() == 1, "AutoAdjustSampleDistances on by default");
  failures += Expect(m->GetImageSampleDistance() == 1.0f, "ImageSampleDistance 1 by default");
  failures += Expect(m->GetMinimumImageSampleDistance() == 1.0f, "minimum 1 by default");
  failures += Expect(m->GetMaximumImageSampleDistance() == 10.0f, "maximum 10 by default");
  failures += Expect(m->GetLastImageSampleDistance() == 1.0, "no frame yet: distance 1");
  m->SetImageSampleDistance(0.01f);
  failures += Expect(m->GetImageSampleDistance() == 0.1f, "ImageSampleDistance clamped to 0.1");
  m->SetImageSampleDistance(1000.0f);
  failures += Expect(m->GetImageSampleDistance() == 100.0f, "ImageSampleDistance clamped to 100");
  m->SetImageSampleDistance(2.5f);
  failures += Expect(m->GetImageSampleDistance() == 2.5f, "ImageSampleDistance set");
  m->SetMinimumImageSampleDistance(-3.0f);
  failures += Expect(m->GetMinimumImageSampleDistance() == 0.1f, "minimum clamped to 0.1");
  m->SetMaximumImageSampleDistance(500.0f);
  failures += Expect(m->GetMaximumImageSampleDistance() == 100.0f, "maximum clamped to 100");
  m->SetAutoAdjustSampleDistances(7);
  failures +=
    Expect(m->GetAutoAdjustSampleDistances() == 1, "AutoAdjustSampleDistances clamped to 1");
  m->AutoAdjustSampleDistancesOff();
  failures += Expect(m->GetAutoAdjustSampleDistances() == 0, "AutoAdjustSampleDistancesOff");
  return failures;
}

// LOX post (oblique camera) in its own size x size window; the renderer's
// camera stays for the caller to move.
struct Scene
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolume> Volume;
  Scene(vtkTetVolumeMapper* mapper, vtkDataSet* data, int size, vtkActor* opaque = nullptr)
  {
    this->Window->SetMultiSamples(0);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(size, size);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(0, 0, 0);
    mapper->SetInputDataObject(data);
    this->Volume->SetMapper(mapper);
    this->Volume->SetProperty(MakeProperty(data));
    this->Renderer->AddVolume(this->Volume);
    if (opaque)
    {
      this->Renderer->AddActor(opaque);
    }
    SetCamera(this->Renderer->GetActiveCamera(), data, OBLIQUE);
  }
  vtkSmartPointer<vtkImageData> Render()
  {
    this->Window->Render();
    return Grab(this->Window);
  }
};
}

//------------------------------------------------------------------------------
int CheckInteractiveFrames(const std::string& dataDir, const std::string& tempDir,
  const std::function<vtkSmartPointer<vtkTetVolumeMapper>()>& make,
  const InteractiveBounds& bounds)
{
  int failures = CheckSettings(make());

  // Still renders: the same picture to the bit with the feature on or off.
  {
    Gallery off = RenderGallery(dataDir, [&] {
      vtkSmartPointer<vtkTetVolumeMapper> m = make();
      m->AutoAdjustSampleDistancesOff();
      return m;
    });
    Gallery on = RenderGallery(dataDir, make);
    const vtkSmartPointer<vtkImageData> still = Grab(on.Window);
    const ImageError e = CompareImages(Grab(off.Window), still);
    std::cout << "gallery, AutoAdjustSampleDistances on vs off: max error " << e.MaxError << "\n";
    failures +=
      Expect(e.MaxError == 0.0, "the gallery's still render differs with the feature on");
    for (auto& m : on.Mappers)
    {
      failures += Expect(m->GetLastImageSampleDistance() == 1.0, "a still render was not full");
    }
    // Every scene of the gallery (maximum intensity, cell scalars, the
    // camera inside, opaque geometry, parallel projection) at distance 2.
    Gallery coarse = RenderGallery(dataDir, [&] {
      vtkSmartPointer<vtkTetVolumeMapper> m = make();
      m->AutoAdjustSampleDistancesOff();
      m->SetImageSampleDistance(2.0f);
      return m;
    });
    const vtkSmartPointer<vtkImageData> image = Grab(coarse.Window);
    WritePNG(image, tempDir + "/InteractiveGallery2.png");
    const ImageError c = CompareImages(image, still);
    std::cout << "gallery at image sample distance 2 vs the still render: PSNR " << c.PSNR
              << " dB, max error " << c.MaxError << "\n";
    failures += Expect(c.PSNR >= bounds.MinPSNRGallery2, "the gallery at distance 2 is off");
  }

  vtkSmartPointer<vtkDataSet> lox = LoadDataset(dataDir, "lox");
  const int size = 256;
  // A short allocated time gives a coarse frame; the still render after it
  // is the full frame to the bit.
  {
    vtkSmartPointer<vtkTetVolumeMapper> mapper = make();
    Scene scene(mapper, lox, size);
    const vtkSmartPointer<vtkImageData> still = scene.Render();
    failures +=
      Expect(mapper->GetLastImageSampleDistance() == 1.0, "the first frame was not full");
    scene.Window->SetDesiredUpdateRate(1000.0); // 1 ms: far less than any frame here
    scene.Render();
    const vtkSmartPointer<vtkImageData> coarse = scene.Render();
    const double d = mapper->GetLastImageSampleDistance();
    std::cout << "desired update rate 1000: image sample distance " << d << " (allocated "
              << scene.Volume->GetAllocatedRenderTime() << " s, last frame "
              << mapper->GetTimeToDraw() << " s)\n";
    failures += Expect(d > 1.5 && d <= 10.5, "a short allocated time gave no coarse frame");
    failures +=
      Expect(CompareImages(coarse, still).MaxError > 0.0, "the coarse frame is the full one");
    scene.Window->SetDesiredUpdateRate(0.0001); // the still render's
    const vtkSmartPointer<vtkImageData> again = scene.Render();
    failures +=
      Expect(mapper->GetLastImageSampleDistance() == 1.0, "the still render was not full");
    failures += Expect(CompareImages(again, still).MaxError == 0.0,
      "the still render after interaction differs from the first");
  }

  // Fixed distances against the exact reference.
  vtkSmartPointer<vtkImageData> reference =
    RenderReference(lox, MakeProperty(lox), OBLIQUE, size, size);
  for (int d : { 1, 2, 4 })
  {
    vtkSmartPointer<vtkTetVolumeMapper> mapper = make();
    mapper->AutoAdjustSampleDistancesOff();
    mapper->SetImageSampleDistance(static_cast<float>(d));
    Scene scene(mapper, lox, size);
    const vtkSmartPointer<vtkImageData> image = scene.Render();
    const ImageError e = CompareImages(image, reference);
    std::cout << "LOX post " << size << "^2 at image sample distance " << d << ": PSNR " << e.PSNR
              << " dB, max error " << e.MaxError << " (ran at "
              << mapper->GetLastImageSampleDistance() << ")\n";
    WritePNG(image, tempDir + "/InteractiveLox" + std::to_string(d) + ".png");
    failures += Expect(mapper->GetLastImageSampleDistance() == d, "not drawn at the distance set");
    const double bound = d == 2 ? bounds.MinPSNR2 : d == 4 ? bounds.MinPSNR4 : 0.0;
    failures +=
      Expect(e.PSNR >= bound, "a coarse frame is further from the reference than its bound");
  }

  // An opaque sphere cutting the mesh: coarse rays stop at its depth and the
  // upsampling keeps each side of its silhouette to its own rays.
  {
    double b[6];
    lox->GetBounds(b);
    const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]) + 0.2 * (b[3] - b[2]),
      0.5 * (b[4] + b[5]) };
    vtkSmartPointer<vtkImageData> images[2];
    for (int i = 0; i < 2; ++i)
    {
      vtkSmartPointer<vtkActor> sphere = MakeSphereActor(c, 0.22 * lox->GetLength());
      sphere->GetProperty()->SetColor(0.85, 0.85, 0.9);
      vtkSmartPointer<vtkTetVolumeMapper> mapper = make();
      mapper->AutoAdjustSampleDistancesOff();
      mapper->SetImageSampleDistance(i == 0 ? 1.0f : 2.0f);
      Scene scene(mapper, lox, size, sphere);
      images[i] = scene.Render();
    }
    WritePNG(images[1], tempDir + "/InteractiveSphere2.png");
    const ImageError e = CompareImages(images[1], images[0]);
    std::cout << "opaque sphere in LOX post at 2 vs the full frame: PSNR " << e.PSNR
              << " dB, max error " << e.MaxError << "\n";
    failures +=
      Expect(e.PSNR >= bounds.MinPSNRSphere2, "the coarse frame with opaque geometry is off");
  }
  return failures;
}
}
