#include "TetVolumeTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtk_glew.h"
#include "vtkCommand.h"
#include "vtkCallbackCommand.h"
#include "vtkCellType.h"
#include "vtkPoints.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTetBufferTexture.h"
#include "vtkTetMesh.h"
#include "vtkTetMeshBuffers.h"
#include "vtkTetVolumeMapper.h"
#include "vtkSphereSource.h"
#include "vtkProperty.h"
#include "vtkPolyDataMapper.h"
#include "vtkPointDataToCellData.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStructuredGrid.h"
#include "vtkTetVolumeReference.h"
#include "vtkTransform.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridReader.h"
#include "vtkUnstructuredGridVolumeMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>

namespace tetvolume_test
{
//------------------------------------------------------------------------------
std::string DataDirectory(int argc, char* argv[])
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-D") == 0)
    {
      return argv[i + 1];
    }
  }
#ifdef TETVOLUME_DATA_DIR
  return TETVOLUME_DATA_DIR;
#else
  return "Data";
#endif
}

std::string TempDirectory(int argc, char* argv[])
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-T") == 0)
    {
      return argv[i + 1];
    }
  }
  return ".";
}

std::string BaselinePath(int argc, char* argv[])
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-V") == 0)
    {
      return argv[i + 1];
    }
  }
  return "";
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> GrabWindow(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

//------------------------------------------------------------------------------
bool MatchesBaseline(
  vtkRenderWindow* window, int argc, char* argv[], double minPSNR, double maxError)
{
  vtkSmartPointer<vtkImageData> image = GrabWindow(window);
  const std::string baseline = BaselinePath(argc, argv);
  std::string name = baseline.substr(baseline.find_last_of('/') + 1);
  if (name.empty())
  {
    name = "unnamed.png";
  }
  const std::string written = TempDirectory(argc, argv) + "/" + name;
  if (baseline.empty() || !std::ifstream(baseline).good())
  {
    WritePNG(image, written);
    std::cerr << "FAILED: no baseline " << baseline << "; the image is in " << written
              << " (look at it before committing it as the baseline)\n";
    return false;
  }
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline.c_str());
  reader->Update();
  const ImageError e = CompareImages(image, reader->GetOutput());
  std::cout << "baseline " << name << ": PSNR " << e.PSNR << " dB, max error " << e.MaxError
            << "/255\n";
  if (e.PSNR < minPSNR || e.MaxError > maxError)
  {
    WritePNG(image, written);
    std::cerr << "FAILED: image differs from " << baseline << " (PSNR " << e.PSNR
              << " dB < " << minPSNR << " or max error " << e.MaxError << " > " << maxError
              << "); the image is in " << written << "\n";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
namespace
{
vtkSmartPointer<vtkDataSet> ReadPLOT3D(
  const std::string& dir, const char* xyz, const char* q, int function)
{
  vtkNew<vtkMultiBlockPLOT3DReader> reader;
  reader->AutoDetectFormatOn();
  reader->SetXYZFileName((dir + "/" + xyz).c_str());
  reader->SetQFileName((dir + "/" + q).c_str());
  reader->SetScalarFunctionNumber(function);
  reader->Update();
  vtkDataSet* block = vtkDataSet::SafeDownCast(reader->GetOutput()->GetBlock(0));
  vtkNew<vtkDataSetTriangleFilter> split;
  split->SetInputData(block);
  split->TetrahedraOnlyOn();
  split->Update();
  vtkSmartPointer<vtkDataSet> out = split->GetOutput();
  return out;
}

vtkSmartPointer<vtkDataSet> ReadLegacy(const std::string& path)
{
  vtkNew<vtkUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkDataSet> out = reader->GetOutput();
  return out;
}
}

vtkSmartPointer<vtkDataSet> LoadDataset(const std::string& dataDir, const std::string& name)
{
  vtkSmartPointer<vtkDataSet> data;
  if (name == "lox")
  {
    data = ReadPLOT3D(dataDir, "lox-post/postxyz.bin", "lox-post/postq.bin", 153);
  }
  else if (name == "bluntfin")
  {
    data = ReadPLOT3D(dataDir, "blunt-fin/bluntfinxyz.bin", "blunt-fin/bluntfinq.bin", 100);
  }
  else if (name == "spx")
  {
    data = ReadLegacy(dataDir + "/spx/spx.vtk");
  }
  else if (name == "post")
  {
    data = ReadLegacy(dataDir + "/small/post.vtk");
  }
  else if (name == "tetra")
  {
    data = ReadLegacy(dataDir + "/small/tetraMesh.vtk");
  }
  if (data && !data->GetPointData()->GetScalars() &&
    data->GetPointData()->GetNumberOfArrays() > 0)
  {
    data->GetPointData()->SetActiveScalars(data->GetPointData()->GetArrayName(0));
  }
  return data;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkVolumeProperty> MakeProperty(
  vtkDataSet* data, bool opacityNodesOnColor, double unitScale)
{
  double range[2] = { 0, 1 };
  if (data->GetPointData()->GetScalars())
  {
    data->GetPointData()->GetScalars()->GetRange(range);
  }
  const double lo = range[0];
  const double span = range[1] > range[0] ? range[1] - range[0] : 1.0;
  auto at = [&](double f) { return lo + f * span; };

  vtkNew<vtkColorTransferFunction> color;
  const double map[5][4] = { { 0.0, 0.05, 0.15, 0.6 }, { 0.25, 0.0, 0.7, 0.9 },
    { 0.5, 0.2, 0.85, 0.2 }, { 0.75, 1.0, 0.85, 0.1 }, { 1.0, 0.9, 0.1, 0.05 } };
  for (const auto& n : map)
  {
    color->AddRGBPoint(at(n[0]), n[1], n[2], n[3]);
  }
  // Three peaks; none of the interior opacity nodes is a colour node.
  const double peaks[][2] = { { 0.0, 0.0 }, { 0.12, 0.0 }, { 0.2, 0.5 }, { 0.28, 0.0 },
    { 0.42, 0.02 }, { 0.55, 0.7 }, { 0.62, 0.05 }, { 0.8, 0.1 }, { 0.88, 0.9 }, { 0.95, 0.3 },
    { 1.0, 0.4 } };
  vtkNew<vtkPiecewiseFunction> opacity;
  for (const auto& p : peaks)
  {
    opacity->AddPoint(at(p[0]), p[1]);
    if (opacityNodesOnColor)
    {
      double rgb[3];
      color->GetColor(at(p[0]), rgb);
      color->AddRGBPoint(at(p[0]), rgb[0], rgb[1], rgb[2]);
    }
  }
  const double diagonal = data->GetLength();
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(unitScale * diagonal / 10.0);
  property->ShadeOff();
  property->SetInterpolationTypeToLinear();
  return property;
}

//------------------------------------------------------------------------------
void SetCamera(vtkCamera* camera, vtkDataSet* data, int kind, double aspect)
{
  (void)aspect;
  double b[6];
  data->GetBounds(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double radius = 0.5 * data->GetLength();
  double dir[3] = { 1.0, 0.55, 0.8 };
  const double len = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  for (double& d : dir)
  {
    d /= len;
  }
  camera->SetFocalPoint(c);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30.0);
  double dist = 2.4 * radius;
  camera->SetParallelProjection(kind == PARALLEL);
  if (kind == CLOSE_UP)
  {
    dist = 0.35 * radius;
  }
  camera->SetPosition(c[0] + dist * dir[0], c[1] + dist * dir[1], c[2] + dist * dir[2]);
  camera->SetParallelScale(0.75 * radius);
  if (kind == CLOSE_UP)
  {
    camera->SetClippingRange(0.05 * radius, dist + 1.1 * radius);
  }
  else
  {
    camera->SetClippingRange(dist - 1.05 * radius, dist + 1.05 * radius);
  }
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> RenderWithMapper(vtkUnstructuredGridVolumeMapper* mapper,
  vtkDataSet* data, vtkVolumeProperty* property, int cameraKind, int w, int h,
  vtkRenderWindow* window)
{
  vtkSmartPointer<vtkRenderWindow> renWin = window;
  if (!renWin)
  {
    renWin = vtkSmartPointer<vtkRenderWindow>::New();
    renWin->SetMultiSamples(0);
    renWin->SetOffScreenRendering(1);
  }
  renWin->SetSize(w, h);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0, 0, 0);
  renWin->AddRenderer(ren);
  mapper->SetInputDataObject(data);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  ren->AddVolume(volume);
  SetCamera(ren->GetActiveCamera(), data, cameraKind, static_cast<double>(w) / h);
  renWin->Render();
  vtkSmartPointer<vtkImageData> image = GrabWindow(renWin);
  renWin->RemoveRenderer(ren);
  return image;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> RenderReference(vtkDataSet* data, vtkVolumeProperty* property,
  int cameraKind, int w, int h, int convention, int blendMode)
{
  vtkNew<vtkCamera> camera;
  SetCamera(camera, data, cameraKind, static_cast<double>(w) / h);
  vtkNew<vtkTetVolumeReference> reference;
  reference->SetInputData(data);
  reference->SetProperty(property);
  reference->SetCamera(camera);
  reference->SetSize(w, h);
  reference->SetOpacityConvention(convention);
  reference->SetBlendMode(blendMode);
  auto rgb = vtkSmartPointer<vtkImageData>::New();
  if (reference->Render())
  {
    const double black[3] = { 0, 0, 0 };
    vtkTetVolumeReference::CompositeOverBackground(reference->GetOutput(), black, rgb);
  }
  return rgb;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> RenderWithCamera(vtkUnstructuredGridVolumeMapper* mapper,
  vtkDataSet* data, vtkVolumeProperty* property, int size, vtkCamera* camera,
  vtkMatrix4x4* matrix, vtkProp* opaque)
{
  vtkNew<vtkRenderWindow> renWin;
  renWin->SetMultiSamples(0);
  renWin->SetOffScreenRendering(1);
  renWin->SetSize(size, size);
  vtkNew<vtkRenderer> ren;
  renWin->AddRenderer(ren);
  mapper->SetInputDataObject(data);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  volume->SetUserMatrix(matrix);
  ren->AddVolume(volume);
  if (opaque)
  {
    ren->AddViewProp(opaque);
  }
  ren->GetActiveCamera()->DeepCopy(camera);
  renWin->Render();
  return GrabWindow(renWin);
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> RenderReferenceWithCamera(vtkDataSet* data,
  vtkVolumeProperty* property, int size, vtkCamera* camera, vtkMatrix4x4* matrix)
{
  vtkNew<vtkTetVolumeReference> reference;
  reference->SetInputData(data);
  reference->SetProperty(property);
  reference->SetCamera(camera);
  reference->SetVolumeMatrix(matrix);
  reference->SetSize(size, size);
  auto rgb = vtkSmartPointer<vtkImageData>::New();
  if (reference->Render())
  {
    const double black[3] = { 0, 0, 0 };
    vtkTetVolumeReference::CompositeOverBackground(reference->GetOutput(), black, rgb);
  }
  return rgb;
}

//------------------------------------------------------------------------------
std::vector<RenderedScene> RenderTransformedVolumes(const std::string& dataDir, int size,
  const std::function<vtkSmartPointer<vtkUnstructuredGridVolumeMapper>()>& newMapper)
{
  struct Setup
  {
    const char* Name;
    const char* Dataset;
    double Mirror;
    int Camera;
    bool NearPlaneCutting;
  };
  const Setup setups[] = { { "lox transformed volume", "lox", 1.0, OBLIQUE, false },
    { "post mirrored volume, eye inside", "post", -1.0, CLOSE_UP, false },
    { "spx mirrored volume, parallel", "spx", -1.0, PARALLEL, false },
    { "spx mirrored volume, parallel, near plane cutting", "spx", -1.0, PARALLEL, true } };
  std::vector<RenderedScene> scenes;
  for (const Setup& setup : setups)
  {
    vtkSmartPointer<vtkDataSet> data = LoadDataset(dataDir, setup.Dataset);
    vtkSmartPointer<vtkVolumeProperty> property = MakeProperty(data);
    double c[3];
    data->GetCenter(c);
    vtkNew<vtkTransform> transform;
    transform->Translate(c);
    transform->RotateWXYZ(35, 0.3, -1.0, 0.4);
    transform->Scale(setup.Mirror * 1.3, 0.7, 1.1);
    transform->Translate(-c[0], -c[1], -c[2]);
    vtkNew<vtkCamera> camera;
    SetCamera(camera, data, setup.Camera);
    const double dist = camera->GetDistance();
    if (setup.NearPlaneCutting)
    {
      // Through the middle: parallel rays start at entry faces behind it.
      camera->SetClippingRange(dist, dist + data->GetLength());
    }
    else if (setup.Camera != CLOSE_UP)
    {
      // The camera fits the untransformed bounds: room for the scaled ones.
      camera->SetClippingRange(0.3 * dist, dist + data->GetLength());
    }
    vtkSmartPointer<vtkUnstructuredGridVolumeMapper> mapper = newMapper();
    scenes.push_back({ setup.Name,
      RenderWithCamera(mapper, data, property, size, camera, transform->GetMatrix()),
      RenderReferenceWithCamera(data, property, size, camera, transform->GetMatrix()) });
  }
  return scenes;
}

//------------------------------------------------------------------------------
ImageError CompareImages(vtkImageData* a, vtkImageData* b)
{
  ImageError e;
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  vtkUnsignedCharArray* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  vtkUnsignedCharArray* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  if (da[0] != db[0] || da[1] != db[1] || !pa || !pb || pa->GetNumberOfComponents() < 3 ||
    pb->GetNumberOfComponents() < 3)
  {
    e.PSNR = -1.0;
    e.MaxError = 255.0;
    return e;
  }
  const vtkIdType n = static_cast<vtkIdType>(da[0]) * da[1];
  const int ca = pa->GetNumberOfComponents();
  const int cb = pb->GetNumberOfComponents();
  double sum = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double d = static_cast<double>(pa->GetValue(i * ca + c)) - pb->GetValue(i * cb + c);
      sum += d * d;
      e.MaxError = std::max(e.MaxError, std::abs(d));
    }
  }
  const double mse = sum / (3.0 * n);
  e.RMSE = std::sqrt(mse);
  e.PSNR = mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : 99.0;
  return e;
}

//------------------------------------------------------------------------------
// Twelve annulus sectors split into a pinwheel: every edge between
// neighbouring triangles slants the same way around the hole, so an eye at
// the centre sees each triangle in front of the next one all the way round.
// Coned to an apex above and one below, that gives two cyclic rings of tets.
vtkSmartPointer<vtkUnstructuredGrid> MakeCyclicMesh()
{
  const int sectors = 12;
  const double pi = std::acos(-1.0);
  const double step = 2 * pi / sectors;
  const double twist = 1.5 * step; // > step: both edge families slant the same way
  vtkNew<vtkPoints> points;
  for (int j = 0; j < sectors; ++j)
  {
    points->InsertNextPoint(std::cos(j * step), std::sin(j * step), 0.0); // inner 2j
    points->InsertNextPoint(
      2.5 * std::cos(j * step + twist), 2.5 * std::sin(j * step + twist), 0.0); // outer 2j+1
  }
  const vtkIdType top = points->InsertNextPoint(0, 0, 1.5);
  const vtkIdType bottom = points->InsertNextPoint(0, 0, -1.5);
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->Allocate(4 * sectors);
  for (int j = 0; j < sectors; ++j)
  {
    const vtkIdType i0 = 2 * j, o0 = 2 * j + 1;
    const vtkIdType i1 = (2 * j + 2) % (2 * sectors), o1 = (2 * j + 3) % (2 * sectors);
    const vtkIdType tris[2][3] = { { i0, o0, i1 }, { o0, o1, i1 } };
    for (const auto& tri : tris)
    {
      for (const vtkIdType apex : { top, bottom })
      {
        const vtkIdType tet[4] = { tri[0], tri[1], tri[2], apex };
        grid->InsertNextCell(VTK_TETRA, 4, tet);
      }
    }
  }
  return grid;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> MakeHexahedralBlock()
{
  auto block = vtkSmartPointer<vtkImageData>::New();
  block->SetDimensions(7, 6, 5);
  block->SetSpacing(0.3, 0.35, 0.4);
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  for (vtkIdType i = 0; i < block->GetNumberOfPoints(); ++i)
  {
    double p[3];
    block->GetPoint(i, p);
    s->InsertNextValue(std::sin(2 * p[0]) + p[1] * p[2]);
  }
  block->GetPointData()->SetScalars(s);
  return block;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkActor> MakeSphereActor(const double center[3], double radius)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(center[0], center[1], center[2]);
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(sphereMapper);
  return actor;
}

//------------------------------------------------------------------------------
Gallery RenderGallery(
  const std::string& dataDir, const std::function<vtkSmartPointer<vtkTetVolumeMapper>()>& make)
{
  Gallery g;
  g.Lox = LoadDataset(dataDir, "lox");
  vtkSmartPointer<vtkDataSet> spx = LoadDataset(dataDir, "spx");
  vtkSmartPointer<vtkDataSet> fin = LoadDataset(dataDir, "bluntfin");
  vtkSmartPointer<vtkDataSet> post = LoadDataset(dataDir, "post");
  vtkNew<vtkXMLUnstructuredGridReader> torusReader;
  torusReader->SetFileName((dataDir + "/generated/torus.vtu").c_str());
  torusReader->Update();
  vtkNew<vtkPointDataToCellData> toCells;
  toCells->SetInputData(post);
  toCells->Update();
  vtkDataSet* scenes[8] = { g.Lox, spx, torusReader->GetOutput(), fin, g.Lox, spx,
    toCells->GetOutput(), g.Lox };
  const int cameras[8] = { OBLIQUE, OBLIQUE, OBLIQUE, CLOSE_UP, OBLIQUE, OBLIQUE, OBLIQUE,
    PARALLEL };

  g.Window = vtkSmartPointer<vtkRenderWindow>::New();
  g.Window->SetMultiSamples(0);
  g.Window->SetOffScreenRendering(1);
  g.Window->SetSize(640, 320);
  for (int i = 0; i < 8; ++i)
  {
    auto ren = vtkSmartPointer<vtkRenderer>::New();
    const double x = (i % 4) / 4.0, y = (i / 4) / 2.0;
    ren->SetViewport(x, 0.5 - y, x + 0.25, 1.0 - y);
    ren->SetBackground(0, 0, 0);
    g.Window->AddRenderer(ren);
    vtkSmartPointer<vtkTetVolumeMapper> mapper = make();
    mapper->SetInputDataObject(scenes[i]);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(MakeProperty(scenes[i]));
    ren->AddVolume(volume);
    SetCamera(ren->GetActiveCamera(), scenes[i], cameras[i]);
    g.Renderers[i] = ren;
    g.Mappers[i] = mapper;
  }
  g.Renderers[2]->GetActiveCamera()->Elevation(35);
  g.Renderers[2]->ResetCameraClippingRange();
  {
    double b[6];
    g.Lox->GetBounds(b);
    const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]) + 0.2 * (b[3] - b[2]),
      0.5 * (b[4] + b[5]) };
    vtkSmartPointer<vtkActor> actor = MakeSphereActor(c, 0.22 * g.Lox->GetLength());
    actor->GetProperty()->SetColor(0.85, 0.85, 0.9);
    g.Renderers[4]->AddActor(actor);
  }
  g.Mappers[5]->SetBlendModeToMaximumIntensity();
  g.Mappers[6]->SetScalarModeToUseCellData();
  g.Window->Render();
  return g;
}

//------------------------------------------------------------------------------
int CheckCompactLayouts(Gallery& g, const int extraBytesPerTet[2])
{
  int failures = 0;
  const vtkSmartPointer<vtkImageData> compact = GrabWindow(g.Window);
  const vtkIdType tets = g.Mappers[0]->GetMesh()->GetNumberOfTets();
  const vtkIdType compactBytes = g.Mappers[0]->GetGPUMemoryBytes();
  // Without 3-channel buffer textures the 12-byte layouts are 16-byte ones.
  const int saved =
    vtkTetBufferTexture::SupportsRGB32I(vtkOpenGLRenderWindow::SafeDownCast(g.Window)) ? 0 : 4;
  const int old = vtkTetMeshBuffers::GetCompactLayouts();
  for (int level = 1; level >= 0; --level)
  {
    vtkTetMeshBuffers::SetCompactLayouts(level);
    for (vtkTetVolumeMapper* mapper : g.Mappers)
    {
      mapper->ReleaseGraphicsResources(g.Window); // uploaded again, in this layout
    }
    g.Window->Render();
    const double error = CompareImages(compact, GrabWindow(g.Window)).MaxError;
    const vtkIdType extra = g.Mappers[0]->GetGPUMemoryBytes() - compactBytes;
    std::cout << "packed layouts level " << level << ": " << error
              << "/255 from the compact picture, LOX post " << extra << " bytes more ("
              << double(extra) / tets << " per tet)\n";
    const int expected = extraBytesPerTet[1 - level] - saved;
    if (error != 0 || extra != expected * tets)
    {
      std::cerr << "FAILED: layout level " << level << " changed the picture or the bytes ("
                << expected << " per tet more expected)\n";
      ++failures;
    }
  }
  vtkTetMeshBuffers::SetCompactLayouts(old);
  for (vtkTetVolumeMapper* mapper : g.Mappers)
  {
    mapper->ReleaseGraphicsResources(g.Window);
  }
  g.Window->Render();
  return failures;
}

//------------------------------------------------------------------------------
namespace
{
void Count(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  Counter* c = static_cast<Counter*>(clientData);
  (event == vtkCommand::ErrorEvent ? c->Errors : c->Warnings)++;
  c->Last = callData ? static_cast<const char*>(callData) : "";
}
}


Counter RenderFrames(vtkUnstructuredGridVolumeMapper* mapper, vtkDataSet* data, vtkDataSet* tfData,
  vtkImageData* out, int frames)
{
  Counter counter;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(Count);
  cb->SetClientData(&counter);
  mapper->AddObserver(vtkCommand::ErrorEvent, cb);
  mapper->AddObserver(vtkCommand::WarningEvent, cb);
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->SetSize(96, 96);
  vtkNew<vtkRenderer> ren;
  window->AddRenderer(ren);
  mapper->SetInputDataObject(data);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(MakeProperty(tfData));
  ren->AddVolume(volume);
  SetCamera(ren->GetActiveCamera(), tfData, OBLIQUE);
  for (int i = 0; i < frames; ++i)
  {
    ren->GetActiveCamera()->Azimuth(i == 0 ? 0.0 : 1e-9); // same view, new frame
    window->Render();
  }
  if (out)
  {
    out->DeepCopy(GrabWindow(window));
  }
  const GLenum glError = glGetError();
  if (glError != GL_NO_ERROR)
  {
    counter.Errors += 100;
    counter.Last = "GL left in an error state";
  }
  mapper->RemoveAllObservers();
  return counter;
}

int ExpectOneError(const char* what, const Counter& c, const char* mentions)
{
  std::cout << what << ": " << c.Errors << " error(s): " << c.Last << "\n";
  if (c.Errors != 1 || c.Last.find(mentions) == std::string::npos)
  {
    std::cerr << "FAILED: " << what << ": expected one error mentioning '" << mentions
              << "', got " << c.Errors << "\n";
    return 1;
  }
  return 0;
}

int ExpectCorrect(const char* what, vtkDataSet* data, vtkDataSet* tfData, vtkImageData* image)
{
  vtkSmartPointer<vtkImageData> ref = RenderReference(
    data, MakeProperty(tfData), OBLIQUE, 96, 96);
  const ImageError e = CompareImages(image, ref);
  // A black picture would match a black reference: the reference must show something.
  vtkNew<vtkImageData> black;
  black->DeepCopy(ref);
  black->GetPointData()->GetScalars()->Fill(0.0);
  const double shown = CompareImages(ref, black).RMSE;
  std::cout << what << ": PSNR " << e.PSNR << " dB, max error " << e.MaxError
            << " (reference RMS " << shown << ")\n";
  if (e.PSNR < 50.0 || e.MaxError > 16.0 || !(shown > 1.0))
  {
    std::cerr << "FAILED: " << what << " differs from the exact reference\n";
    return 1;
  }
  return 0;
}

vtkSmartPointer<vtkUnstructuredGrid> Copy(vtkDataSet* data)
{
  auto copy = vtkSmartPointer<vtkUnstructuredGrid>::New();
  copy->DeepCopy(data);
  return copy;
}

//------------------------------------------------------------------------------
void WritePNG(vtkImageData* image, const std::string& path)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  writer->Write();
}
}
