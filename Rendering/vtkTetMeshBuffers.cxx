#include "vtkTetMeshBuffers.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkTetBufferTexture.h"
#include "vtkTetGLUtilities.h"
#include "vtkTetMesh.h"
#include "vtkTetScalarMerge.h"
#include "vtkTetSharedConstants.h"
#include "vtk_glew.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

vtkStandardNewMacro(vtkTetMeshBuffers);

static_assert(vtkTetMeshBuffers::MissingScalar > TET_MISSING_SCALAR_ABOVE,
  "the shaders must read the sentinel as a missing scalar");

namespace
{
bool GPUScalarMerge = true;
int CompactLayouts = 2;

// The fewest bits (at least 1) that hold `values` distinct values.
int BitsFor(vtkIdType values)
{
  int bits = 1;
  while (bits < 62 && (vtkIdType(1) << bits) < values)
  {
    ++bits;
  }
  return bits;
}

// Uploads `texels` texels of `format` into `buffer` a chunk at a time:
// fill(first, count, words) writes texels first .. first + count - 1 into
// zeroed 32-bit words.  The CPU then holds one chunk, not a second copy of
// a buffer that on a 20-million-tet mesh is 250 MB (the GL keeps its own).
template <typename Fill>
bool UploadInChunks(vtkOpenGLRenderWindow* context, vtkTetBufferTexture* buffer, size_t texels,
  int format, Fill fill)
{
  if (!buffer->Upload(context, nullptr, texels, format))
  {
    return false;
  }
  const size_t texelBytes = vtkTetBufferTexture::GetTexelBytes(format);
  const size_t chunk = std::min<size_t>(texels, size_t(1) << 18);
  std::vector<uint32_t> words(chunk * texelBytes / 4);
  vtkTetGLUtilities::DrainErrors();
  glBindBuffer(GL_TEXTURE_BUFFER, buffer->GetBufferHandle());
  for (size_t first = 0; first < texels; first += chunk)
  {
    const size_t count = std::min(chunk, texels - first);
    std::fill(words.begin(), words.end(), 0u);
    vtkSMPTools::For(0, count, [&](size_t begin, size_t end) {
      fill(first + begin, end - begin, words.data() + begin * texelBytes / 4);
    });
    glBufferSubData(GL_TEXTURE_BUFFER, static_cast<GLintptr>(first * texelBytes),
      static_cast<GLsizeiptr>(count * texelBytes), words.data());
  }
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  if (glGetError() != GL_NO_ERROR)
  {
    buffer->ReleaseGraphicsResources(context);
    return false;
  }
  return true;
}

// Writes the low `count` bits of `value` at bit `first` of a little-endian
// bit string of 32-bit words (which starts zeroed); tetBitField() reads them.
void PutBits(uint32_t* words, int first, int count, uint32_t value)
{
  const int i = first / 32;
  const int shift = first % 32;
  words[i] |= value << shift;
  if (shift + count > 32)
  {
    words[i + 1] |= value >> (32 - shift);
  }
}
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
void vtkTetMeshBuffers::SetCompactLayouts(int level)
{
  CompactLayouts = std::min(std::max(level, 0), 2);
}

//------------------------------------------------------------------------------
int vtkTetMeshBuffers::GetCompactLayouts()
{
  return CompactLayouts;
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
  auto fill = [&](size_t first, size_t count, uint32_t* words) {
    float* points = reinterpret_cast<float*>(words);
    for (size_t j = 0; j < count; ++j)
    {
      const size_t i = first + j;
      for (int k = 0; k < 3; ++k)
      {
        const double v = (pts[3 * i + k] - this->Center[k]) / this->Scale;
        points[4 * j + k] = std::isfinite(v) ? static_cast<float>(v) : 0.0f;
      }
      points[4 * j + 3] = pointScalars && i < pointScalars->size() ? (*pointScalars)[i] : 0.0f;
    }
  };
  if (!UploadInChunks(context, this->Points, numPoints, vtkTetBufferTexture::RGBA32F, fill))
  {
    return this->Fail("points", this->Points);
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
  const bool rgb32 = vtkTetBufferTexture::SupportsRGB32I(context);
  if ((layout & WALK) && !this->UploadTopology(context, mesh, rgb32))
  {
    return false;
  }
  if ((layout & VERTICES) && !this->UploadVertexIds(context, mesh, rgb32))
  {
    return false;
  }
  if ((layout & BOUNDARY) && !this->UploadBoundaryFaces(context, mesh))
  {
    return false;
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
bool vtkTetMeshBuffers::Fail(const char* what, vtkTetBufferTexture* buffer)
{
  const std::string why = buffer->GetLastError();
  this->LastError = std::string("the mesh's ") + what + " " +
    (why.empty() ? "could not be written (out of GPU memory?)" : why);
  return false;
}

//------------------------------------------------------------------------------
bool vtkTetMeshBuffers::UploadTopology(
  vtkOpenGLRenderWindow* context, vtkTetMesh* mesh, bool rgb32)
{
  const auto& tets = mesh->GetTets();
  const size_t numTets = tets.size();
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
  // Each neighbour id takes NeighborBits bits (its top two values stand
  // for -1 and -2) and the XOR of the vertex ids XorBits, packed into one
  // texel of 3 or 4 words: the whole topology of a tet is one fetch per
  // step.  Meshes too large for 4 words get the XOR and the neighbours
  // in separate buffers (20 bytes per tet, two fetches).
  const vtkIdType numPoints = mesh->GetNumberOfPoints();
  this->NeighborBits = BitsFor(static_cast<vtkIdType>(numTets) + 2);
  this->XorBits = BitsFor(numPoints);
  const int bits = 4 * this->NeighborBits + this->XorBits;
  const bool packable = this->NeighborBits <= 30 && this->XorBits <= 31;
  this->TopologyWords = 0;
  if (packable && bits <= 96 && CompactLayouts >= 2 && rgb32)
  {
    this->TopologyWords = 3;
  }
  else if (packable && bits <= 128 && CompactLayouts >= 1)
  {
    this->TopologyWords = 4;
  }
  const int words = this->TopologyWords;
  const int nb = this->NeighborBits;
  const int xorBits = this->XorBits;
  // Tet t's neighbours, slot k the one opposite the k-th smallest vertex
  // id (the shader finds it by ranking the four ids it knows); returns the
  // XOR of its vertex ids.
  auto topology = [&](size_t t, std::array<int, 4>& slots) {
    const auto& v = tets[t];
    std::array<int, 4> order = { 0, 1, 2, 3 };
    std::sort(order.begin(), order.end(), [&v](int i, int j) { return v[i] < v[j]; });
    for (int k = 0; k < 4; ++k)
    {
      slots[k] = nbrs[t][order[k]] >= 0 ? nbrs[t][order[k]]
                                         : ((hullSides[t] >> order[k]) & 1 ? -2 : -1);
    }
    return v[0] ^ v[1] ^ v[2] ^ v[3];
  };
  if (words)
  {
    this->TetXor->ReleaseGraphicsResources(context);
    auto fill = [&](size_t first, size_t count, uint32_t* out) {
      for (size_t j = 0; j < count; ++j)
      {
        std::array<int, 4> slots;
        const int x = topology(first + j, slots);
        uint32_t* w = out + words * j;
        for (int k = 0; k < 4; ++k)
        {
          const int n = slots[k];
          PutBits(w, k * nb, nb, n >= 0 ? static_cast<uint32_t>(n) : (1u << nb) + n);
        }
        PutBits(w, 4 * nb, xorBits, static_cast<uint32_t>(x));
      }
    };
    if (!UploadInChunks(context, this->Neighbors, numTets,
          words == 3 ? vtkTetBufferTexture::RGB32I : vtkTetBufferTexture::RGBA32I, fill))
    {
      return this->Fail("tet neighbours", this->Neighbors);
    }
    return true;
  }
  std::vector<int> xors(numTets);
  std::vector<std::array<int, 4>> wide(numTets);
  vtkSMPTools::For(0, numTets, [&](size_t begin, size_t end) {
    for (size_t t = begin; t < end; ++t)
    {
      xors[t] = topology(t, wide[t]);
    }
  });
  if (!this->TetXor->Upload(context, xors.data(), numTets, vtkTetBufferTexture::R32I))
  {
    return this->Fail("tets", this->TetXor);
  }
  if (!this->Neighbors->Upload(context, wide.data(), numTets, vtkTetBufferTexture::RGBA32I))
  {
    return this->Fail("tet neighbours", this->Neighbors);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkTetMeshBuffers::UploadVertexIds(
  vtkOpenGLRenderWindow* context, vtkTetMesh* mesh, bool rgb32)
{
  const auto& tets = mesh->GetTets();
  const size_t numTets = tets.size();
  // Four ids of VertexBits bits in three words where they fit.
  const int vb = BitsFor(mesh->GetNumberOfPoints());
  this->VertexBits = (4 * vb <= 96 && CompactLayouts >= 2 && rgb32) ? vb : 0;
  bool uploaded;
  if (this->VertexBits)
  {
    auto fill = [&](size_t first, size_t count, uint32_t* out) {
      for (size_t j = 0; j < count; ++j)
      {
        for (int k = 0; k < 4; ++k)
        {
          PutBits(out + 3 * j, k * vb, vb, static_cast<uint32_t>(tets[first + j][k]));
        }
      }
    };
    uploaded = UploadInChunks(context, this->Vertices, numTets, vtkTetBufferTexture::RGB32I, fill);
  }
  else
  {
    uploaded =
      this->Vertices->Upload(context, tets.data(), numTets, vtkTetBufferTexture::RGBA32I);
  }
  if (!uploaded)
  {
    return this->Fail("tets", this->Vertices);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkTetMeshBuffers::UploadBoundaryFaces(vtkOpenGLRenderWindow* context, vtkTetMesh* mesh)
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
    return this->Fail("boundary faces", this->Boundary);
  }
  this->NumberOfBoundaryFaces = static_cast<vtkIdType>(faces.size());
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
  if (this->TopologyWords && (this->LastLayout & WALK))
  {
    defines += "#define TET_TOPOLOGY_WORDS " + std::to_string(this->TopologyWords) +
      "\n#define TET_NEIGHBOR_BITS " + std::to_string(this->NeighborBits) +
      "\n#define TET_XOR_BITS " + std::to_string(this->XorBits) + "\n";
  }
  if (this->VertexBits && (this->LastLayout & VERTICES))
  {
    defines += "#define TET_VERTEX_BITS " + std::to_string(this->VertexBits) + "\n";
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
