// Shading (vtkVolumeProperty::ShadeOn) in both mappers against the exact
// reference, which lights each tet's segments with its constant gradient
// (vtkTetVolumeReference): Blunt Fin with the renderer's headlight, LOX post
// under a light kit with strong specular highlights and a close-up whose
// near plane cuts the mesh, LOX post rotated and scaled non-uniformly (the
// normals follow the volume's matrix), SPX in parallel projection with a
// coloured scene light and one-sided lighting, Blunt Fin with the eye inside
// and every light switched off (ambient only), LOX post cut open by a
// clipping plane under a light kit.  Bounds: the ray caster's
// (PSNR >= 50 dB, no channel off by more than 2/255), for both mappers.
// Where shading does not apply the picture is the unshaded one to the bit:
// maximum intensity, and cell scalars (no gradient inside a tet).  And the
// README's gallery picture, Blunt Fin's density layers unshaded and shaded
// under a light kit,
// drawn by each mapper against one reviewed baseline.
#include "TetVolumeTestUtilities.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkGPUCellProjectionMapper.h"
#include "vtkGPUTetraRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkPointDataToCellData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTetVolumeReference.h"
#include "vtkTransform.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>

namespace
{
enum Lights
{
  HEADLIGHT,
  LIGHT_KIT,
  COLORED_SCENE_LIGHT,
  ALL_OFF
};

struct Scene
{
  std::string Name;
  vtkSmartPointer<vtkDataSet> Data;
  vtkSmartPointer<vtkVolumeProperty> Property;
  int Camera = tetvolume_test::OBLIQUE;
  Lights Light = HEADLIGHT;
  bool TwoSided = true;
  vtkSmartPointer<vtkMatrix4x4> Matrix;
  int BlendMode = 0;
  bool EyeInside = false;
  vtkSmartPointer<vtkPlane> Clip; // with clipping planes too
};

// The scene with a mapper, and its exact reference with the lights the
// renderer ended up with (RGB on black).
void RenderScene(const Scene& scene, vtkUnstructuredGridVolumeMapper* mapper, int size,
  vtkSmartPointer<vtkImageData>& rendered, vtkSmartPointer<vtkImageData>& reference)
{
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->SetSize(size, size);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0, 0, 0);
  ren->SetTwoSidedLighting(scene.TwoSided);
  window->AddRenderer(ren);
  if (scene.Light == LIGHT_KIT)
  {
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(ren);
  }
  else if (scene.Light == COLORED_SCENE_LIGHT)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    const double* b = scene.Data->GetBounds();
    light->SetPosition(b[0] - 3.0 * (b[1] - b[0]), b[3] + (b[3] - b[2]), b[5]);
    light->SetFocalPoint(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
    light->SetDiffuseColor(1.0, 0.55, 0.3);
    light->SetSpecularColor(0.4, 0.6, 1.0);
    light->SetIntensity(0.9);
    ren->AddLight(light);
  }
  else if (scene.Light == ALL_OFF)
  {
    vtkNew<vtkLight> light;
    light->SwitchOff();
    ren->AddLight(light);
    ren->AutomaticLightCreationOff();
  }
  mapper->SetInputDataObject(scene.Data);
  mapper->SetBlendMode(scene.BlendMode);
  vtkNew<vtkPlaneCollection> planes;
  if (scene.Clip)
  {
    planes->AddItem(scene.Clip);
    mapper->SetClippingPlanes(planes);
  }
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(scene.Property);
  volume->SetUserMatrix(scene.Matrix);
  ren->AddVolume(volume);
  vtkCamera* camera = ren->GetActiveCamera();
  tetvolume_test::SetCamera(camera, scene.Data, scene.Camera);
  if (scene.EyeInside)
  {
    double c[3];
    scene.Data->GetCenter(c);
    const double* b = scene.Data->GetBounds();
    camera->SetPosition(c[0] + 0.02 * (b[1] - b[0]), c[1], c[2] + 0.01 * (b[5] - b[4]));
    camera->SetFocalPoint(b[1], b[3], c[2]);
    camera->SetClippingRange(1e-3 * scene.Data->GetLength(), 2.0 * scene.Data->GetLength());
  }
  window->Render();
  rendered = tetvolume_test::GrabWindow(window);

  vtkNew<vtkTetVolumeReference> exact;
  exact->SetInputData(scene.Data);
  exact->SetProperty(scene.Property);
  exact->SetCamera(camera);
  exact->SetVolumeMatrix(volume->GetMatrix());
  exact->SetLights(ren->GetLights());
  exact->SetTwoSidedLighting(scene.TwoSided);
  exact->SetBlendMode(scene.BlendMode);
  exact->SetClippingPlanes(scene.Clip ? planes.Get() : nullptr);
  exact->SetSize(size, size);
  reference = vtkSmartPointer<vtkImageData>::New();
  if (exact->Render())
  {
    const double black[3] = { 0, 0, 0 };
    vtkTetVolumeReference::CompositeOverBackground(exact->GetOutput(), black, reference);
  }
}

vtkSmartPointer<vtkVolumeProperty> ShadedProperty(
  vtkDataSet* data, double ambient, double diffuse, double specular, double power)
{
  vtkSmartPointer<vtkVolumeProperty> p = tetvolume_test::MakeProperty(data);
  p->ShadeOn();
  p->SetAmbient(ambient);
  p->SetDiffuse(diffuse);
  p->SetSpecular(specular);
  p->SetSpecularPower(power);
  return p;
}

// Blunt Fin's density as three thin, nearly opaque layers (0.55, 1.6, 3.0)
// on a cool-to-warm map: surfaces whose shape shading brings out.
vtkSmartPointer<vtkVolumeProperty> LayeredProperty(vtkDataSet* data, bool shade)
{
  double r[2];
  data->GetPointData()->GetScalars()->GetRange(r);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(r[0], 0.23, 0.30, 0.75);
  color->AddRGBPoint(0.89, 0.86, 0.86, 0.86);
  color->AddRGBPoint(r[1], 0.70, 0.02, 0.15);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(r[0], 0.0);
  for (double peak : { 0.55, 1.6, 3.0 })
  {
    opacity->AddPoint(peak - 0.1, 0.0);
    opacity->AddPoint(peak, 1.0);
    opacity->AddPoint(peak + 0.1, 0.0);
  }
  opacity->AddPoint(r[1], 0.0);
  auto p = vtkSmartPointer<vtkVolumeProperty>::New();
  p->SetColor(color);
  p->SetScalarOpacity(opacity);
  p->SetScalarOpacityUnitDistance(data->GetLength() / 150.0);
  p->SetShade(shade);
  p->SetAmbient(0.3);
  p->SetDiffuse(1.0);
  p->SetSpecular(0.6);
  p->SetSpecularPower(30.0);
  return p;
}
} // anonymous namespace

int TestTetVolumeShading(int argc, char* argv[])
{
  const std::string dir = tetvolume_test::DataDirectory(argc, argv);
  const std::string tmp = tetvolume_test::TempDirectory(argc, argv);
  const int size = 128;
  vtkSmartPointer<vtkDataSet> fin = tetvolume_test::LoadDataset(dir, "bluntfin");
  vtkSmartPointer<vtkDataSet> lox = tetvolume_test::LoadDataset(dir, "lox");
  vtkSmartPointer<vtkDataSet> spx = tetvolume_test::LoadDataset(dir, "spx");

  std::vector<Scene> scenes;
  {
    Scene s;
    s.Name = "bluntfin headlight";
    s.Data = fin;
    s.Property = ShadedProperty(fin, 0.1, 0.7, 0.2, 10.0);
    scenes.push_back(s);
  }
  {
    Scene s;
    s.Name = "lox light kit closeup";
    s.Data = lox;
    s.Property = ShadedProperty(lox, 0.2, 0.6, 0.6, 40.0);
    s.Camera = tetvolume_test::CLOSE_UP;
    s.Light = LIGHT_KIT;
    scenes.push_back(s);
  }
  {
    Scene s;
    s.Name = "lox transformed volume";
    s.Data = lox;
    s.Property = ShadedProperty(lox, 0.1, 0.8, 0.4, 20.0);
    double c[3];
    lox->GetCenter(c);
    vtkNew<vtkTransform> t;
    t->Translate(c);
    t->RotateWXYZ(35, 0.3, -1.0, 0.4);
    t->Scale(1.3, 0.5, 1.1);
    t->Translate(-c[0], -c[1], -c[2]);
    s.Matrix = vtkSmartPointer<vtkMatrix4x4>::New();
    s.Matrix->DeepCopy(t->GetMatrix());
    scenes.push_back(s);
  }
  {
    Scene s;
    s.Name = "spx parallel coloured light one-sided";
    s.Data = spx;
    s.Property = ShadedProperty(spx, 0.15, 0.9, 0.5, 8.0);
    s.Camera = tetvolume_test::PARALLEL;
    s.Light = COLORED_SCENE_LIGHT;
    s.TwoSided = false;
    scenes.push_back(s);
  }
  {
    Scene s;
    s.Name = "lox light kit cut open by a plane";
    s.Data = lox;
    s.Property = ShadedProperty(lox, 0.2, 0.8, 0.5, 20.0);
    s.Light = LIGHT_KIT;
    double c[3];
    lox->GetCenter(c);
    s.Clip = vtkSmartPointer<vtkPlane>::New();
    s.Clip->SetOrigin(c);
    s.Clip->SetNormal(-0.3, 1.0, 0.2);
    scenes.push_back(s);
  }
  {
    Scene s;
    s.Name = "bluntfin eye inside lights off";
    s.Data = fin;
    s.Property = ShadedProperty(fin, 0.4, 0.7, 0.2, 10.0);
    s.Light = ALL_OFF;
    s.EyeInside = true;
    scenes.push_back(s);
  }

  int failures = 0;
  const std::function<vtkSmartPointer<vtkUnstructuredGridVolumeMapper>()> makers[2] = {
    [] { return vtkSmartPointer<vtkGPUTetraRayCastMapper>::New(); },
    [] { return vtkSmartPointer<vtkGPUCellProjectionMapper>::New(); }
  };
  const char* mapperNames[2] = { "ray caster", "cell projection" };
  for (const Scene& scene : scenes)
  {
    for (int m = 0; m < 2; ++m)
    {
      vtkSmartPointer<vtkImageData> gpu, ref;
      RenderScene(scene, makers[m](), size, gpu, ref);
      const tetvolume_test::ImageError e = tetvolume_test::CompareImages(gpu, ref);
      const bool ok = e.PSNR >= 50.0 && e.MaxError <= 2.0;
      std::cout << mapperNames[m] << ", " << scene.Name << ": PSNR " << e.PSNR << " dB, max error "
                << e.MaxError << "/255" << (ok ? "" : "  FAILED") << "\n";
      if (!ok)
      {
        ++failures;
        std::string base = tmp + "/shading-" + std::to_string(m) + "-" + scene.Name;
        for (char& c : base)
        {
          c = c == ' ' ? '-' : c;
        }
        tetvolume_test::WritePNG(gpu, base + "-gpu.png");
        tetvolume_test::WritePNG(ref, base + "-ref.png");
      }
    }
  }

  // Shading on where it does not apply: the unshaded picture, to the bit.
  {
    vtkNew<vtkPointDataToCellData> toCells;
    toCells->SetInputData(fin);
    toCells->Update();
    vtkSmartPointer<vtkDataSet> cells = toCells->GetOutput();
    cells->GetPointData()->SetScalars(nullptr);
    struct Case
    {
      const char* Name;
      vtkDataSet* Data;
      int Blend;
    };
    const Case cases[] = { { "maximum intensity", fin, 1 }, { "cell scalars", cells, 0 } };
    for (const Case& c : cases)
    {
      for (int m = 0; m < 2; ++m)
      {
        Scene s;
        s.Data = c.Data;
        s.BlendMode = c.Blend;
        s.Property = ShadedProperty(c.Data, 0.1, 0.7, 0.2, 10.0);
        vtkSmartPointer<vtkImageData> shaded, plain, ref;
        RenderScene(s, makers[m](), size, shaded, ref);
        s.Property->ShadeOff();
        RenderScene(s, makers[m](), size, plain, ref);
        const tetvolume_test::ImageError e = tetvolume_test::CompareImages(shaded, plain);
        const bool ok = e.MaxError == 0.0;
        std::cout << mapperNames[m] << ", shade on with " << c.Name << ": max difference "
                  << e.MaxError << "/255 to unshaded" << (ok ? "" : "  FAILED") << "\n";
        failures += ok ? 0 : 1;
      }
    }
  }

  // The gallery: Blunt Fin unshaded (left) and shaded (right).
  for (int m = 0; m < 2; ++m)
  {
    vtkNew<vtkRenderWindow> window;
    window->SetMultiSamples(0);
    window->SetOffScreenRendering(1);
    window->SetSize(640, 320);
    vtkSmartPointer<vtkVolumeProperty> properties[2] = { LayeredProperty(fin, false),
      LayeredProperty(fin, true) };
    for (int v = 0; v < 2; ++v)
    {
      vtkNew<vtkRenderer> ren;
      ren->SetViewport(0.5 * v, 0.0, 0.5 * (v + 1), 1.0);
      ren->SetBackground(0.08, 0.08, 0.1);
      vtkNew<vtkLightKit> kit;
      kit->AddLightsToRenderer(ren);
      window->AddRenderer(ren);
      vtkSmartPointer<vtkUnstructuredGridVolumeMapper> mapper = makers[m]();
      mapper->SetInputDataObject(fin);
      vtkNew<vtkVolume> volume;
      volume->SetMapper(mapper);
      volume->SetProperty(properties[v]);
      ren->AddVolume(volume);
      tetvolume_test::SetCamera(ren->GetActiveCamera(), fin, tetvolume_test::OBLIQUE);
      ren->GetActiveCamera()->Zoom(1.3);
      ren->ResetCameraClippingRange();
    }
    window->Render();
    std::cout << mapperNames[m] << ", gallery: ";
    if (!tetvolume_test::MatchesBaseline(window, argc, argv, 45.0, 4.0))
    {
      ++failures;
    }
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
