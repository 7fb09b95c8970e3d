#include "vtkGPUCellProjectionMapper.h"

#include "vtkCamera.h"
#include "vtkIdTypeArray.h"
#include "vtkMPVONCVisibilitySort.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLIndexBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkTetBufferTexture.h"
#include "vtkTetCompositePass.h"
#include "vtkTetFrame.h"
#include "vtkTetGLUtilities.h"
#include "vtkTetLighting.h"
#include "vtkTetMesh.h"
#include "vtkTetMeshBuffers.h"
#include "vtkTetOpaqueDepth.h"
#include "vtkTetPreIntegrationTable.h"
#include "vtkTetSharedConstants.h"
#include "vtkTetTransferFunction.h"
#include "vtkTextureObject.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVisibilitySort.h"
#include "vtkVolume.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include "vtkTetCompositeFS.h"
#include "vtkTetProjectionFS.h"
#include "vtkTetProjectionVS.h"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkGPUCellProjectionMapper);

namespace
{
// The most tets the draws can address: 4 vertex ids per tet (GLint).
constexpr vtkIdType MaximumDrawnTets = VTK_INT_MAX / 4;

// Tets per draw: their 4 * ChunkTets corners fit 16-bit indices (short of
// 0xFFFF, the fixed primitive-restart index), and one index buffer of that
// size serves every draw through its base vertex.
constexpr vtkIdType ChunkTets = 16383;

// The 4 faces of the tets in a chunk as triangles of their corners
// (vtkTetMesh::FaceVertexIndex: counter-clockwise seen from outside).
std::vector<unsigned short> ChunkFaceIndices()
{
  std::vector<unsigned short> indices;
  indices.reserve(static_cast<size_t>(12 * ChunkTets));
  for (vtkIdType t = 0; t < ChunkTets; ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        indices.push_back(static_cast<unsigned short>(4 * t + vtkTetMesh::FaceVertexIndex[f][c]));
      }
    }
  }
  return indices;
}
}

//------------------------------------------------------------------------------
// The GL objects of one context: the target, the programs, the order.
class vtkGPUCellProjectionMapper::Internals
{
public:
  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  int Width = 0;
  int Height = 0;
  vtkSmartPointer<vtkTextureObject> Accum;
  vtkSmartPointer<vtkOpenGLFramebufferObject> FBO;
  vtkNew<vtkTetOpaqueDepth> OpaqueDepth;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> EmptyVAO;
  vtkSmartPointer<vtkOpenGLIndexBufferObject> FaceIndices;
  vtkShaderProgram* DrawProgram = nullptr; // owned by the shader cache
  std::string DrawVariant;
  float GrowPixels = 0.0625f; // each tet's growth, see vtkTetProjectionVS
  vtkNew<vtkTetCompositePass> Composite;
  vtkSmartPointer<vtkTetBufferTexture> Order = vtkSmartPointer<vtkTetBufferTexture>::New();

  // What the uploaded order came from, to skip uploading the same again.
  vtkVisibilitySort* OrderSort = nullptr;
  vtkIdType OrderVersion = 0;
  vtkIdType OrderDrawn = 0; // DrawableGeneration of a filtered order, 0: unfiltered
  size_t OrderSize = 0;
  int OrderFront = -1;
  int OrderBack = -1;

  bool Resize(int w, int h)
  {
    if (w == this->Width && h == this->Height && this->FBO)
    {
      return true;
    }
    this->ReleaseTargets();
    this->Width = w;
    this->Height = h;
    this->Accum = vtkTetGLUtilities::NewRenderTarget(this->Context, w, h, 4);
    this->FBO = vtkTetGLUtilities::NewFramebuffer(this->Context, { this->Accum });
    return this->FBO != nullptr;
  }

  void ReleaseTargets()
  {
    vtkWindow* w = this->Context;
    vtkTetGLUtilities::Release(w, this->FBO, this->Accum);
    this->OpaqueDepth->ReleaseGraphicsResources(w);
    this->Width = this->Height = 0;
  }

  void Release()
  {
    if (this->Context)
    {
      this->Context->MakeCurrent();
      this->ReleaseTargets();
      this->Composite->ReleaseGraphicsResources(this->Context);
      if (this->EmptyVAO)
      {
        this->EmptyVAO->ReleaseGraphicsResources();
      }
      if (this->FaceIndices)
      {
        this->FaceIndices->ReleaseGraphicsResources();
      }
    }
    this->Order->ReleaseGraphicsResources(this->Context);
    this->EmptyVAO = nullptr;
    this->FaceIndices = nullptr;
    this->DrawProgram = nullptr;
    this->DrawVariant.clear();
    this->OrderSort = nullptr;
    this->OrderVersion = 0;
    this->Width = this->Height = 0;
    this->Context = nullptr;
  }

  // The shaders depend on the context and on how the buffers are packed.
  bool Prepare(vtkOpenGLRenderWindow* context, vtkGPUCellProjectionMapper* self)
  {
    const std::string variant = self->GetShaderVariant();
    if (this->Context == context && this->DrawProgram && variant == this->DrawVariant)
    {
      return true;
    }
    this->Release();
    this->Context = context;
    context->MakeCurrent();
    const std::string vs = self->ComposeShader(vtkTetProjectionVS);
    const std::string fs = self->ComposeShader(vtkTetProjectionFS);
    this->DrawProgram = context->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), "");
    this->DrawVariant = variant;
    const bool composite =
      this->Composite->Prepare(context, self->ComposeShader(vtkTetCompositeFS));
    this->EmptyVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    this->FaceIndices = vtkSmartPointer<vtkOpenGLIndexBufferObject>::New();
    // The element buffer binding is the bound VAO's: ours, not the scene's.
    this->EmptyVAO->Bind();
    const bool indices =
      this->FaceIndices->Upload(ChunkFaceIndices(), vtkOpenGLBufferObject::ElementArrayBuffer);
    this->EmptyVAO->Release();
    GLint subpixelBits = 4; // the least GL allows
    glGetIntegerv(GL_SUBPIXEL_BITS, &subpixelBits);
    // 16 snapping steps, at least 1/16 pixel whatever a driver says (as the
    // ray caster's entry faces, vtkTetRayCastEntryVS).
    this->GrowPixels =
      std::max(16.0f / static_cast<float>(1 << std::min(std::max(subpixelBits, 4), 12)), 0.0625f);
    return indices && composite && this->DrawProgram;
  }
};

//------------------------------------------------------------------------------
vtkGPUCellProjectionMapper::vtkGPUCellProjectionMapper()
  : Impl(std::make_unique<Internals>())
{
  this->DefaultSort = vtkSmartPointer<vtkMPVONCVisibilitySort>::New();
  this->DefaultSort->SetTetMesh(this->Mesh);
}

vtkGPUCellProjectionMapper::~vtkGPUCellProjectionMapper()
{
  this->Impl->Release();
}

//------------------------------------------------------------------------------
int vtkGPUCellProjectionMapper::GetBufferLayout() const
{
  return vtkTetMeshBuffers::VERTICES;
}

//------------------------------------------------------------------------------
void vtkGPUCellProjectionMapper::SetVisibilitySort(vtkVisibilitySort* sort)
{
  if (this->Sort != sort)
  {
    this->Sort = sort;
    this->LastRenderProblem.clear();
    this->Modified();
  }
}

vtkVisibilitySort* vtkGPUCellProjectionMapper::GetVisibilitySort()
{
  return this->Sort ? this->Sort.Get() : this->DefaultSort.Get();
}

vtkMPVONCVisibilitySort* vtkGPUCellProjectionMapper::GetMPVONCVisibilitySort()
{
  return this->DefaultSort;
}

//------------------------------------------------------------------------------
void vtkGPUCellProjectionMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (!this->Impl->Context || window == this->Impl->Context)
  {
    this->Impl->Release();
  }
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
const std::vector<int>* vtkGPUCellProjectionMapper::SortTets(
  vtkRenderer* ren, vtkVolume* vol, vtkIdType& version)
{
  version = 0;
  vtkVisibilitySort* sort = this->GetVisibilitySort();
  sort->SetCamera(ren->GetActiveCamera());
  sort->SetModelTransform(vol->GetMatrix());
  sort->SetDirectionToBackToFront();
  const size_t numTets = static_cast<size_t>(this->Mesh->GetNumberOfTets());

  // MPVONC sorts our own mesh and returns tet ids: no per-tet work here.
  if (vtkMPVONCVisibilitySort* mpvonc = vtkMPVONCVisibilitySort::SafeDownCast(sort))
  {
    mpvonc->SetTetMesh(this->Mesh);
    mpvonc->InitTraversal();
    const std::vector<int>& order = mpvonc->GetOrder();
    if (order.size() != numTets)
    {
      return nullptr;
    }
    version = mpvonc->GetNumberOfSorts();
    return &order;
  }

  // Any other sort returns cells of the prepared grid: map them to tets.
  vtkUnstructuredGrid* grid = this->Mesh->GetPreparedGrid();
  if (this->CellToTetMesh != this->Mesh || this->CellToTetTime != this->Mesh->GetMTime())
  {
    const std::vector<vtkIdType>& cells = this->Mesh->GetTetCells();
    this->CellToTet.assign(static_cast<size_t>(grid->GetNumberOfCells()), -1);
    for (size_t t = 0; t < cells.size(); ++t)
    {
      this->CellToTet[static_cast<size_t>(cells[t])] = static_cast<int>(t);
    }
    this->CellToTetMesh = this->Mesh;
    this->CellToTetTime = this->Mesh->GetMTime();
  }
  sort->SetInput(grid);
  sort->InitTraversal();
  this->MappedOrder.clear();
  this->MappedOrder.reserve(numTets);
  this->Seen.assign(numTets, 0);
  this->LastSkippedCells = 0;
  const vtkIdType numCells = static_cast<vtkIdType>(this->CellToTet.size());
  while (vtkIdTypeArray* batch = sort->GetNextCells())
  {
    const vtkIdType n = batch->GetNumberOfTuples();
    const vtkIdType* ids = batch->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const int tet = ids[i] >= 0 && ids[i] < numCells ? this->CellToTet[ids[i]] : -1;
      if (tet < 0 || this->Seen[tet])
      {
        ++this->LastSkippedCells;
        continue;
      }
      this->Seen[tet] = 1;
      this->MappedOrder.push_back(tet);
    }
  }
  if (this->MappedOrder.size() < numTets)
  {
    std::ostringstream msg;
    msg << "The visibility sort (" << sort->GetClassName() << ") returned "
        << this->MappedOrder.size() << " of the mesh's " << numTets
        << " tets; the others are not drawn.";
    this->ReportRenderProblem(msg.str(), true);
  }
  return &this->MappedOrder;
}

//------------------------------------------------------------------------------
vtkIdType vtkGPUCellProjectionMapper::UpdateDrawable()
{
  const vtkIdType numTets = this->Mesh->GetNumberOfTets();
  const vtkMTimeType scalarsTime = this->ScalarsUploadTime.GetMTime();
  const vtkMTimeType functionTime = this->TransferFunction->GetMTime();
  if (this->DrawableMesh == this->Mesh && this->DrawableMeshTime == this->Mesh->GetMTime() &&
    this->DrawableScalarsTime == scalarsTime && this->DrawableFunctionTime == functionTime &&
    static_cast<vtkIdType>(this->Drawable.size()) == numTets)
  {
    return this->DrawableCount;
  }
  this->DrawableMesh = this->Mesh;
  this->DrawableMeshTime = this->Mesh->GetMTime();
  this->DrawableScalarsTime = scalarsTime;
  this->DrawableFunctionTime = functionTime;

  // The runs of TF intervals with any attenuation, as the GPU's floats have
  // them: the shader integrates a piece in interval j only for scalars in
  // [lo_j, hi_j], and one whose attenuation and slope are both 0 there adds
  // exactly 0 (transmission exp(0) = 1, emission cu - cv + (cv - cu) * 1).
  const std::vector<float>& packed = this->TransferFunction->GetPackedIntervals();
  std::vector<float> runLo;
  std::vector<float> runHi;
  for (size_t j = 0; 12 * j + 3 < packed.size(); ++j)
  {
    const float* a = &packed[12 * j];
    if (a[2] == 0.0f && a[3] == 0.0f)
    {
      continue;
    }
    if (!runHi.empty() && runHi.back() >= a[0])
    {
      runHi.back() = std::max(runHi.back(), a[1]);
      continue;
    }
    runLo.push_back(a[0]);
    runHi.push_back(a[1]);
  }

  const std::vector<std::array<int, 4>>& tets = this->Mesh->GetTets();
  const std::vector<float>& scalars = this->ScalarValues;
  const bool cellScalars = this->CellScalars;
  // The order is filtered and uploaded again only if the set changed.
  std::vector<unsigned char> previous;
  previous.swap(this->Drawable);
  this->Drawable.assign(static_cast<size_t>(numTets), 0);
  unsigned char* drawable = this->Drawable.data();
  const size_t runs = runLo.size();
  if (runs > 0 &&
    scalars.size() >= static_cast<size_t>(cellScalars ? numTets : this->Mesh->GetNumberOfPoints()))
  {
    vtkSMPTools::For(0, numTets, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType t = begin; t < end; ++t)
      {
        float lo;
        float hi;
        if (cellScalars)
        {
          lo = hi = scalars[static_cast<size_t>(t)];
        }
        else
        {
          const std::array<int, 4>& v = tets[static_cast<size_t>(t)];
          const float s0 = scalars[v[0]], s1 = scalars[v[1]], s2 = scalars[v[2]],
                      s3 = scalars[v[3]];
          lo = std::min(std::min(s0, s1), std::min(s2, s3));
          hi = std::max(std::max(s0, s1), std::max(s2, s3));
          // A NaN or infinite scalar makes the tet transparent on the GPU.
          if (!std::isfinite(s0 + s1 + s2 + s3))
          {
            continue;
          }
        }
        if (!std::isfinite(lo))
        {
          continue;
        }
        // The first run that does not end below lo: drawn if it starts by hi.
        const size_t r =
          static_cast<size_t>(std::lower_bound(runHi.begin(), runHi.end(), lo) - runHi.begin());
        drawable[t] = r < runs && runLo[r] <= hi ? 1 : 0;
      }
    });
  }
  this->DrawableCount = 0;
  for (unsigned char d : this->Drawable)
  {
    this->DrawableCount += d;
  }
  if (previous != this->Drawable)
  {
    ++this->DrawableGeneration;
  }
  return this->DrawableCount;
}

//------------------------------------------------------------------------------
const std::vector<int>* vtkGPUCellProjectionMapper::DrawnTets(
  const std::vector<int>* order, vtkIdType version)
{
  const bool mip = this->BlendMode == vtkUnstructuredGridVolumeMapper::MAXIMUM_INTENSITY_BLEND;
  if (mip || this->UpdateDrawable() == this->Mesh->GetNumberOfTets())
  {
    return order;
  }
  if (version != 0 && order == this->DrawnSource && version == this->DrawnSourceVersion &&
    this->DrawnGeneration == this->DrawableGeneration)
  {
    return &this->DrawnOrder;
  }
  this->DrawnOrder.clear();
  this->DrawnOrder.reserve(static_cast<size_t>(this->DrawableCount));
  const unsigned char* drawable = this->Drawable.data();
  for (int tet : *order)
  {
    if (drawable[tet])
    {
      this->DrawnOrder.push_back(tet);
    }
  }
  this->DrawnSource = order;
  this->DrawnSourceVersion = version;
  this->DrawnGeneration = this->DrawableGeneration;
  return &this->DrawnOrder;
}

//------------------------------------------------------------------------------
void vtkGPUCellProjectionMapper::RenderVolume(
  vtkRenderer* ren, vtkVolume* vol, vtkOpenGLRenderWindow* context)
{
  Internals& gl = *this->Impl;
  vtkOpenGLClearErrorMacro();
  if (this->Mesh->GetNumberOfTets() > MaximumDrawnTets)
  {
    this->ReportRenderProblem("The mesh has more tets than one draw call can address.");
    return;
  }
  if (!gl.Prepare(context, this))
  {
    this->ReportRenderProblem("Could not build the cell projection shaders.");
    gl.Release();
    return;
  }
  vtkOpenGLState* ostate = context->GetState();

  // The image: the viewport's, or coarser in an interactive frame.
  const FrameViewport vp = this->GetFrameViewport(ren);
  const int width = vp.RayWidth;
  const int height = vp.RayHeight;
  if (vp.Width <= 0 || vp.Height <= 0)
  {
    return;
  }
  if (!gl.Resize(width, height))
  {
    this->ReportRenderProblem("Could not create the cell projection's render target.");
    return;
  }

  // The order: the only thing uploaded per frame, and only when it changed.
  vtkIdType version = 0;
  const std::vector<int>* sorted = this->SortTets(ren, vol, version);
  if (!sorted)
  {
    this->ReportRenderProblem("The visibility sort gave no order for this mesh.");
    return;
  }
  const std::vector<int>* order = this->DrawnTets(sorted, version);
  const vtkIdType drawnKey = order == sorted ? 0 : this->DrawableGeneration;
  const size_t count = order->size();
  const int front = count ? order->front() : -1;
  const int back = count ? order->back() : -1;
  vtkVisibilitySort* sort = this->GetVisibilitySort();
  if (version == 0 || !gl.Order->IsReady(context) || gl.OrderSort != sort ||
    gl.OrderVersion != version || gl.OrderDrawn != drawnKey || gl.OrderSize != count ||
    gl.OrderFront != front || gl.OrderBack != back)
  {
    // Upload() tells failure by glGetError(): errors others left must not
    // count as ours.
    vtkTetGLUtilities::DrainErrors();
    if (!gl.Order->Upload(context, order->data(), count, vtkTetBufferTexture::R32I))
    {
      this->ReportRenderProblem(
        std::string("The visibility order does not fit this GPU: ") + gl.Order->GetLastError());
      gl.OrderSort = nullptr;
      return;
    }
    gl.OrderSort = sort;
    gl.OrderVersion = version;
    gl.OrderDrawn = drawnKey;
    gl.OrderSize = count;
    gl.OrderFront = front;
    gl.OrderBack = back;
    this->LastBytesUploaded += static_cast<vtkIdType>(count * sizeof(int));
  }

  const vtkTetFrame frames = vtkTetFrame::Compute(
    ren, vol, this->Buffers->GetCenter(), this->Buffers->GetScale(), width, height, vp.GetAspect());
  const glm::dmat4& mvp = frames.MVP;
  // The eye (w = 1), or the direction toward the viewer (w = 0), exactly as
  // the fragment shader's rays see it.
  const glm::vec4 eye = frames.Eye.w > 0.0
    ? glm::vec4(glm::vec3(glm::dvec3(frames.Eye) / frames.Eye.w), 1.0f)
    : glm::vec4(glm::vec3(glm::normalize(glm::dvec3(frames.Eye))), 0.0f);
  const bool mip = this->BlendMode == vtkUnstructuredGridVolumeMapper::MAXIMUM_INTENSITY_BLEND;

  const vtkTetGLUtilities::ScopedState saved(ostate);
  // The renderer's scissor box is in window pixels; our target starts at 0.
  ostate->PushFramebufferBindings();
  ostate->vtkglViewport(0, 0, width, height);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  // The opaque scene's depth, before we bind anything of ours (and with
  // no scissor box: it would clip the multisample resolve).
  vtkTextureObject* opaqueDepth = this->CaptureOpaqueDepth(context, vp, gl.OpaqueDepth);
  ostate->vtkglDepthMask(GL_FALSE);

  // Draw every tet's visible faces back to front into the float target.
  gl.FBO->Bind();
  gl.FBO->ActivateDrawBuffers(1);
  const float empty = mip ? static_cast<float>(TET_NO_SCALAR) : 0.0f;
  ostate->vtkglClearColor(empty, empty, empty, empty);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  ostate->vtkglEnable(GL_BLEND);
  if (mip)
  {
    ostate->vtkglBlendEquation(GL_MAX);
  }
  else
  {
    ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }
  vtkShaderProgram* draw = gl.DrawProgram;
  context->GetShaderCache()->ReadyShaderProgram(draw);
  this->Buffers->Activate(draw);
  this->Table->Activate(draw);
  this->TransferFunction->Activate(draw);
  gl.Order->Activate();
  opaqueDepth->Activate();
  draw->SetUniformi("tetOrder", gl.Order->GetTextureUnit());
  draw->SetUniformi("tetOpaqueDepth", opaqueDepth->GetTextureUnit());
  vtkTetGLUtilities::SetUniformMatrix(draw, "tetMVP", mvp);
  frames.SetRayUniforms(draw);
  frames.SetLengthUniforms(draw);
  this->SetClippingUniforms(draw);
  this->GetLighting().SetUniforms(draw, frames);
  draw->SetUniform4f("tetEye", glm::value_ptr(eye));
  draw->SetUniformf("tetGrowPixels", gl.GrowPixels);
  gl.EmptyVAO->Bind();
  gl.FaceIndices->Bind();
  // Faces seen from outside wind counter-clockwise on screen unless the
  // transform mirrors (the projection's own flip of z makes det < 0).
  ostate->vtkglEnable(GL_CULL_FACE);
  ostate->vtkglCullFace(glm::determinant(mvp) < 0.0 ? GL_BACK : GL_FRONT);
  // Faces between the eye and the near plane still rasterize; the fragment
  // shader starts their segments at the near plane.
  glEnable(GL_DEPTH_CLAMP);
  for (size_t first = 0; first < count; first += static_cast<size_t>(ChunkTets))
  {
    const size_t n = std::min(count - first, static_cast<size_t>(ChunkTets));
    glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(12 * n), GL_UNSIGNED_SHORT,
      nullptr, static_cast<GLint>(4 * first));
  }
  glDisable(GL_DEPTH_CLAMP);
  gl.FaceIndices->Release();
  gl.EmptyVAO->Release();
  gl.Order->Deactivate();
  opaqueDepth->Deactivate();
  this->TransferFunction->Deactivate();
  this->Table->Deactivate();
  this->Buffers->Deactivate();
  if (mip)
  {
    ostate->vtkglBlendEquation(GL_FUNC_ADD);
  }
  this->LastPasses = 1;
  this->LastTetsVisited = static_cast<vtkIdType>(sorted->size());
  this->LastTetsDrawn = static_cast<vtkIdType>(count);

  // Over the scene, in the renderer's viewport.
  ostate->PopFramebufferBindings();
  this->BeginComposite(context, vp);
  gl.Composite->Render(
    context, gl.Accum, gl.Accum, 0, this->Table, this->TransferFunction); // MIP: max in red
  this->EndComposite(context, vp);
  this->ForgetRenderProblems();
  vtkOpenGLCheckErrorMacro("failed after vtkGPUCellProjectionMapper::RenderVolume");
}

//------------------------------------------------------------------------------
void vtkGPUCellProjectionMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VisibilitySort: " << this->GetVisibilitySort()->GetClassName() << "\n";
  os << indent << "LastSkippedCells: " << this->LastSkippedCells << "\n";
}
