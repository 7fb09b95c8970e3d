// vtkTetHeadlessRenderWindow: what vtkRenderWindow::New() gives (the
// headless window when DISPLAY is unset or TETVOLUME_HEADLESS names a
// platform, on that platform), and the window's life: resizing, MSAA, two
// windows in turn, Finalize and rendering again, the ray caster against the
// exact reference in it, and one clear error when a platform cannot work.
#include "TetVolumeTestUtilities.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkGPUTetraRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTetHeadlessRenderWindow.h"
#include "vtkPointData.h"
#include "vtkRendererCollection.h"
#include "vtkVolumeProperty.h"
#include "vtkDataSet.h"
#include "vtkUnsignedCharArray.h"

#include <cstdlib>
#include <cstring>
#include <strings.h>
#include <iostream>
#include <string>

namespace
{
int failures = 0;

void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}

// A sphere on grey: its silhouette shows what MSAA does.
void AddScene(vtkRenderWindow* window, double radius)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.2, 0.2, 0.2);
  const double centre[3] = { 0, 0, 0 };
  renderer->AddActor(tetvolume_test::MakeSphereActor(centre, radius));
  window->AddRenderer(renderer);
  renderer->ResetCamera();
}

vtkSmartPointer<vtkImageData> Draw(vtkRenderWindow* window)
{
  window->Render();
  return tetvolume_test::GrabWindow(window);
}

// Pixels that differ between two RGB images of one size.
int DifferentPixels(vtkImageData* a, vtkImageData* b)
{
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  int count = 0;
  for (vtkIdType i = 0; i < pa->GetNumberOfTuples(); ++i)
  {
    count += std::memcmp(pa->GetPointer(3 * i), pb->GetPointer(3 * i), 3) != 0;
  }
  return count;
}

bool SameSize(vtkImageData* image, int w, int h)
{
  const int* d = image->GetDimensions();
  return d[0] == w && d[1] == h;
}

bool Identical(vtkImageData* a, vtkImageData* b)
{
  const int* d = b->GetDimensions();
  return SameSize(a, d[0], d[1]) && DifferentPixels(a, b) == 0;
}

// The platform TETVOLUME_HEADLESS asks for, as GetActivePlatformName says it.
std::string ExpectedPlatform()
{
  const char* mode = std::getenv("TETVOLUME_HEADLESS");
  if (mode && !strcasecmp(mode, "osmesa"))
  {
    return "OSMesa";
  }
  if (mode && !strcasecmp(mode, "egl"))
  {
    return "EGL";
  }
  return "";
}
}

int TestTetHeadlessRenderWindow(int argc, char* argv[])
{
  const std::string expected = ExpectedPlatform();
  const char* display = std::getenv("DISPLAY");
  const bool headless = !display || !*display || !expected.empty();

  // What plain VTK code gets.
  vtkNew<vtkRenderWindow> plain;
  auto* window = vtkTetHeadlessRenderWindow::SafeDownCast(plain);
  Check(headless == (window != nullptr),
    std::string("vtkRenderWindow::New() gave a ") + plain->GetClassName());
  vtkSmartPointer<vtkTetHeadlessRenderWindow> own = window;
  if (!own)
  {
    own = vtkSmartPointer<vtkTetHeadlessRenderWindow>::New(); // under X: chosen explicitly
  }
  own->SetMultiSamples(0);
  own->SetSize(160, 120);
  AddScene(own, 1.0);
  vtkSmartPointer<vtkImageData> first = Draw(own);
  const std::string active = own->GetActivePlatformName();
  std::cout << "headless window on " << active << "\n";
  Check(!active.empty(), std::string("no context: ") + own->GetPlatformError());
  Check(active.compare(0, expected.size(), expected) == 0,
    "TETVOLUME_HEADLESS asked for " + expected + ", got " + active);
  Check(own->GetOffScreenRendering() && own->GetUseOffScreenBuffers(), "not offscreen");
  own->SetOffScreenRendering(0); // no screen: stays on offscreen buffers
  Check(own->GetUseOffScreenBuffers(), "offscreen buffers turned off");

  // The sphere is there, on the background.
  vtkSmartPointer<vtkImageData> background;
  {
    vtkNew<vtkTetHeadlessRenderWindow> bg;
    bg->SetMultiSamples(0);
    bg->SetSize(160, 120);
    AddScene(bg, 1.0);
    bg->GetRenderers()->GetFirstRenderer()->RemoveAllViewProps();
    background = Draw(bg);
  }
  const int sphere = DifferentPixels(first, background);
  Check(sphere > 2000 && sphere < 160 * 120 / 2, "sphere covers " + std::to_string(sphere) + " pixels");

  // Resizing, and back: the same picture to the bit.
  own->SetSize(200, 150);
  Check(SameSize(Draw(own), 200, 150), "resize to 200x150");
  own->SetSize(160, 120);
  Check(Identical(Draw(own), first), "back at 160x120, the picture changed");

  // Multisampling smooths the silhouette only.
  own->SetMultiSamples(8);
  vtkSmartPointer<vtkImageData> msaa = Draw(own);
  const int smoothed = DifferentPixels(msaa, first);
  Check(smoothed > 50 && smoothed < sphere / 4,
    "8x MSAA changed " + std::to_string(smoothed) + " pixels");
  own->SetMultiSamples(0);
  Check(Identical(Draw(own), first), "MSAA off again, the picture changed");

  // Two windows in turn, each keeping its picture.
  vtkNew<vtkTetHeadlessRenderWindow> second;
  second->SetMultiSamples(0);
  second->SetSize(100, 100);
  AddScene(second, 0.5);
  vtkSmartPointer<vtkImageData> other = Draw(second);
  for (int i = 0; i < 3; ++i)
  {
    Check(Identical(Draw(own), first), "first window, turn " + std::to_string(i));
    Check(Identical(Draw(second), other), "second window, turn " + std::to_string(i));
  }

  // Finalize ends the context; the next render makes a new one.
  own->Finalize();
  Check(own->GetActivePlatformName()[0] == '\0', "context left after Finalize");
  Check(Identical(Draw(own), first), "rendered again after Finalize");
  second->Finalize();
  Check(Identical(Draw(second), other), "second window rendered again after Finalize");

  // A TetVolume mapper in it, against the exact reference.
  {
    const std::string dir = tetvolume_test::DataDirectory(argc, argv);
    auto data = tetvolume_test::LoadDataset(dir, "spx");
    auto property = tetvolume_test::MakeProperty(data);
    vtkNew<vtkGPUTetraRayCastMapper> mapper;
    mapper->SetOpacityThreshold(1.0);
    vtkNew<vtkTetHeadlessRenderWindow> volumeWindow;
    volumeWindow->SetMultiSamples(0);
    auto image = tetvolume_test::RenderWithMapper(
      mapper, data, property, tetvolume_test::OBLIQUE, 96, 96, volumeWindow);
    auto reference =
      tetvolume_test::RenderReference(data, property, tetvolume_test::OBLIQUE, 96, 96);
    const tetvolume_test::ImageError e = tetvolume_test::CompareImages(image, reference);
    std::cout << "ray caster on SPX against the reference: " << e.PSNR << " dB, worst "
              << e.MaxError << "/255\n";
    Check(e.PSNR >= 50.0 && e.MaxError <= 2.0, "ray caster against the exact reference");
  }

  // A platform that cannot work here: no picture, no crash, one error that
  // says what to do.  OSMesa cannot work without its preload; in the
  // OSMesa run, EGL is left alone (the preloaded libOSMesa takes GL calls).
  if (expected != "OSMesa")
  {
    vtkNew<vtkTetHeadlessRenderWindow> failing;
    failing->SetPlatformToOSMesa();
    int errors = 0;
    vtkNew<vtkCallbackCommand> count;
    count->SetClientData(&errors);
    count->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
    failing->AddObserver(vtkCommand::ErrorEvent, count);
    failing->SetSize(64, 64);
    AddScene(failing, 1.0);
    failing->Render();
    failing->Render();
    const std::string error = failing->GetPlatformError();
    std::cout << "OSMesa without its preload: " << error << "\n";
    Check(errors == 1, "errors for a platform that cannot work: " + std::to_string(errors));
    Check(!failing->SupportsOpenGL(), "SupportsOpenGL without a context");
    Check(error.find("OSMesa") != std::string::npos && error.find("install") != std::string::npos,
      "the error says what failed and what to install");
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
