// The life in a scene both mappers' tests share (TetVolumeTestUtilities.h,
// CheckLifecycle): two render windows (each with its own mapper, and one
// mapper moved between them), resizing, removing and re-adding the volume,
// ReleaseGraphicsResources, a camera inside the mesh in both windows, a
// multisampled window and one of two viewports, with opaque geometry.  After
// each step the picture is checked against the exact reference.
#include "TetVolumeTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTetVolumeMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <iostream>

namespace
{
struct View
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolume> Volume;
};

void SetUp(View& v, vtkTetVolumeMapper* mapper, vtkDataSet* data, vtkVolumeProperty* p,
  int w, int h)
{
  v.Window->SetMultiSamples(0);
  v.Window->SetOffScreenRendering(1);
  v.Window->SetSize(w, h);
  v.Window->AddRenderer(v.Renderer);
  v.Volume->SetMapper(mapper);
  v.Volume->SetProperty(p);
  v.Renderer->AddVolume(v.Volume);
  tetvolume_test::SetCamera(v.Renderer->GetActiveCamera(), data, tetvolume_test::OBLIQUE);
}

int Check(const char* what, View& v, vtkDataSet* data, vtkVolumeProperty* p,
  int camera = tetvolume_test::OBLIQUE)
{
  v.Window->Render();
  int* size = v.Window->GetSize();
  vtkSmartPointer<vtkImageData> image = tetvolume_test::GrabWindow(v.Window);
  vtkSmartPointer<vtkImageData> ref =
    tetvolume_test::RenderReference(data, p, camera, size[0], size[1]);
  const tetvolume_test::ImageError e = tetvolume_test::CompareImages(image, ref);
  // A black picture would match a black reference: the reference must show something.
  vtkNew<vtkImageData> black;
  black->DeepCopy(ref);
  black->GetPointData()->GetScalars()->Fill(0.0);
  const double shown = tetvolume_test::CompareImages(ref, black).RMSE;
  std::cout << what << " (" << size[0] << "x" << size[1] << "): PSNR " << e.PSNR
            << " dB, max error " << e.MaxError << " (reference RMS " << shown << ")\n";
  if (e.PSNR < 50.0 || e.MaxError > 16.0 || !(shown > 1.0))
  {
    std::cerr << "FAILED: " << what << "\n";
    return 1;
  }
  return 0;
}

// Adds an opaque sphere in front of the middle of the mesh and checks that
// it hides the volume behind it: the image must match the same scene
// rendered single-sampled, but for the sphere's antialiased rim.
int CheckSphere(const char* what, View& v, vtkDataSet* data)
{
  double c[3];
  data->GetCenter(c);
  vtkSmartPointer<vtkActor> actor = tetvolume_test::MakeSphereActor(c, 0.15 * data->GetLength());
  v.Renderer->AddActor(actor);
  v.Window->Render();
  vtkSmartPointer<vtkImageData> multi = tetvolume_test::GrabWindow(v.Window);
  const int samples = v.Window->GetMultiSamples();
  v.Window->SetMultiSamples(0);
  v.Window->Render();
  vtkSmartPointer<vtkImageData> single = tetvolume_test::GrabWindow(v.Window);
  v.Window->SetMultiSamples(samples);
  v.Renderer->RemoveActor(actor);
  const tetvolume_test::ImageError e = tetvolume_test::CompareImages(multi, single);
  std::cout << what << ": PSNR " << e.PSNR << " dB against single-sampled\n";
  if (e.PSNR < 30.0)
  {
    std::cerr << "FAILED: " << what << "\n";
    return 1;
  }
  return 0;
}
}

namespace tetvolume_test
{
int CheckLifecycle(const std::string& dataDir,
  const std::function<vtkSmartPointer<vtkTetVolumeMapper>()>& make,
  const std::function<int(vtkTetVolumeMapper*, const std::function<int(const char*)>&)>& more)
{
  vtkSmartPointer<vtkDataSet> data = LoadDataset(dataDir, "post");
  vtkSmartPointer<vtkVolumeProperty> property = MakeProperty(data);
  int failures = 0;

  vtkSmartPointer<vtkTetVolumeMapper> first = make();
  vtkSmartPointer<vtkTetVolumeMapper> second = make();
  for (vtkTetVolumeMapper* m : { first.Get(), second.Get() })
  {
    m->SetInputDataObject(data);
  }
  View a, b;
  SetUp(a, first, data, property, 96, 96);
  SetUp(b, second, data, property, 80, 64);
  failures += Check("window A", a, data, property);
  failures += Check("window B", b, data, property);
  failures += Check("window A again", a, data, property);

  a.Window->SetSize(120, 90);
  failures += Check("window A resized", a, data, property);

  a.Renderer->RemoveVolume(a.Volume);
  a.Window->Render();
  a.Renderer->AddVolume(a.Volume);
  failures += Check("volume removed and re-added", a, data, property);

  first->ReleaseGraphicsResources(a.Window);
  failures += Check("after ReleaseGraphicsResources", a, data, property);

  // One mapper moving between the two windows.
  b.Volume->SetMapper(first);
  failures += Check("mapper moved to window B", b, data, property);
  failures += Check("mapper back in window A", a, data, property);

  // The mapper's own steps, in window A.
  if (more)
  {
    failures += more(first, [&](const char* what) { return Check(what, a, data, property); });
  }

  // The camera inside the mesh, in both windows, each with its own mapper.
  for (View* v : { &a, &b })
  {
    tetvolume_test::SetCamera(v->Renderer->GetActiveCamera(), data, tetvolume_test::CLOSE_UP);
  }
  b.Volume->SetMapper(second);
  failures += Check("inside, window A", a, data, property, tetvolume_test::CLOSE_UP);
  failures += Check("inside, window B", b, data, property, tetvolume_test::CLOSE_UP);

  // Releasing one window's resources leaves the other window drawing.  (Not
  // vtkRenderWindow::ReleaseGraphicsResources: VTK 9.1's offscreen windows
  // cannot render after it, whatever they show.)
  first->ReleaseGraphicsResources(a.Window);
  second->ReleaseGraphicsResources(a.Window);
  failures += Check("window B after window A's release", b, data, property,
    tetvolume_test::CLOSE_UP);
  failures += Check("window A after its release", a, data, property, tetvolume_test::CLOSE_UP);

  // VTK's default window is multisampled (its depth cannot be copied, only
  // resolved): the volume must still show, and opaque geometry still cut it.
  {
    View msaa;
    vtkSmartPointer<vtkTetVolumeMapper> mapper = make();
    mapper->SetInputDataObject(data);
    SetUp(msaa, mapper, data, property, 96, 96);
    msaa.Window->SetMultiSamples(8);
    failures += Check("multisampled window", msaa, data, property);
    failures += CheckSphere("multisampled window, opaque sphere", msaa, data);
    // The same in the right half of a window (the renderer's scissor box
    // must not clip the depth resolve).
    View half;
    vtkSmartPointer<vtkTetVolumeMapper> halfMapper = make();
    halfMapper->SetInputDataObject(data);
    SetUp(half, halfMapper, data, property, 192, 96);
    half.Renderer->SetViewport(0.5, 0.0, 1.0, 1.0);
    vtkNew<vtkRenderer> left;
    left->SetViewport(0.0, 0.0, 0.5, 1.0);
    half.Window->AddRenderer(left);
    half.Window->SetMultiSamples(8);
    failures += CheckSphere("multisampled window, right viewport, opaque sphere", half, data);
  }
  return failures;
}
}
