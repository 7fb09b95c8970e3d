// TetVolumeGPUBench: frame times of the two TetVolume mappers and VTK's
// vtkProjectedTetrahedraMapper on LOX post, for running on graphics hardware
// (the `make gpu-bundle` archive carries it; see Benchmarks/bundle-README.md).
//
// Per size and camera, for each mapper: the first frame (mesh preparation
// and upload included) and warm-up frames; then timed frames over a small
// orbit, every position drawn by each mapper in turn (each Render()
// followed by glFinish), reported as median and quartiles.  Writes
// bench.json and bench.txt into --out.
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataSet.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkGPUCellProjectionMapper.h"
#include "vtkGPUTetraRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkProjectedTetrahedraMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTetVolumeMapper.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVersion.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace
{
// GL_NVX_gpu_memory_info and GL_ATI_meminfo tokens (not in every glew).
constexpr GLenum NvxDedicatedKiB = 0x9047;
constexpr GLenum NvxTotalAvailableKiB = 0x9048;
constexpr GLenum NvxCurrentAvailableKiB = 0x9049;
constexpr GLenum AtiTextureFreeKiB = 0x87FC;

struct Options
{
  std::string Data;
  std::string Out = "bench-out";
  std::vector<int> Sizes = { 1024, 2048 };
  std::vector<std::string> Mappers = { "raycast", "cellproj", "vtk-pt" };
  std::vector<std::string> Cameras = { "oblique", "parallel", "closeup" };
  int Frames = 20;
  int Warmup = 3;
  std::string Window = "auto";
};

std::vector<std::string> SplitList(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
  {
    if (!item.empty())
    {
      out.push_back(item);
    }
  }
  return out;
}

void Usage()
{
  std::cerr
    << "usage: TetVolumeGPUBench --data DIR [--out DIR] [--sizes 1024,2048] [--frames 20]\n"
       "       [--warmup 3] [--mappers raycast,cellproj,vtk-pt]\n"
       "       [--cameras oblique,parallel,closeup] [--window auto|x|xvfb|headless]\n"
       "DIR holds lox-post/postxyz.bin and lox-post/postq.bin.\n"
       "--window records which window the run asked for; run.sh sets the environment\n"
       "(DISPLAY, or none for the headless window once the module has it).\n";
}

bool Parse(int argc, char* argv[], Options& o)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help")
    {
      return false;
    }
    if (i + 1 >= argc)
    {
      std::cerr << "error: " << a << " needs a value\n";
      return false;
    }
    const std::string v = argv[++i];
    if (a == "--data")
      o.Data = v;
    else if (a == "--out")
      o.Out = v;
    else if (a == "--frames")
      o.Frames = std::atoi(v.c_str());
    else if (a == "--warmup")
      o.Warmup = std::atoi(v.c_str());
    else if (a == "--window")
      o.Window = v;
    else if (a == "--mappers")
      o.Mappers = SplitList(v);
    else if (a == "--cameras")
      o.Cameras = SplitList(v);
    else if (a == "--sizes")
    {
      o.Sizes.clear();
      for (const auto& s : SplitList(v))
      {
        o.Sizes.push_back(std::atoi(s.c_str()));
      }
    }
    else
    {
      std::cerr << "error: unknown option " << a << "\n";
      return false;
    }
  }
  if (o.Data.empty())
  {
    std::cerr << "error: --data is required\n";
    return false;
  }
  if (o.Frames < 1 || o.Warmup < 0 || o.Sizes.empty() || o.Mappers.empty() ||
    o.Cameras.empty())
  {
    std::cerr << "error: --frames must be >= 1, --warmup >= 0, lists non-empty\n";
    return false;
  }
  for (int s : o.Sizes)
  {
    if (s < 16 || s > 16384)
    {
      std::cerr << "error: sizes must be 16 to 16384 pixels\n";
      return false;
    }
  }
  for (const auto& m : o.Mappers)
  {
    if (m != "raycast" && m != "cellproj" && m != "vtk-pt")
    {
      std::cerr << "error: unknown mapper " << m << " (raycast, cellproj, vtk-pt)\n";
      return false;
    }
  }
  for (const auto& c : o.Cameras)
  {
    if (c != "oblique" && c != "parallel" && c != "closeup")
    {
      std::cerr << "error: unknown camera " << c << " (oblique, parallel, closeup)\n";
      return false;
    }
  }
  if (o.Window != "auto" && o.Window != "x" && o.Window != "xvfb" && o.Window != "headless")
  {
    std::cerr << "error: --window is auto, x, xvfb or headless\n";
    return false;
  }
  return true;
}

// LOX post as the tests load it (Testing/Cxx/TetVolumeTestUtilities.cxx):
// PLOT3D function 153 (velocity magnitude), block 0, split into tets.
vtkSmartPointer<vtkDataSet> LoadLox(const std::string& dir)
{
  const std::string xyz = dir + "/lox-post/postxyz.bin";
  const std::string q = dir + "/lox-post/postq.bin";
  struct stat st;
  if (stat(xyz.c_str(), &st) != 0 || stat(q.c_str(), &st) != 0)
  {
    std::cerr << "error: LOX post not found: " << xyz << ", " << q << "\n";
    return nullptr;
  }
  vtkNew<vtkMultiBlockPLOT3DReader> reader;
  reader->AutoDetectFormatOn();
  reader->SetXYZFileName(xyz.c_str());
  reader->SetQFileName(q.c_str());
  reader->SetScalarFunctionNumber(153);
  reader->Update();
  vtkDataSet* block = vtkDataSet::SafeDownCast(reader->GetOutput()->GetBlock(0));
  if (!block)
  {
    std::cerr << "error: " << xyz << " has no block 0\n";
    return nullptr;
  }
  vtkNew<vtkDataSetTriangleFilter> split;
  split->SetInputData(block);
  split->TetrahedraOnlyOn();
  split->Update();
  vtkSmartPointer<vtkDataSet> data = split->GetOutput();
  if (data->GetNumberOfCells() == 0 || !data->GetPointData()->GetScalars())
  {
    std::cerr << "error: LOX post gave no tets or no point scalars\n";
    return nullptr;
  }
  return data;
}

// The tests' transfer function (MakeProperty in TetVolumeTestUtilities.cxx),
// so the benchmark's pictures are the test pictures.
vtkSmartPointer<vtkVolumeProperty> MakeProperty(vtkDataSet* data)
{
  double range[2];
  data->GetPointData()->GetScalars()->GetRange(range);
  const double lo = range[0], span = range[1] > range[0] ? range[1] - range[0] : 1.0;
  const double colors[5][4] = { { 0.0, 0.05, 0.15, 0.6 }, { 0.25, 0.0, 0.7, 0.9 },
    { 0.5, 0.2, 0.85, 0.2 }, { 0.75, 1.0, 0.85, 0.1 }, { 1.0, 0.9, 0.1, 0.05 } };
  const double opacities[11][2] = { { 0.0, 0.0 }, { 0.12, 0.0 }, { 0.2, 0.5 }, { 0.28, 0.0 },
    { 0.42, 0.02 }, { 0.55, 0.7 }, { 0.62, 0.05 }, { 0.8, 0.1 }, { 0.88, 0.9 }, { 0.95, 0.3 },
    { 1.0, 0.4 } };
  vtkNew<vtkColorTransferFunction> color;
  for (const auto& c : colors)
  {
    color->AddRGBPoint(lo + c[0] * span, c[1], c[2], c[3]);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  for (const auto& a : opacities)
  {
    opacity->AddPoint(lo + a[0] * span, a[1]);
  }
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  prop->SetColor(color);
  prop->SetScalarOpacity(opacity);
  prop->SetScalarOpacityUnitDistance(0.1 * data->GetLength());
  prop->ShadeOff();
  prop->SetInterpolationTypeToLinear();
  return prop;
}

// The tests' cameras (SetCamera in TetVolumeTestUtilities.cxx).
void SetCamera(vtkCamera* camera, vtkDataSet* data, const std::string& kind)
{
  double b[6];
  data->GetBounds(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double radius = 0.5 * data->GetLength();
  double d[3] = { 1.0, 0.55, 0.8 };
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (double& x : d)
  {
    x /= n;
  }
  const double dist = (kind == "closeup" ? 0.35 : 2.4) * radius;
  camera->SetFocalPoint(c[0], c[1], c[2]);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30.0);
  camera->SetParallelProjection(kind == "parallel");
  camera->SetPosition(c[0] + dist * d[0], c[1] + dist * d[1], c[2] + dist * d[2]);
  camera->SetParallelScale(0.75 * radius);
  if (kind == "closeup")
  {
    camera->SetClippingRange(0.05 * radius, dist + 1.1 * radius);
  }
  else
  {
    camera->SetClippingRange(dist - 1.05 * radius, dist + 1.05 * radius);
  }
}

double Quantile(std::vector<double> v, double q)
{
  std::sort(v.begin(), v.end());
  const double pos = (v.size() - 1) * q;
  const size_t i = static_cast<size_t>(pos);
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

std::string GLString(GLenum name)
{
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

bool HasExtension(const char* name)
{
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i)
  {
    const GLubyte* e = glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i));
    if (e && std::string(reinterpret_cast<const char*>(e)) == name)
    {
      return true;
    }
  }
  return false;
}

// Free GPU memory in KiB as the driver reports it, -1 where it does not.
long long FreeGPUMemoryKiB(bool nvx, bool ati)
{
  GLint v[4] = { -1, -1, -1, -1 };
  if (nvx)
  {
    glGetIntegerv(NvxCurrentAvailableKiB, v);
  }
  else if (ati)
  {
    glGetIntegerv(AtiTextureFreeKiB, v);
  }
  while (glGetError() != GL_NO_ERROR)
  {
  }
  return v[0];
}

std::string JsonString(const std::string& s)
{
  std::string out = "\"";
  for (char ch : s)
  {
    if (ch == '"' || ch == '\\')
    {
      out += '\\';
      out += ch;
    }
    else if (static_cast<unsigned char>(ch) < 0x20)
    {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", ch);
      out += buf;
    }
    else
    {
      out += ch;
    }
  }
  return out + "\"";
}

std::string JsonNumber(double v)
{
  if (!std::isfinite(v))
  {
    return "null";
  }
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

std::string CpuModel()
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.rfind("model name", 0) == 0)
    {
      const size_t p = line.find(':');
      return p == std::string::npos ? line : line.substr(p + 2);
    }
  }
  return "";
}

// The shared libraries this process has mapped: which VTK, which GL vendor
// library the dispatcher picked.
std::vector<std::string> LoadedLibraries()
{
  std::vector<std::string> libs;
  std::ifstream in("/proc/self/maps");
  std::string line;
  while (std::getline(in, line))
  {
    const size_t p = line.find('/');
    if (p != std::string::npos && line.find(".so", p) != std::string::npos)
    {
      libs.push_back(line.substr(p));
    }
  }
  std::sort(libs.begin(), libs.end());
  libs.erase(std::unique(libs.begin(), libs.end()), libs.end());
  return libs;
}

struct Row
{
  std::string Mapper, Camera, Error;
  int Size = 0;
  double FirstFrameMs = NAN, MedianMs = NAN, Q1Ms = NAN, Q3Ms = NAN, MinMs = NAN;
  double MapperMedianMs = NAN;
  long long TetVisits = -1;  // reported by our mappers at the first camera
  long long GPUBytes = -1;   // our mesh buffers
  long long FreeKiBDrop = -1; // driver's free memory before minus after (NVX/ATI)
  double LitFraction = NAN;   // pixels not black at the first camera
  std::string Image;
  std::vector<double> FrameMs;
};

// One mapper of a scene: its volume, shown alone while it renders.
struct Live
{
  vtkSmartPointer<vtkUnstructuredGridVolumeMapper> Mapper;
  vtkTetVolumeMapper* Ours = nullptr;
  vtkSmartPointer<vtkVolume> Volume;
  Row R;
  std::vector<double> MapperMs;
};

// The picture at the first camera: a PNG (at the first size only) and the
// fraction of pixels that are not black, so a fast but empty frame shows.
void Grab(vtkRenderWindow* win, Row& r, const std::string& out, bool png)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* img = grab->GetOutput();
  const int* dims = img->GetDimensions();
  const int comps = img->GetNumberOfScalarComponents();
  const auto* px = static_cast<const unsigned char*>(img->GetScalarPointer());
  const long long n = static_cast<long long>(dims[0]) * dims[1];
  long long lit = 0;
  for (long long i = 0; i < n; ++i)
  {
    const unsigned char* p = px + i * comps;
    lit += (p[0] | p[1] | p[2]) != 0;
  }
  r.LitFraction = n > 0 ? static_cast<double>(lit) / n : NAN;
  if (png)
  {
    r.Image = r.Mapper + "-" + std::to_string(r.Size) + "-" + r.Camera + ".png";
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName((out + "/" + r.Image).c_str());
    writer->Write();
  }
}

void Render(vtkRenderWindow* win, std::vector<Live>& live, size_t which)
{
  for (size_t k = 0; k < live.size(); ++k)
  {
    live[k].Volume->SetVisibility(k == which);
  }
  win->Render();
  win->WaitForCompletion();
}

// All mappers of one size and camera.  The timed frames are interleaved
// (each orbit position drawn by every mapper in turn), so the ratios
// compare the mappers under the same load.
std::vector<Row> RunScene(vtkRenderWindow* win, vtkRenderer* ren, vtkDataSet* data,
  vtkVolumeProperty* prop, int size, const std::string& camKind, const Options& o, bool nvx,
  bool ati)
{
  win->SetSize(size, size);
  win->Render();
  win->WaitForCompletion();
  vtkCamera* cam = ren->GetActiveCamera();
  std::vector<Live> live(o.Mappers.size());
  for (size_t k = 0; k < live.size(); ++k)
  {
    Live& l = live[k];
    const std::string& name = o.Mappers[k];
    l.R.Mapper = name;
    l.R.Size = size;
    l.R.Camera = camKind;
    if (name == "raycast")
    {
      auto m = vtkSmartPointer<vtkGPUTetraRayCastMapper>::New();
      l.Ours = m;
      l.Mapper = m;
    }
    else if (name == "cellproj")
    {
      auto m = vtkSmartPointer<vtkGPUCellProjectionMapper>::New();
      l.Ours = m;
      l.Mapper = m;
    }
    else
    {
      l.Mapper = vtkSmartPointer<vtkProjectedTetrahedraMapper>::New();
    }
    if (l.Ours)
    {
      l.Ours->CollectStatisticsOff();
      l.Ours->SetInputData(data);
    }
    else
    {
      l.Mapper->SetInputData(vtkUnstructuredGrid::SafeDownCast(data));
    }
    l.Volume = vtkSmartPointer<vtkVolume>::New();
    l.Volume->SetMapper(l.Mapper);
    l.Volume->SetProperty(prop);
    ren->AddVolume(l.Volume);
  }

  // First frames (preparation and upload included) and warm-up, one mapper
  // at a time, with the driver's free memory before and after.
  for (size_t k = 0; k < live.size(); ++k)
  {
    Live& l = live[k];
    SetCamera(cam, data, camKind);
    win->MakeCurrent();
    const long long freeBefore = FreeGPUMemoryKiB(nvx, ati);
    const double t0 = vtkTimerLog::GetUniversalTime();
    Render(win, live, k);
    l.R.FirstFrameMs = 1000.0 * (vtkTimerLog::GetUniversalTime() - t0);
    if (l.Ours && l.Ours->GetLastInputError()[0])
    {
      l.R.Error = l.Ours->GetLastInputError();
    }
    for (int i = 0; i < o.Warmup; ++i)
    {
      Render(win, live, k);
    }
    win->MakeCurrent();
    const long long freeAfter = FreeGPUMemoryKiB(nvx, ati);
    if (freeBefore >= 0 && freeAfter >= 0)
    {
      l.R.FreeKiBDrop = freeBefore - freeAfter;
    }
  }

  // A small orbit: a camera that never moves would let the cell projection
  // skip its sort, which VTK PT never does.
  SetCamera(cam, data, camKind);
  const double step = 360.0 / o.Frames;
  for (int i = 0; i < o.Frames; ++i)
  {
    cam->Azimuth(step);
    for (size_t k = 0; k < live.size(); ++k)
    {
      const double t0 = vtkTimerLog::GetUniversalTime();
      Render(win, live, k);
      live[k].R.FrameMs.push_back(1000.0 * (vtkTimerLog::GetUniversalTime() - t0));
      if (live[k].Ours)
      {
        live[k].MapperMs.push_back(live[k].Ours->GetLastFrameMilliseconds());
      }
    }
  }

  std::vector<Row> rows;
  for (size_t k = 0; k < live.size(); ++k)
  {
    Live& l = live[k];
    Row& r = l.R;
    r.MedianMs = Quantile(r.FrameMs, 0.5);
    r.Q1Ms = Quantile(r.FrameMs, 0.25);
    r.Q3Ms = Quantile(r.FrameMs, 0.75);
    r.MinMs = *std::min_element(r.FrameMs.begin(), r.FrameMs.end());
    // Untimed: the picture, and ray-tet steps (ray caster) or tets drawn
    // (cell projection), at the first camera.
    SetCamera(cam, data, camKind);
    if (l.Ours)
    {
      r.MapperMedianMs = Quantile(l.MapperMs, 0.5);
      l.Ours->CollectStatisticsOn();
    }
    Render(win, live, k);
    if (l.Ours)
    {
      r.TetVisits = l.Ours->GetLastTetsVisited();
      r.GPUBytes = l.Ours->GetGPUMemoryBytes();
    }
    Grab(win, r, o.Out, size == o.Sizes.front());
    rows.push_back(r);
  }
  for (Live& l : live)
  {
    ren->RemoveVolume(l.Volume);
    l.Mapper->ReleaseGraphicsResources(win);
  }
  return rows;
}
}

int main(int argc, char* argv[])
{
  Options o;
  if (!Parse(argc, argv, o))
  {
    Usage();
    return 2;
  }
  if (mkdir(o.Out.c_str(), 0777) != 0 && errno != EEXIST)
  {
    std::cerr << "error: cannot create " << o.Out << "\n";
    return 2;
  }
  const double loadStart = vtkTimerLog::GetUniversalTime();
  vtkSmartPointer<vtkDataSet> data = LoadLox(o.Data);
  if (!data)
  {
    return 1;
  }
  const double loadMs = 1000.0 * (vtkTimerLog::GetUniversalTime() - loadStart);
  const vtkIdType tets = data->GetNumberOfCells();
  vtkSmartPointer<vtkVolumeProperty> prop = MakeProperty(data);

  vtkNew<vtkRenderWindow> win;
  const char* display = std::getenv("DISPLAY");
  if (std::string(win->GetClassName()) == "vtkXOpenGLRenderWindow" && !(display && *display))
  {
    // VTK's X window aborts without a display; say why instead.
    std::cerr << "error: DISPLAY is not set and this build's render window needs X "
                 "(vtkXOpenGLRenderWindow); set DISPLAY or use run.sh, which starts an Xvfb\n";
    return 1;
  }
  win->SetMultiSamples(0);
  // Offscreen: the framebuffer object may exceed the X screen (2048^2 on
  // a 1280x1024 Xvfb).
  win->SetOffScreenRendering(1);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0, 0, 0);
  win->AddRenderer(ren);
  win->SetSize(64, 64);
  win->Render();
  auto* glwin = vtkOpenGLRenderWindow::SafeDownCast(win);
  if (glwin)
  {
    glwin->MakeCurrent();
  }
  const std::string vendor = glwin ? GLString(GL_VENDOR) : "",
                    renderer = glwin ? GLString(GL_RENDERER) : "",
                    version = glwin ? GLString(GL_VERSION) : "";
  if (version.empty() || std::atof(version.c_str()) < 3.2)
  {
    std::cerr << "error: no OpenGL 3.2 context (window " << win->GetClassName() << ", GL '"
              << version << "')\n";
    return 1;
  }
  const bool nvx = HasExtension("GL_NVX_gpu_memory_info");
  const bool ati = HasExtension("GL_ATI_meminfo");
  GLint nvxDedicated = -1, nvxTotal = -1;
  if (nvx)
  {
    glGetIntegerv(NvxDedicatedKiB, &nvxDedicated);
    glGetIntegerv(NvxTotalAvailableKiB, &nvxTotal);
  }
  std::cout << "window " << win->GetClassName() << "; GL " << vendor << " | " << renderer
            << " | " << version << "\n"
            << "LOX post: " << tets << " tets, loaded in " << loadMs << " ms\n";

  std::vector<Row> rows;
  for (int size : o.Sizes)
  {
    for (const auto& camKind : o.Cameras)
    {
      for (const Row& r : RunScene(win, ren, data, prop, size, camKind, o, nvx, ati))
      {
        std::cout << r.Mapper << " " << size << "^2 " << camKind << ": median " << r.MedianMs
                  << " ms (first " << r.FirstFrameMs << " ms)"
                  << (r.Error.empty() ? "" : " ERROR " + r.Error) << std::endl;
        rows.push_back(r);
      }
    }
  }

  char when[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(when, sizeof(when), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  char host[256] = "";
  gethostname(host, sizeof(host) - 1);

  std::ofstream js(o.Out + "/bench.json");
  js << "{\n  \"benchmark\": \"TetVolumeGPUBench\",\n  \"date_utc\": " << JsonString(when)
     << ",\n  \"host\": " << JsonString(host) << ",\n  \"cpu\": " << JsonString(CpuModel())
     << ",\n  \"vtk_version\": " << JsonString(vtkVersion::GetVTKVersion())
     << ",\n  \"window_requested\": " << JsonString(o.Window)
     << ",\n  \"window_class\": " << JsonString(win->GetClassName())
     << ",\n  \"gl_vendor\": " << JsonString(vendor)
     << ",\n  \"gl_renderer\": " << JsonString(renderer)
     << ",\n  \"gl_version\": " << JsonString(version)
     << ",\n  \"gl_nvx_gpu_memory_info\": " << (nvx ? "true" : "false")
     << ",\n  \"gl_ati_meminfo\": " << (ati ? "true" : "false")
     << ",\n  \"gpu_dedicated_kib\": " << (nvx ? std::to_string(nvxDedicated) : "null")
     << ",\n  \"gpu_total_available_kib\": " << (nvx ? std::to_string(nvxTotal) : "null")
     << ",\n  \"dataset\": \"LOX post (PLOT3D function 153, block 0, split into tets)\""
     << ",\n  \"tets\": " << tets << ",\n  \"load_ms\": " << JsonNumber(loadMs)
     << ",\n  \"frames\": " << o.Frames << ",\n  \"warmup\": " << o.Warmup
     << ",\n  \"orbit\": \"Azimuth(360/frames) before each orbit position, drawn by every mapper "
        "in turn (interleaved); each frame Render() + glFinish\""
     << ",\n  \"loaded_libraries\": [";
  const std::vector<std::string> libs = LoadedLibraries();
  for (size_t i = 0; i < libs.size(); ++i)
  {
    js << (i ? ", " : "") << JsonString(libs[i]);
  }
  js << "],\n  \"rows\": [\n";
  for (size_t i = 0; i < rows.size(); ++i)
  {
    const Row& r = rows[i];
    const double s = r.MedianMs / 1000.0;
    js << "    {\"mapper\": " << JsonString(r.Mapper) << ", \"size\": " << r.Size
       << ", \"camera\": " << JsonString(r.Camera)
       << ", \"first_frame_ms\": " << JsonNumber(r.FirstFrameMs)
       << ", \"median_ms\": " << JsonNumber(r.MedianMs) << ", \"q1_ms\": " << JsonNumber(r.Q1Ms)
       << ", \"q3_ms\": " << JsonNumber(r.Q3Ms) << ", \"min_ms\": " << JsonNumber(r.MinMs)
       << ", \"mapper_median_ms\": " << JsonNumber(r.MapperMedianMs)
       << ", \"mesh_tets_per_s\": " << JsonNumber(tets / s)
       << ", \"tet_visits_first_camera\": "
       << (r.TetVisits >= 0 ? std::to_string(r.TetVisits) : "null")
       << ", \"tet_visits_per_s\": " << (r.TetVisits >= 0 ? JsonNumber(r.TetVisits / s) : "null")
       << ", \"gpu_mesh_bytes\": " << (r.GPUBytes >= 0 ? std::to_string(r.GPUBytes) : "null")
       << ", \"driver_free_kib_drop\": "
       << (r.FreeKiBDrop >= 0 ? std::to_string(r.FreeKiBDrop) : "null")
       << ", \"lit_fraction\": " << JsonNumber(r.LitFraction)
       << ", \"image\": " << (r.Image.empty() ? "null" : JsonString(r.Image))
       << ", \"error\": " << (r.Error.empty() ? "null" : JsonString(r.Error))
       << ", \"frame_ms\": [";
    for (size_t k = 0; k < r.FrameMs.size(); ++k)
    {
      js << (k ? ", " : "") << JsonNumber(r.FrameMs[k]);
    }
    js << "]}" << (i + 1 < rows.size() ? "," : "") << "\n";
  }
  js << "  ]\n}\n";

  std::ofstream tx(o.Out + "/bench.txt");
  tx << "TetVolumeGPUBench " << when << " on " << host << " (" << CpuModel() << ")\n"
     << "GL: " << vendor << " | " << renderer << " | " << version << "; window "
     << win->GetClassName() << "\n";
  if (nvx)
  {
    tx << "GPU memory (NVX): " << nvxDedicated / 1024 << " MiB dedicated\n";
  }
  tx << "LOX post, " << tets << " tets; " << o.Warmup << " warm-up + " << o.Frames
     << " timed frames over an orbit, mappers interleaved; median (quartiles) ms;\n"
     << "x VTK PT = VTK PT's median / this\n";
  char line[512];
  std::snprintf(line, sizeof(line), "%-9s %5s %-9s %10s %19s %8s %10s %12s %8s %5s\n", "mapper",
    "size", "camera", "median", "quartiles", "x VTKPT", "first", "visits/s", "GPU MiB", "lit");
  tx << line;
  for (const Row& r : rows)
  {
    double pt = NAN;
    for (const Row& b : rows)
    {
      if (b.Mapper == "vtk-pt" && b.Size == r.Size && b.Camera == r.Camera)
      {
        pt = b.MedianMs;
      }
    }
    const double s = r.MedianMs / 1000.0;
    char q[64];
    std::snprintf(q, sizeof(q), "%.1f-%.1f", r.Q1Ms, r.Q3Ms);
    std::snprintf(line, sizeof(line),
      "%-9s %5d %-9s %10.1f %19s %8.2f %10.1f %12.3g %8.1f %5.2f%s\n", r.Mapper.c_str(), r.Size,
      r.Camera.c_str(), r.MedianMs, q, pt / r.MedianMs, r.FirstFrameMs,
      r.TetVisits >= 0 ? r.TetVisits / s : tets / s,
      r.GPUBytes >= 0 ? r.GPUBytes / 1048576.0 : NAN, r.LitFraction,
      r.Error.empty() ? "" : "  ERROR");
    tx << line;
  }
  tx << "visits/s: ray-tet steps (ray caster) or tets drawn (cell projection) per second at\n"
        "the first camera; for VTK PT, mesh tets per second.  GPU MiB: our mesh buffers.\n"
        "lit: fraction of pixels not black at the first camera (PNGs at the first size).\n";
  tx.close();
  std::ifstream back(o.Out + "/bench.txt");
  std::cout << back.rdbuf();
  for (const Row& r : rows)
  {
    if (!r.Error.empty())
    {
      return 1;
    }
  }
  return 0;
}
