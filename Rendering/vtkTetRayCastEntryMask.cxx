#include "vtkTetRayCastEntryMask.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h"
#include "vtkTetBufferTexture.h"
#include "vtkTetGLUtilities.h"
#include "vtkTetMesh.h"
#include "vtkTetSharedConstants.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

#include "vtkTetRayCastMaskFS.h"

vtkStandardNewMacro(vtkTetRayCastEntryMask);

//------------------------------------------------------------------------------
vtkTetRayCastEntryMask::vtkTetRayCastEntryMask() = default;

vtkTetRayCastEntryMask::~vtkTetRayCastEntryMask() = default;

//------------------------------------------------------------------------------
bool vtkTetRayCastEntryMask::Prepare(vtkOpenGLRenderWindow* context, int tilesX, int tilesY)
{
  if (this->Context != context)
  {
    this->ReleaseGraphicsResources(this->Context);
    this->Context = context;
  }
  if (!this->Quad)
  {
    // Built once per context: a shader that does not compile stays failed
    // (the entry passes then draw every face) rather than recompiling each
    // peel.
    this->Quad = std::make_unique<vtkOpenGLQuadHelper>(
      context, nullptr, vtkTetGLUtilities::ComposeShader(vtkTetRayCastMaskFS).c_str(), "");
  }
  if (!this->Quad->Program)
  {
    return false;
  }
  if (this->FlagsFBO && tilesX == this->TilesX && tilesY == this->TilesY)
  {
    return true;
  }
  vtkTetGLUtilities::Release(context, this->FlagsFBO, this->Flags);
  this->TilesX = tilesX;
  this->TilesY = tilesY;
  this->Flags = vtkTetGLUtilities::NewTexture(context);
  if (!this->Flags->Allocate2D(tilesX, tilesY, 1, VTK_UNSIGNED_CHAR))
  {
    return false;
  }
  this->FlagsFBO = vtkTetGLUtilities::NewFramebuffer(context, { this->Flags });
  return this->FlagsFBO != nullptr;
}

//------------------------------------------------------------------------------
void vtkTetRayCastEntryMask::BeginFrame(vtkTetMesh* mesh, const double center[3], double scale,
  const glm::dmat4& mvp, const glm::dvec4& eye, int width, int height, float growPixels)
{
  this->Mesh = mesh;
  this->Center = glm::dvec3(center[0], center[1], center[2]);
  this->Scale = scale;
  this->MVP = mvp;
  this->Eye = eye;
  this->Width = width;
  this->Height = height;
  this->GrowPixels = growPixels;
  this->Projected = false;
}

//------------------------------------------------------------------------------
void vtkTetRayCastEntryMask::ProjectFaces()
{
  const std::vector<int>& faces = this->Mesh->GetBoundaryFaces();
  const std::vector<double>& points = this->Mesh->GetPoints();
  this->Boxes.resize(faces.size());
  this->Kind.assign(faces.size(), Always);
  glm::dmat4 absMVP;
  for (int c = 0; c < 4; ++c)
  {
    absMVP[c] = glm::abs(this->MVP[c]);
  }
  const glm::dvec2 viewport(this->Width, this->Height);
  const double pixels = 0.5 * std::max(this->Width, this->Height);
  const glm::dvec3 eye(this->Eye);
  for (size_t i = 0; i < faces.size(); ++i)
  {
    const std::array<int, 3> f = this->Mesh->GetFaceVertices(faces[i] / 4, faces[i] % 4);
    // The very floats the GPU holds (vtkTetMeshBuffers), so that the
    // tolerance below bounds the only difference: the arithmetic.
    glm::dvec3 p[3];
    for (int k = 0; k < 3; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        p[k][i] = static_cast<float>((points[3 * f[k] + i] - this->Center[i]) / this->Scale);
      }
    }
    // The entry vertex shader's back-face test, with four times its
    // tolerance (which bounds its own rounding): a face it keeps is kept.
    const glm::dvec3 outward = glm::cross(p[1] - p[0], p[2] - p[0]);
    const glm::dvec3 toEye = eye - this->Eye.w * p[0];
    const double tolerance = glm::length(p[1] - p[0]) * glm::length(p[2] - p[0]) *
      (TET_FACING_TOLERANCE_EDGES * glm::length(toEye) +
        TET_FACING_TOLERANCE_EYE * (glm::length(eye) + this->Eye.w * glm::length(p[0])));
    if (glm::dot(outward, toEye) < -4.0 * tolerance)
    {
      this->Kind[i] = Never;
      continue;
    }
    // Near or behind the eye the shader grows faces in 3D (or by a large
    // rounding bound): always drawn.  Elsewhere its growth moves a corner by
    // at most max(growPixels, rounding) / sin(half the corner's angle),
    // capped at 32 pixels; the rounding is below a pixel there.
    glm::dvec2 w[3];
    bool nearEye = false;
    for (int k = 0; k < 3; ++k)
    {
      const glm::dvec4 c = this->MVP * glm::dvec4(p[k], 1.0);
      if (!(c.w > 0.0))
      {
        nearEye = true;
        break;
      }
      const glm::dvec2 ndc = glm::dvec2(c) / c.w;
      const glm::dvec4 terms = absMVP * glm::dvec4(glm::abs(p[k]), 1.0);
      const double rounding = TET_WINDOW_ROUNDING_GROWTH * TET_WINDOW_ROUNDING *
        (std::max(terms.x, terms.y) + std::max(std::abs(ndc.x), std::abs(ndc.y)) * terms.w) / c.w *
        pixels;
      nearEye = nearEye || rounding > 0.5;
      w[k] = (0.5 * ndc + 0.5) * viewport;
    }
    if (nearEye)
    {
      continue;
    }
    double sinHalf = 1.0;
    for (int k = 0; k < 3; ++k)
    {
      const glm::dvec2 toPrev = w[(k + 2) % 3] - w[k];
      const glm::dvec2 toNext = w[(k + 1) % 3] - w[k];
      const double lengths = glm::length(toPrev) * glm::length(toNext);
      const double cosine = lengths > 0.0 ? glm::dot(toPrev, toNext) / lengths : 1.0;
      sinHalf = std::min(sinHalf, std::sqrt(std::max(0.5 - 0.5 * cosine, 0.0)));
    }
    const double grow = std::max(static_cast<double>(this->GrowPixels), 1.0);
    const double margin =
      std::min(TET_MAXIMUM_CORNER_REACH, grow / std::max(sinHalf, 1.0e-6)) + 2.0;
    const glm::dvec2 lo = glm::min(w[0], glm::min(w[1], w[2])) - margin;
    const glm::dvec2 hi = glm::max(w[0], glm::max(w[1], w[2])) + margin;
    if (hi.x < 0.0 || hi.y < 0.0 || lo.x > viewport.x || lo.y > viewport.y)
    {
      this->Kind[i] = Never; // off the frame: no fragments
      continue;
    }
    const glm::dvec2 last(this->TilesX - 1, this->TilesY - 1);
    const glm::dvec2 t0 = glm::clamp(glm::floor(lo / double(Tile)), glm::dvec2(0.0), last);
    const glm::dvec2 t1 = glm::clamp(glm::floor(hi / double(Tile)), glm::dvec2(0.0), last);
    this->Boxes[i] = glm::ivec4(t0.x, t0.y, t1.x, t1.y);
    this->Kind[i] = InBox;
  }
  this->Projected = true;
}

//------------------------------------------------------------------------------
bool vtkTetRayCastEntryMask::FindLiveTiles(
  vtkOpenGLRenderWindow* context, vtkTextureObject* state, vtkTextureObject* entry)
{
  vtkOpenGLState* ostate = context->GetState();
  this->FlagsFBO->Bind();
  this->FlagsFBO->ActivateDrawBuffers(1);
  ostate->vtkglViewport(0, 0, this->TilesX, this->TilesY);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_BLEND);
  vtkShaderProgram* program = this->Quad->Program;
  context->GetShaderCache()->ReadyShaderProgram(program);
  this->Quad->VAO->Bind();
  state->Activate();
  entry->Activate();
  program->SetUniformi("tetState", state->GetTextureUnit());
  program->SetUniformi("tetEntry", entry->GetTextureUnit());
  const int size[2] = { this->Width, this->Height };
  program->SetUniform2i("tetStateSize", size);
  program->SetUniformi("tetTile", Tile);
  this->Quad->Render();
  entry->Deactivate();
  state->Deactivate();

  // The flags come back (a few kilobytes; the entry pass's query waits on
  // the GPU anyway) and are summed, so any box of tiles is four lookups.
  this->FlagBytes.resize(static_cast<size_t>(this->TilesX) * this->TilesY);
  this->FlagsFBO->Bind(GL_READ_FRAMEBUFFER);
  this->FlagsFBO->ActivateReadBuffer(0);
  vtkTetGLUtilities::ReadPixels(
    ostate, this->TilesX, this->TilesY, GL_RED, GL_UNSIGNED_BYTE, this->FlagBytes.data(), 1);
  const size_t row = static_cast<size_t>(this->TilesX) + 1;
  this->Sums.assign(row * (this->TilesY + 1), 0);
  int live = 0;
  for (int y = 0; y < this->TilesY; ++y)
  {
    int rowSum = 0;
    for (int x = 0; x < this->TilesX; ++x)
    {
      rowSum += this->FlagBytes[static_cast<size_t>(y) * this->TilesX + x] != 0 ? 1 : 0;
      this->Sums[(y + 1) * row + x + 1] = this->Sums[y * row + x + 1] + rowSum;
    }
    live += rowSum;
  }
  return live > 0;
}

//------------------------------------------------------------------------------
int vtkTetRayCastEntryMask::ListFaces(
  vtkOpenGLRenderWindow* context, vtkTextureObject* state, vtkTextureObject* entry)
{
  this->Failed = false;
  this->Listed.clear();
  const int tilesX = (this->Width + Tile - 1) / Tile;
  const int tilesY = (this->Height + Tile - 1) / Tile;
  if (!this->Mesh || !this->Prepare(context, tilesX, tilesY))
  {
    this->Failed = true;
    return -1;
  }
  if (!this->FindLiveTiles(context, state, entry))
  {
    return 0;
  }
  // Past this many faces, projecting them on the CPU every frame would cost
  // more than drawing them all.
  if (!this->Listing || this->Mesh->GetNumberOfBoundaryFaces() > MaximumFaces)
  {
    return -1;
  }
  if (!this->Projected)
  {
    this->ProjectFaces();
  }
  const size_t row = static_cast<size_t>(this->TilesX) + 1;
  auto sum = [this, row](int x, int y) { return this->Sums[y * row + x]; };
  for (size_t i = 0; i < this->Kind.size(); ++i)
  {
    const glm::ivec4& b = this->Boxes[i];
    const bool listed = this->Kind[i] == Always ||
      (this->Kind[i] == InBox &&
        sum(b.z + 1, b.w + 1) - sum(b.x, b.w + 1) - sum(b.z + 1, b.y) + sum(b.x, b.y) > 0);
    if (listed)
    {
      this->Listed.push_back(static_cast<int>(i));
    }
  }
  if (this->Listed.empty())
  {
    return 0;
  }
  if (!this->FaceList)
  {
    this->FaceList = vtkSmartPointer<vtkTetBufferTexture>::New();
  }
  if (!this->FaceList->Upload(
        context, this->Listed.data(), this->Listed.size(), vtkTetBufferTexture::R32I))
  {
    this->Failed = true;
    return -1;
  }
  return static_cast<int>(this->Listed.size());
}

//------------------------------------------------------------------------------
void vtkTetRayCastEntryMask::Activate(vtkShaderProgram* program)
{
  this->FaceList->Activate();
  program->SetUniformi("tetEntryFaceList", this->FaceList->GetTextureUnit());
}

//------------------------------------------------------------------------------
void vtkTetRayCastEntryMask::Deactivate()
{
  if (this->FaceList)
  {
    this->FaceList->Deactivate();
  }
}

//------------------------------------------------------------------------------
void vtkTetRayCastEntryMask::ReleaseGraphicsResources(vtkWindow* window)
{
  if (window && this->Context && window != this->Context)
  {
    return;
  }
  // Without a live context (the window went away without telling us), the
  // objects are only dropped: theirs went with it.
  if (this->Context)
  {
    if (this->Quad)
    {
      this->Quad->ReleaseGraphicsResources(this->Context);
    }
    vtkTetGLUtilities::Release(this->Context, this->FlagsFBO, this->Flags, this->FaceList);
  }
  this->Quad.reset();
  this->FlagsFBO = nullptr;
  this->Flags = nullptr;
  this->FaceList = nullptr;
  this->TilesX = this->TilesY = 0;
  this->Context = nullptr;
}

//------------------------------------------------------------------------------
void vtkTetRayCastEntryMask::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tiles: " << this->TilesX << " x " << this->TilesY << "\n";
}
