// Clipping planes (vtkAbstractMapper::AddClippingPlane) in both mappers
// against the exact reference with the same planes, 128x128: each ray's
// interval is cut by the planes, so a tet partly clipped contributes its
// kept part.  Composite and maximum intensity, point and cell scalars, a
// wedge of two planes, the eye outside, inside the mesh and inside the
// clipped-away part, a plane through the eye (its cut faces seen edge-on),
// planes parallel to the rays of a parallel projection, a transformed
// volume (planes are in world coordinates) and opaque geometry: a black
// quad across the view, which for the reference is one more plane.  Both
// mappers are held to the ray caster's bounds (50 dB, 2/255).  More than 6
// planes: one error, and the first 6 are used; planes removed again give
// the unclipped picture.
#include "TetVolumeTestUtilities.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataSet.h"
#include "vtkGPUCellProjectionMapper.h"
#include "vtkGPUTetraRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPointDataToCellData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTetVolumeReference.h"
#include "vtkTransform.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace
{
constexpr int Size = 128;

using MapperFactory = std::function<vtkSmartPointer<vtkUnstructuredGridVolumeMapper>()>;

vtkSmartPointer<vtkPlane> MakePlane(const glm::dvec3& origin, const glm::dvec3& normal)
{
  auto plane = vtkSmartPointer<vtkPlane>::New();
  plane->SetOrigin(origin.x, origin.y, origin.z);
  const glm::dvec3 n = glm::normalize(normal);
  plane->SetNormal(n.x, n.y, n.z);
  return plane;
}

glm::dvec3 Center(vtkDataSet* data)
{
  double c[3];
  data->GetCenter(c);
  return glm::dvec3(c[0], c[1], c[2]);
}

glm::dvec3 Vec(const double* v)
{
  return glm::dvec3(v[0], v[1], v[2]);
}

vtkSmartPointer<vtkImageData> RenderReference(vtkDataSet* data, vtkVolumeProperty* property,
  vtkCamera* camera, vtkMatrix4x4* matrix, vtkPlaneCollection* planes, int blend)
{
  vtkNew<vtkTetVolumeReference> reference;
  reference->SetInputData(data);
  reference->SetProperty(property);
  reference->SetCamera(camera);
  reference->SetVolumeMatrix(matrix);
  reference->SetClippingPlanes(planes);
  reference->SetBlendMode(blend);
  reference->SetSize(Size, Size);
  auto rgb = vtkSmartPointer<vtkImageData>::New();
  if (reference->Render())
  {
    const double black[3] = { 0, 0, 0 };
    vtkTetVolumeReference::CompositeOverBackground(reference->GetOutput(), black, rgb);
  }
  return rgb;
}

struct Scene
{
  std::string Name;
  vtkSmartPointer<vtkDataSet> Data;
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkCamera> Camera;
  vtkSmartPointer<vtkMatrix4x4> Matrix;
  std::vector<vtkSmartPointer<vtkPlane>> Planes;
  int Blend = vtkVolumeMapper::COMPOSITE_BLEND;
  double QuadDistance = 0.0; // > 0: a black quad across the view this far from the eye
};

// The scenes: planes through the mesh's centre, cut at angles to the view.
std::vector<Scene> MakeScenes(const std::string& dir)
{
  std::vector<Scene> scenes;
  vtkSmartPointer<vtkDataSet> lox = tetvolume_test::LoadDataset(dir, "lox");
  vtkSmartPointer<vtkVolumeProperty> loxTF = tetvolume_test::MakeProperty(lox);
  vtkSmartPointer<vtkDataSet> fin = tetvolume_test::LoadDataset(dir, "bluntfin");
  vtkSmartPointer<vtkVolumeProperty> finTF = tetvolume_test::MakeProperty(fin);
  vtkNew<vtkPointDataToCellData> toCells;
  toCells->SetInputData(lox);
  toCells->PassPointDataOff();
  toCells->Update();
  vtkSmartPointer<vtkDataSet> loxCells = toCells->GetOutput();
  auto camera = [](vtkDataSet* data, int kind) {
    auto c = vtkSmartPointer<vtkCamera>::New();
    tetvolume_test::SetCamera(c, data, kind);
    return c;
  };
  const glm::dvec3 lc = Center(lox);
  const glm::dvec3 oblique(0.3, -0.8, 0.5);

  Scene s;
  s.Data = lox;
  s.Property = loxTF;
  s.Name = "lox oblique, one plane";
  s.Camera = camera(lox, tetvolume_test::OBLIQUE);
  s.Planes = { MakePlane(lc, oblique) };
  scenes.push_back(s);

  s.Name = "lox oblique, one plane, maximum intensity";
  s.Blend = vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
  scenes.push_back(s);
  s.Blend = vtkVolumeMapper::COMPOSITE_BLEND;

  s.Name = "lox parallel, wedge of two planes, cell scalars";
  s.Data = loxCells;
  s.Camera = camera(lox, tetvolume_test::PARALLEL);
  s.Planes = { MakePlane(lc, oblique), MakePlane(lc, glm::dvec3(-0.9, 0.1, 0.4)) };
  scenes.push_back(s);
  s.Data = lox;

  // Planes parallel to the rays: the view direction lies in them.
  {
    vtkSmartPointer<vtkCamera> c = camera(lox, tetvolume_test::PARALLEL);
    const glm::dvec3 view = glm::normalize(Vec(c->GetFocalPoint()) - Vec(c->GetPosition()));
    const glm::dvec3 up = glm::normalize(glm::cross(glm::cross(view, Vec(c->GetViewUp())), view));
    s.Name = "lox parallel, planes along the rays";
    s.Camera = c;
    s.Planes = { MakePlane(lc + 0.05 * lox->GetLength() * up, glm::cross(view, up)),
      MakePlane(lc, up + 0.3 * glm::cross(view, up)) };
    scenes.push_back(s);
  }

  // The eye inside the mesh (close-up): a plane beyond the focal point that
  // keeps the eye's side, then one before it that clips the eye's side off.
  {
    vtkSmartPointer<vtkCamera> c = camera(lox, tetvolume_test::CLOSE_UP);
    const glm::dvec3 eye = Vec(c->GetPosition());
    const glm::dvec3 focal = Vec(c->GetFocalPoint());
    const glm::dvec3 toEye = eye - focal;
    const glm::dvec3 tilt = glm::cross(toEye, glm::dvec3(0, 0, 1));
    s.Name = "lox eye inside, kept side";
    s.Camera = c;
    s.Planes = { MakePlane(focal - 0.2 * toEye, toEye + 0.4 * tilt) };
    scenes.push_back(s);
    s.Name = "lox eye inside the clipped-away part";
    s.Planes = { MakePlane(focal + 0.5 * toEye, -toEye + 0.4 * tilt) };
    scenes.push_back(s);
    s.Name = "lox eye inside the clipped-away part, maximum intensity";
    s.Blend = vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
    scenes.push_back(s);
    s.Blend = vtkVolumeMapper::COMPOSITE_BLEND;
  }

  // A plane through the eye: rays near its image line graze it, and the
  // tets it cuts are seen edge-on.
  {
    vtkSmartPointer<vtkCamera> c = camera(fin, tetvolume_test::OBLIQUE);
    const glm::dvec3 eye = Vec(c->GetPosition());
    const glm::dvec3 view = Vec(c->GetFocalPoint()) - eye;
    const glm::dvec3 up = Vec(c->GetViewUp());
    s.Name = "bluntfin plane through the eye";
    s.Data = fin;
    s.Property = finTF;
    s.Camera = c;
    s.Planes = { MakePlane(eye, glm::cross(view, up + 0.37 * glm::cross(view, up))) };
    scenes.push_back(s);
  }

  // Opaque geometry: the quad ends the rays that the planes kept.
  {
    vtkSmartPointer<vtkCamera> c = camera(fin, tetvolume_test::OBLIQUE);
    s.Name = "bluntfin oblique, one plane, opaque quad";
    s.Camera = c;
    s.Planes = { MakePlane(Center(fin), glm::dvec3(0.2, 0.9, -0.3)) };
    s.QuadDistance = c->GetDistance() + 0.1 * fin->GetLength();
    scenes.push_back(s);
    s.QuadDistance = 0.0;
  }

  // A rotated, scaled and mirrored volume: planes stay in world coordinates.
  {
    vtkNew<vtkTransform> transform;
    transform->Translate(lc.x, lc.y, lc.z);
    transform->RotateWXYZ(35, 0.3, -1.0, 0.4);
    transform->Scale(-1.3, 0.7, 1.1);
    transform->Translate(-lc.x, -lc.y, -lc.z);
    s.Name = "lox mirrored volume, two planes";
    s.Data = lox;
    s.Property = loxTF;
    s.Camera = camera(lox, tetvolume_test::OBLIQUE);
    s.Camera->SetClippingRange(0.3 * s.Camera->GetDistance(), 3.0 * lox->GetLength());
    s.Matrix = transform->GetMatrix();
    s.Planes = { MakePlane(lc, oblique), MakePlane(lc + 0.1 * lox->GetLength() * oblique,
                                           glm::dvec3(0.1, 0.2, -1.0)) };
    scenes.push_back(s);
  }
  return scenes;
}

// A black quad facing the camera at `distance` from the eye, larger than the view.
vtkSmartPointer<vtkActor> MakeBlackQuad(vtkCamera* camera, double distance, double half)
{
  const glm::dvec3 eye = Vec(camera->GetPosition());
  const glm::dvec3 view = glm::normalize(Vec(camera->GetFocalPoint()) - eye);
  // The camera's view-up need not be perpendicular to its view.
  const glm::dvec3 right = glm::normalize(glm::cross(view, Vec(camera->GetViewUp())));
  const glm::dvec3 up = glm::cross(right, view);
  const glm::dvec3 c = eye + distance * view;
  const glm::dvec3 o = c - half * right - half * up;
  const glm::dvec3 p1 = c + half * right - half * up;
  const glm::dvec3 p2 = c - half * right + half * up;
  vtkNew<vtkPlaneSource> quad;
  quad->SetOrigin(o.x, o.y, o.z);
  quad->SetPoint1(p1.x, p1.y, p1.z);
  quad->SetPoint2(p2.x, p2.y, p2.z);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(quad->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0, 0, 0);
  actor->GetProperty()->SetSpecular(0);
  return actor;
}

struct ErrorCount
{
  int Errors = 0;
};

void CountError(vtkObject*, unsigned long, void* clientData, void*)
{
  ++static_cast<ErrorCount*>(clientData)->Errors;
}

// Pixels of an RGB image that are not black.
int LitPixels(vtkImageData* image)
{
  vtkUnsignedCharArray* rgb =
    vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  int lit = 0;
  for (vtkIdType i = 0; rgb && i < rgb->GetNumberOfTuples(); ++i)
  {
    lit += rgb->GetComponent(i, 0) + rgb->GetComponent(i, 1) + rgb->GetComponent(i, 2) > 0 ? 1 : 0;
  }
  return lit;
}

// Within the bounds, and the reference is no empty picture (at least 5% lit).
int Check(const std::string& name, vtkImageData* gpu, vtkImageData* ref)
{
  const tetvolume_test::ImageError e = tetvolume_test::CompareImages(gpu, ref);
  const int lit = LitPixels(ref);
  const bool ok = e.PSNR >= 50.0 && e.MaxError <= 2.0 && lit >= Size * Size / 20;
  std::cout << name << ": PSNR " << e.PSNR << " dB, max error " << e.MaxError << "/255, "
            << lit << " pixels lit" << (ok ? "" : "  FAILED") << "\n";
  return ok ? 0 : 1;
}

int TestMapper(const char* mapperName, const MapperFactory& make, const std::vector<Scene>& scenes,
  const std::string& tmp)
{
  int failures = 0;
  for (const Scene& scene : scenes)
  {
    vtkSmartPointer<vtkUnstructuredGridVolumeMapper> mapper = make();
    mapper->SetBlendMode(scene.Blend);
    vtkNew<vtkPlaneCollection> planes;
    for (const auto& plane : scene.Planes)
    {
      mapper->AddClippingPlane(plane);
      planes->AddItem(plane);
    }
    vtkSmartPointer<vtkActor> quad;
    if (scene.QuadDistance > 0.0)
    {
      quad = MakeBlackQuad(scene.Camera, scene.QuadDistance, 4.0 * scene.Data->GetLength());
      const glm::dvec3 eye = Vec(scene.Camera->GetPosition());
      const glm::dvec3 view =
        glm::normalize(Vec(scene.Camera->GetFocalPoint()) - eye);
      planes->AddItem(MakePlane(eye + scene.QuadDistance * view, -view));
    }
    vtkSmartPointer<vtkImageData> gpu = tetvolume_test::RenderWithCamera(
      mapper, scene.Data, scene.Property, Size, scene.Camera, scene.Matrix, quad);
    vtkSmartPointer<vtkImageData> ref =
      RenderReference(scene.Data, scene.Property, scene.Camera, scene.Matrix, planes, scene.Blend);
    const std::string name = std::string(mapperName) + ", " + scene.Name;
    const int failed = Check(name, gpu, ref);
    failures += failed;
    if (failed || std::getenv("TETVOLUME_TEST_WRITE_IMAGES"))
    {
      std::string file = name;
      std::replace_if(
        file.begin(), file.end(), [](char c) { return c == ' ' || c == ','; }, '-');
      tetvolume_test::WritePNG(gpu, tmp + "/clip-" + file + "-gpu.png");
      tetvolume_test::WritePNG(ref, tmp + "/clip-" + file + "-ref.png");
    }
  }

  // Seven planes: one error over two frames, and the picture of the first
  // six; then all removed: the unclipped picture again.
  const Scene& base = scenes.front();
  vtkSmartPointer<vtkUnstructuredGridVolumeMapper> mapper = make();
  vtkNew<vtkPlaneCollection> six;
  const glm::dvec3 c = Center(base.Data);
  const double r = 0.3 * base.Data->GetLength();
  const glm::dvec3 axes[3] = { { 1, 0.1, 0 }, { -0.1, 1, 0.2 }, { 0, -0.2, 1 } };
  for (const glm::dvec3& axis : axes)
  {
    six->AddItem(MakePlane(c - r * glm::normalize(axis), axis));
    six->AddItem(MakePlane(c + r * glm::normalize(axis), -axis));
  }
  for (int i = 0; i < 6; ++i)
  {
    mapper->AddClippingPlane(six->GetItem(i));
  }
  mapper->AddClippingPlane(MakePlane(c, glm::dvec3(0, 0, 1)));
  ErrorCount count;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(CountError);
  cb->SetClientData(&count);
  mapper->AddObserver(vtkCommand::ErrorEvent, cb);
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->SetSize(Size, Size);
  vtkNew<vtkRenderer> ren;
  window->AddRenderer(ren);
  mapper->SetInputDataObject(base.Data);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(base.Property);
  ren->AddVolume(volume);
  ren->GetActiveCamera()->DeepCopy(base.Camera);
  window->Render();
  window->Render();
  vtkSmartPointer<vtkImageData> seven = tetvolume_test::GrabWindow(window);
  vtkSmartPointer<vtkImageData> ref =
    RenderReference(base.Data, base.Property, base.Camera, nullptr, six, 0);
  const std::string name = std::string(mapperName) + ", seven planes";
  failures += Check(name + " (the first six used)", seven, ref);
  std::cout << name << ": " << count.Errors << " error(s)"
            << (count.Errors == 1 ? "" : "  FAILED (expected 1)") << "\n";
  failures += count.Errors == 1 ? 0 : 1;
  mapper->RemoveAllClippingPlanes();
  window->Render();
  vtkSmartPointer<vtkImageData> none = tetvolume_test::GrabWindow(window);
  failures += Check(name + " removed", none,
    RenderReference(base.Data, base.Property, base.Camera, nullptr, nullptr, 0));
  failures += count.Errors == 1 ? 0 : 1;
  return failures;
}
} // namespace

int TestGPUClippingPlanes(int argc, char* argv[])
{
  const std::string dir = tetvolume_test::DataDirectory(argc, argv);
  const std::string tmp = tetvolume_test::TempDirectory(argc, argv);
  const std::vector<Scene> scenes = MakeScenes(dir);
  int failures = TestMapper("ray caster", [] {
    auto m = vtkSmartPointer<vtkGPUTetraRayCastMapper>::New();
    m->SetOpacityThreshold(1.0); // the reference does not terminate early
    return m;
  }, scenes, tmp);
  failures += TestMapper("cell projection",
    [] { return vtkSmartPointer<vtkGPUCellProjectionMapper>::New(); }, scenes, tmp);
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
