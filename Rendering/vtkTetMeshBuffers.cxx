#include "vtkTetMeshBuffers.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTetBufferTexture.h"
#include "vtkTetMesh.h"

#include <algorithm>
#include <array>
#include <cmath>

vtkStandardNewMacro(vtkTetMeshBuffers);

//------------------------------------------------------------------------------
vtkTetMeshBuffers::vtkTetMeshBuffers()
{
  this->Points = vtkSmartPointer<vtkTetBufferTexture>::New();
  this->Scalars = vtkSmartPointer<vtkTetBufferTexture>::New();
  this->TetXor = vtkSmartPointer<vtkTetBufferTexture>::New();
  this->Neighbors = vtkSmartPointer<vtkTetBufferTexture>::New();
  this->Vertices = vtkSmartPointer<vtkTetBufferTexture>::New();
  this->Boundary = vtkSmartPointer<vtkTetBufferTexture>::New();
}

vtkTetMeshBuffers::~vtkTetMeshBuffers() = default;

//------------------------------------------------------------------------------
bool vtkTetMeshBuffers::UploadGeometry(
  vtkOpenGLRenderWindow* context, vtkTetMesh* mesh, int layout)
{
  const double* b = mesh->GetBounds();
  double extent = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    this->Center[i] = 0.5 * (b[2 * i] + b[2 * i + 1]);
    extent = std::max(extent, b[2 * i + 1] - b[2 * i]);
  }
  this->Scale = (extent > 0.0 && std::isfinite(extent)) ? 0.5 * extent : 1.0;

  const std::vector<double>& pts = mesh->GetPoints();
  std::vector<float> points(pts.size());
  for (size_t i = 0; i < pts.size(); ++i)
  {
    const double v = (pts[i] - this->Center[i % 3]) / this->Scale;
    points[i] = std::isfinite(v) ? static_cast<float>(v) : 0.0f;
  }
  auto fail = [this](const char* what, vtkTetBufferTexture* buffer) {
    this->LastError = std::string("the mesh's ") + what + " " + buffer->GetLastError();
    return false;
  };
  // One fetch per point instead of three where the GL allows it.
  this->PointsPacked = vtkTetBufferTexture::SupportsRGB32F(context);
  const bool uploaded = this->PointsPacked
    ? this->Points->Upload(context, points.data(), points.size() / 3, vtkTetBufferTexture::RGB32F)
    : this->Points->Upload(context, points.data(), points.size(), vtkTetBufferTexture::R32F);
  if (!uploaded)
  {
    return fail("points", this->Points);
  }

  const auto& tets = mesh->GetTets();
  const size_t numTets = tets.size();
  if (layout & WALK)
  {
    const auto& nbrs = mesh->GetNeighbors();
    // Across a boundary face: -1, or -2 where the face is on the convex hull
    // (a ray that leaves there is done; see the walk shader).
    std::vector<unsigned char> hullSides(numTets, 0); // bit f: face f on the hull
    const auto& faces = mesh->GetBoundaryFaces();
    const auto& hull = mesh->GetHullFaces();
    for (size_t i = 0; i < faces.size() && i < hull.size(); ++i)
    {
      hullSides[faces[i] / 4] |= static_cast<unsigned char>(hull[i] << (faces[i] % 4));
    }
    // Below 2^24 points and tets, each of the four neighbour ids takes 24
    // bits (2^24 - 1 and - 2 standing for -1 and -2) and the top bytes carry
    // the XOR of the vertex ids: the whole topology of a tet is one 16-byte
    // texel, one fetch per step.
    const int limit = 1 << 24;
    this->TopologyPacked = mesh->GetNumberOfPoints() < limit && numTets < size_t(limit - 2);
    std::vector<int> xors(this->TopologyPacked ? 0 : numTets);
    std::vector<std::array<int, 4>> sortedNeighbors(numTets);
    for (size_t t = 0; t < numTets; ++t)
    {
      const auto& v = tets[t];
      const int x = v[0] ^ v[1] ^ v[2] ^ v[3];
      // Slot k holds the neighbour opposite the k-th smallest vertex id,
      // which the shader finds by ranking the four ids it knows.
      std::array<int, 4> order = { 0, 1, 2, 3 };
      std::sort(order.begin(), order.end(), [&v](int i, int j) { return v[i] < v[j]; });
      for (int k = 0; k < 4; ++k)
      {
        const int n = nbrs[t][order[k]] >= 0 ? nbrs[t][order[k]]
                                              : ((hullSides[t] >> order[k]) & 1 ? -2 : -1);
        sortedNeighbors[t][k] = this->TopologyPacked
          ? ((n < 0 ? limit + n : n) | (((x >> (8 * k)) & 0xFF) << 24))
          : n;
      }
      if (!this->TopologyPacked)
      {
        xors[t] = x;
      }
    }
    if (this->TopologyPacked)
    {
      this->TetXor->ReleaseGraphicsResources(context);
    }
    else if (!this->TetXor->Upload(context, xors.data(), numTets, vtkTetBufferTexture::R32I))
    {
      return fail("tets", this->TetXor);
    }
    if (!this->Neighbors->Upload(
          context, sortedNeighbors.data(), numTets, vtkTetBufferTexture::RGBA32I))
    {
      return fail("tet neighbours", this->Neighbors);
    }
  }
  if (layout & VERTICES)
  {
    if (!this->Vertices->Upload(context, tets.data(), numTets, vtkTetBufferTexture::RGBA32I))
    {
      return fail("tets", this->Vertices);
    }
  }
  if (layout & BOUNDARY)
  {
    const auto& faces = mesh->GetBoundaryFaces();
    std::vector<std::array<int, 4>> boundary(faces.size());
    for (size_t i = 0; i < faces.size(); ++i)
    {
      const int t = faces[i] / 4;
      const std::array<int, 3> f = mesh->GetFaceVertices(t, faces[i] % 4);
      boundary[i] = { t, f[0], f[1], f[2] };
    }
    // The entry pass draws three vertices per face and its ids travel as
    // floats through the rasterizer: keep them exact.
    if (3 * faces.size() >= (1u << 24))
    {
      this->LastError = "the mesh has more than 5.5 million boundary faces";
      return false;
    }
    if (!this->Boundary->Upload(
          context, boundary.data(), boundary.size(), vtkTetBufferTexture::RGBA32I))
    {
      return fail("boundary faces", this->Boundary);
    }
    this->NumberOfBoundaryFaces = static_cast<vtkIdType>(faces.size());
  }
  ++this->GeometryUploads;
  return true;
}

//------------------------------------------------------------------------------
bool vtkTetMeshBuffers::Update(vtkOpenGLRenderWindow* context, vtkTetMesh* mesh, int layout,
  const std::vector<float>& scalars, bool cellScalars, vtkMTimeType scalarsTime)
{
  this->LastError.clear();
  this->LastUploadBytes = 0;
  const bool contextChanged = !this->Points->IsReady(context);
  const bool geometryChanged = contextChanged || mesh != this->LastMesh ||
    mesh->GetMTime() != this->LastMeshTime || layout != this->LastLayout;
  if (geometryChanged)
  {
    if (!this->UploadGeometry(context, mesh, layout))
    {
      this->LastMesh = nullptr;
      return false;
    }
    this->LastMesh = mesh;
    this->LastMeshTime = mesh->GetMTime();
    this->LastLayout = layout;
    this->LastUploadBytes += this->GetGPUMemoryBytes() - this->Scalars->GetBytes();
  }
  if (geometryChanged || scalarsTime != this->LastScalarsTime || cellScalars != this->CellScalars)
  {
    std::vector<float> values(scalars);
    for (float& v : values)
    {
      if (!std::isfinite(v))
      {
        v = MissingScalar;
      }
    }
    if (!this->Scalars->Upload(context, values.data(), values.size(), vtkTetBufferTexture::R32F))
    {
      this->LastError = std::string("the scalars ") + this->Scalars->GetLastError();
      this->LastScalarsTime = 0;
      return false;
    }
    this->LastScalarsTime = scalarsTime;
    this->CellScalars = cellScalars;
    this->LastUploadBytes += this->Scalars->GetBytes();
    ++this->ScalarUploads;
  }
  return true;
}

//------------------------------------------------------------------------------
std::string vtkTetMeshBuffers::GetShaderDefines() const
{
  std::string defines = this->PointsPacked ? "#define TET_POINTS_RGB32F\n" : "";
  if (this->TopologyPacked && (this->LastLayout & WALK))
  {
    defines += "#define TET_PACKED_TOPOLOGY\n";
  }
  if (this->CellScalars)
  {
    defines += "#define TET_CELL_SCALARS\n";
  }
  return defines;
}

//------------------------------------------------------------------------------
void vtkTetMeshBuffers::Activate(vtkShaderProgram* program)
{
  struct Binding
  {
    vtkTetBufferTexture* Buffer;
    const char* Name;
    int Layout;
  };
  const Binding bindings[] = { { this->Points, "tetPoints", 0 },
    { this->Scalars, "tetScalars", 0 }, { this->TetXor, "tetXor", WALK },
    { this->Neighbors, "tetNeighbors", WALK }, { this->Vertices, "tetVertices", VERTICES },
    { this->Boundary, "tetBoundary", BOUNDARY } };
  for (const Binding& b : bindings)
  {
    const bool inLayout = b.Layout == 0 || (this->LastLayout & b.Layout);
    if (inLayout && b.Buffer->GetBytes() > 0 && program->IsUniformUsed(b.Name))
    {
      b.Buffer->Activate();
      program->SetUniformi(b.Name, b.Buffer->GetTextureUnit());
    }
  }
}

//------------------------------------------------------------------------------
void vtkTetMeshBuffers::Deactivate()
{
  for (vtkTetBufferTexture* b :
    { this->Points.Get(), this->Scalars.Get(), this->TetXor.Get(), this->Neighbors.Get(),
      this->Vertices.Get(), this->Boundary.Get() })
  {
    b->Deactivate();
  }
}

//------------------------------------------------------------------------------
void vtkTetMeshBuffers::ReleaseGraphicsResources(vtkWindow* window)
{
  for (vtkTetBufferTexture* b :
    { this->Points.Get(), this->Scalars.Get(), this->TetXor.Get(), this->Neighbors.Get(),
      this->Vertices.Get(), this->Boundary.Get() })
  {
    b->ReleaseGraphicsResources(window);
  }
  this->LastMesh = nullptr;
  this->LastScalarsTime = 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkTetMeshBuffers::GetGPUMemoryBytes() const
{
  vtkIdType bytes = 0;
  for (vtkTetBufferTexture* b :
    { this->Points.Get(), this->Scalars.Get(), this->TetXor.Get(), this->Neighbors.Get(),
      this->Vertices.Get(), this->Boundary.Get() })
  {
    bytes += b->GetBytes();
  }
  return bytes;
}

//------------------------------------------------------------------------------
void vtkTetMeshBuffers::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GPUMemoryBytes: " << this->GetGPUMemoryBytes() << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
}
