#include "vtkTetMeshBuffers.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTetBufferTexture.h"
#include "vtkTetMesh.h"
#include "vtkTetScalarMerge.h"

#include <algorithm>
#include <array>
#include <cmath>

vtkStandardNewMacro(vtkTetMeshBuffers);

namespace
{
bool GPUScalarMerge = true;
}

//------------------------------------------------------------------------------
void vtkTetMeshBuffers::SetGPUScalarMerge(bool enabled)
{
  GPUScalarMerge = enabled;
}

//------------------------------------------------------------------------------
bool vtkTetMeshBuffers::GetGPUScalarMerge()
{
  return GPUScalarMerge;
}

//------------------------------------------------------------------------------
vtkTetMeshBuffers::vtkTetMeshBuffers()
{
  this->Points = vtkSmartPointer<vtkTetBufferTexture>::New();
  this->Scalars = vtkSmartPointer<vtkTetBufferTexture>::New();
  this->TetXor = vtkSmartPointer<vtkTetBufferTexture>::New();
  this->Neighbors = vtkSmartPointer<vtkTetBufferTexture>::New();
  this->Vertices = vtkSmartPointer<vtkTetBufferTexture>::New();
  this->Boundary = vtkSmartPointer<vtkTetBufferTexture>::New();
  this->ScalarMerge = vtkSmartPointer<vtkTetScalarMerge>::New();
}

vtkTetMeshBuffers::~vtkTetMeshBuffers() = default;

//------------------------------------------------------------------------------
bool vtkTetMeshBuffers::UploadPoints(
  vtkOpenGLRenderWindow* context, vtkTetMesh* mesh, const std::vector<float>* pointScalars)
{
  const std::vector<double>& pts = mesh->GetPoints();
  const size_t numPoints = pts.size() / 3;
  std::vector<float> points(4 * numPoints);
  for (size_t i = 0; i < numPoints; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double v = (pts[3 * i + k] - this->Center[k]) / this->Scale;
      points[4 * i + k] = std::isfinite(v) ? static_cast<float>(v) : 0.0f;
    }
    points[4 * i + 3] = pointScalars && i < pointScalars->size() ? (*pointScalars)[i] : 0.0f;
  }
  if (!this->Points->Upload(context, points.data(), numPoints, vtkTetBufferTexture::RGBA32F))
  {
    this->LastError = std::string("the mesh's points ") + this->Points->GetLastError();
    return false;
  }
  this->LastUploadBytes += this->Points->GetBytes();
  return true;
}

//------------------------------------------------------------------------------
bool vtkTetMeshBuffers::UploadGeometry(vtkOpenGLRenderWindow* context, vtkTetMesh* mesh,
  int layout, const std::vector<float>* pointScalars)
{
  const double* b = mesh->GetBounds();
  double extent = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    this->Center[i] = 0.5 * (b[2 * i] + b[2 * i + 1]);
    extent = std::max(extent, b[2 * i + 1] - b[2 * i]);
  }
  this->Scale = (extent > 0.0 && std::isfinite(extent)) ? 0.5 * extent : 1.0;
  if (!this->UploadPoints(context, mesh, pointScalars))
  {
    return false;
  }
  auto fail = [this](const char* what, vtkTetBufferTexture* buffer) {
    this->LastError = std::string("the mesh's ") + what + " " + buffer->GetLastError();
    return false;
  };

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
  for (vtkTetBufferTexture* t : { this->TetXor.Get(), this->Neighbors.Get(), this->Vertices.Get(),
         this->Boundary.Get() })
  {
    this->LastUploadBytes += t->GetBytes();
  }
  ++this->GeometryUploads;
  return true;
}

//------------------------------------------------------------------------------
bool vtkTetMeshBuffers::UploadScalars(vtkOpenGLRenderWindow* context, vtkTetMesh* mesh,
  const std::vector<float>& values, bool cellScalars, bool geometryUploaded)
{
  if (cellScalars)
  {
    if (!this->Scalars->Upload(context, values.data(), values.size(), vtkTetBufferTexture::R32F))
    {
      this->LastError = std::string("the scalars ") + this->Scalars->GetLastError();
      return false;
    }
    this->LastUploadBytes += this->Scalars->GetBytes();
    return true;
  }
  this->Scalars->ReleaseGraphicsResources(context); // point scalars live in the points' w
  if (geometryUploaded)
  {
    return true; // UploadGeometry() wrote them
  }
  // Only the scalars travel; the GPU writes them into a new points buffer.
  const vtkIdType numPoints = mesh->GetNumberOfPoints();
  vtkNew<vtkTetBufferTexture> staging;
  auto merged = vtkSmartPointer<vtkTetBufferTexture>::New();
  if (!staging->Upload(context, values.data(), values.size(), vtkTetBufferTexture::R32F))
  {
    this->LastError = std::string("the scalars ") + staging->GetLastError();
    return false;
  }
  this->LastUploadBytes += 4 * static_cast<vtkIdType>(values.size());
  const bool ok = GPUScalarMerge && static_cast<vtkIdType>(values.size()) == numPoints &&
    merged->Upload(context, nullptr, values.size(), vtkTetBufferTexture::RGBA32F) &&
    this->ScalarMerge->Merge(context, this->Points, staging, merged, numPoints);
  staging->ReleaseGraphicsResources(context);
  if (ok)
  {
    this->Points->ReleaseGraphicsResources(context);
    this->Points = merged;
    return true;
  }
  merged->ReleaseGraphicsResources(context);
  // No GPU pass (or no memory for a second buffer): the points travel too.
  vtkDebugMacro("Scalar merge failed (" << this->ScalarMerge->GetLastError()
                                        << "); uploading the points with the scalars.");
  return this->UploadPoints(context, mesh, &values);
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
  const bool scalarsChanged =
    geometryChanged || scalarsTime != this->LastScalarsTime || cellScalars != this->CellScalars;
  std::vector<float> values;
  if (scalarsChanged)
  {
    values = scalars;
    for (float& v : values)
    {
      if (!std::isfinite(v))
      {
        v = MissingScalar;
      }
    }
  }
  if (geometryChanged)
  {
    if (!this->UploadGeometry(context, mesh, layout, cellScalars ? nullptr : &values))
    {
      this->LastMesh = nullptr;
      return false;
    }
    this->LastMesh = mesh;
    this->LastMeshTime = mesh->GetMTime();
    this->LastLayout = layout;
  }
  if (scalarsChanged)
  {
    if (!this->UploadScalars(context, mesh, values, cellScalars, geometryChanged))
    {
      this->LastScalarsTime = 0;
      return false;
    }
    this->LastScalarsTime = scalarsTime;
    this->CellScalars = cellScalars;
    ++this->ScalarUploads;
  }
  return true;
}

//------------------------------------------------------------------------------
std::string vtkTetMeshBuffers::GetShaderDefines() const
{
  std::string defines;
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
  this->ScalarMerge->ReleaseGraphicsResources(window);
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
