#include "vtkGPUTetraRayCastMapper.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTetCompositePass.h"
#include "vtkTetFrame.h"
#include "vtkTetGLUtilities.h"
#include "vtkTetLighting.h"
#include "vtkTetMesh.h"
#include "vtkTetMeshBuffers.h"
#include "vtkTetOpaqueDepth.h"
#include "vtkTetPreIntegrationTable.h"
#include "vtkTetRayCastEntryMask.h"
#include "vtkTetSharedConstants.h"
#include "vtkTetTransferFunction.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include "vtkTetCompositeFS.h"
#include "vtkTetRayCastEntryFS.h"
#include "vtkTetRayCastEntryVS.h"
#include "vtkTetRayCastWalkFS.h"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkGPUTetraRayCastMapper);

//------------------------------------------------------------------------------
// The GL objects of one context (render targets, programs, the query), and
// where the rays start.
class vtkGPUTetraRayCastMapper::Internals
{
public:
  vtkIdType EyeTetHint = -1;
  // vtkTetMesh::NudgeOffBoundary for the last eye (data coordinates).
  struct StartCache
  {
    glm::dvec3 Eye = glm::dvec3(std::numeric_limits<double>::quiet_NaN());
    vtkMTimeType Mesh = 0;
    vtkIdType Tet = -1;
    glm::dvec3 Moved = glm::dvec3(0.0);
    vtkIdType OtherTet = -1; // the other side of a seam: Moved mirrored at the eye
    glm::dvec3 OtherMoved = glm::dvec3(0.0);
  } Start;

  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  int Width = 0;
  int Height = 0;
  vtkSmartPointer<vtkTextureObject> Accum[2];
  vtkSmartPointer<vtkTextureObject> State[2];
  vtkSmartPointer<vtkOpenGLFramebufferObject> WalkFBO[2];
  vtkSmartPointer<vtkTextureObject> Entry;
  vtkSmartPointer<vtkTextureObject> EntryDepth;
  vtkSmartPointer<vtkOpenGLFramebufferObject> EntryFBO;
  vtkNew<vtkTetOpaqueDepth> Depth;
  vtkTextureObject* OpaqueDepth = nullptr; // Depth's texture, this frame
  vtkSmartPointer<vtkOpenGLVertexArrayObject> EmptyVAO;
  // The entry pass drawing every boundary face [0], and those Mask lists
  // [1]; owned by the shader cache.
  vtkShaderProgram* EntryProgram[2] = { nullptr, nullptr };
  vtkNew<vtkTetRayCastEntryMask> Mask;
  // The walk from entry faces [0] and from the tet holding the eye [1].
  std::unique_ptr<vtkOpenGLQuadHelper> WalkQuad[2];
  vtkNew<vtkTetCompositePass> Composite;
  unsigned int Query = 0;
  float GrowPixels = 1.0f; // the entry faces' growth, see vtkTetRayCastEntryVS
  bool SoftwareRasterizer = false; // GL_RENDERER names one (see EntryFaceLists)

  vtkSmartPointer<vtkTextureObject> NewTexture(int comps, bool depth)
  {
    return vtkTetGLUtilities::NewRenderTarget(
      this->Context, this->Width, this->Height, comps, depth);
  }

  bool Resize(int w, int h)
  {
    if (w == this->Width && h == this->Height && this->EntryFBO)
    {
      return true;
    }
    this->ReleaseTargets();
    this->Width = w;
    this->Height = h;
    this->Entry = this->NewTexture(2, false); // (face + 1, t): RG, half the bytes of RGBA
    this->EntryDepth = this->NewTexture(1, true);
    for (int i = 0; i < 2; ++i)
    {
      this->Accum[i] = this->NewTexture(4, false);
      this->State[i] = this->NewTexture(4, false);
      // The depth is read-only: the walk runs only where the entry pass
      // found a face.
      this->WalkFBO[i] = vtkTetGLUtilities::NewFramebuffer(
        this->Context, { this->Accum[i], this->State[i] }, this->EntryDepth);
      if (!this->WalkFBO[i])
      {
        return false;
      }
    }
    this->EntryFBO =
      vtkTetGLUtilities::NewFramebuffer(this->Context, { this->Entry }, this->EntryDepth);
    return this->EntryFBO != nullptr;
  }

  void ReleaseTargets()
  {
    vtkWindow* w = this->Context;
    for (int i = 0; i < 2; ++i)
    {
      vtkTetGLUtilities::Release(w, this->WalkFBO[i], this->Accum[i], this->State[i]);
    }
    vtkTetGLUtilities::Release(w, this->EntryFBO);
    this->Depth->ReleaseGraphicsResources(w);
    vtkTetGLUtilities::Release(w, this->Entry, this->EntryDepth);
    this->OpaqueDepth = nullptr;
    this->Width = this->Height = 0;
  }

  void Release()
  {
    if (this->Context)
    {
      this->Context->MakeCurrent();
      this->ReleaseTargets();
      for (auto& quad : this->WalkQuad)
      {
        if (quad)
        {
          quad->ReleaseGraphicsResources(this->Context);
        }
      }
      this->Composite->ReleaseGraphicsResources(this->Context);
      this->Mask->ReleaseGraphicsResources(this->Context);
      if (this->EmptyVAO)
      {
        this->EmptyVAO->ReleaseGraphicsResources();
      }
      if (this->Query)
      {
        glDeleteQueries(1, &this->Query);
      }
    }
    this->WalkQuad[0].reset();
    this->WalkQuad[1].reset();
    this->EmptyVAO = nullptr;
    this->EntryProgram[0] = this->EntryProgram[1] = nullptr;
    this->Query = 0;
    this->Width = this->Height = 0;
    this->Context = nullptr;
    this->Ready = false;
  }

  std::string Variant;
  bool Ready = false; // the programs built

  // Programs depend on the context and on the buffers' layout; the sources
  // are composed only when one of them changed, not every frame.
  bool Prepare(vtkOpenGLRenderWindow* context, vtkGPUTetraRayCastMapper* self)
  {
    const std::string variant = self->GetShaderVariant();
    if (this->Context == context && this->WalkQuad[0] && variant == this->Variant)
    {
      return this->Ready;
    }
    this->Release();
    this->Context = context;
    this->Variant = variant;
    context->MakeCurrent();
    for (int fromEye = 0; fromEye < 2; ++fromEye)
    {
      const std::string walk =
        self->ComposeShader(vtkTetRayCastWalkFS, fromEye ? "#define TET_START_IN_EYE_TET\n" : "");
      this->WalkQuad[fromEye] =
        std::make_unique<vtkOpenGLQuadHelper>(context, nullptr, walk.c_str(), "");
    }
    const bool composite =
      this->Composite->Prepare(context, self->ComposeShader(vtkTetCompositeFS));
    const std::string entryFS = self->ComposeShader(vtkTetRayCastEntryFS);
    for (int masked = 0; masked < 2; ++masked)
    {
      const std::string entryVS =
        self->ComposeShader(vtkTetRayCastEntryVS, masked ? "#define TET_ENTRY_FACE_LIST\n" : "");
      this->EntryProgram[masked] =
        context->GetShaderCache()->ReadyShaderProgram(entryVS.c_str(), entryFS.c_str(), "");
    }
    this->EmptyVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    glGenQueries(1, &this->Query);
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const std::string name = renderer ? renderer : "";
    this->SoftwareRasterizer = false;
    for (const char* software : { "llvmpipe", "softpipe", "SwiftShader", "Software" })
    {
      this->SoftwareRasterizer = this->SoftwareRasterizer || name.find(software) != std::string::npos;
    }
    GLint subpixelBits = 4; // the least GL allows
    glGetIntegerv(GL_SUBPIXEL_BITS, &subpixelBits);
    // At least 1/16 pixel, whatever a driver says.
    this->GrowPixels =
      std::max(16.0f / static_cast<float>(1 << std::min(std::max(subpixelBits, 4), 12)), 0.0625f);
    this->Ready = composite && this->WalkQuad[0]->Program && this->WalkQuad[1]->Program &&
      this->EntryProgram[0] && this->EntryProgram[1];
    return this->Ready;
  }
};

//------------------------------------------------------------------------------
vtkGPUTetraRayCastMapper::vtkGPUTetraRayCastMapper()
  : Impl(std::make_unique<Internals>())
{
}

vtkGPUTetraRayCastMapper::~vtkGPUTetraRayCastMapper()
{
  this->Impl->Release();
}

//------------------------------------------------------------------------------
int vtkGPUTetraRayCastMapper::GetBufferLayout() const
{
  return vtkTetMeshBuffers::WALK | vtkTetMeshBuffers::BOUNDARY;
}

//------------------------------------------------------------------------------
void vtkGPUTetraRayCastMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (!this->Impl->Context || window == this->Impl->Context)
  {
    this->Impl->Release();
  }
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
// One frame: its transforms, where its rays start, and which of the
// ping-pong targets holds the rays' state now.
struct vtkGPUTetraRayCastMapper::Frame
{
  Internals* GL = nullptr;
  vtkOpenGLRenderWindow* Context = nullptr;
  vtkOpenGLState* State = nullptr;
  vtkTetFrame Transforms;
  int Width = 0;
  int Height = 0;
  // Window depth of an entry at ray parameter t: (t - DepthOrigin) * DepthScale.
  double DepthOrigin = 0.0;
  double DepthScale = 1.0;
  double ResumeStart = TET_NO_SCALAR; // where the first entry pass looks from
  int EyeTet = -1;                    // the tet holding the eye (perspective)
  glm::ivec4 EyeVertices = glm::ivec4(0);
  int StartTet = -1; // an eye on the boundary: where each ray's start walk begins
  glm::vec3 StartPoint = glm::vec3(0.0f);
  glm::ivec4 StartVertices = glm::ivec4(0);
  int OtherStartTet = -1; // where a ray's start walk begins if the first leaves the mesh
  glm::vec3 OtherStartPoint = glm::vec3(0.0f);
  glm::ivec4 OtherStartVertices = glm::ivec4(0);
  glm::dmat4 AbsMVP; // for the entry pass's bound on its window positions' rounding
  int MaxSteps = 0;
  int Current = 0; // WalkFBO[Current]: the accumulated colour and the state
};

//------------------------------------------------------------------------------
void vtkGPUTetraRayCastMapper::RenderVolume(
  vtkRenderer* ren, vtkVolume* vol, vtkOpenGLRenderWindow* context)
{
  Internals& gl = *this->Impl;
  this->LastEntryPasses = 0;
  vtkOpenGLClearErrorMacro();
  if (!gl.Prepare(context, this))
  {
    this->ReportRenderProblem("Could not build the ray caster's shaders.");
    return;
  }
  vtkOpenGLState* ostate = context->GetState();

  // The rays' image: the viewport's, or coarser in an interactive frame.
  const FrameViewport vp = this->GetFrameViewport(ren);
  const int width = vp.RayWidth;
  const int height = vp.RayHeight;
  if (vp.Width <= 0 || vp.Height <= 0)
  {
    return;
  }
  if (!gl.Resize(width, height))
  {
    this->ReportRenderProblem("Could not create the ray caster's render targets.");
    return;
  }
  // The opaque scene's depth, before we bind anything of ours.
  gl.OpaqueDepth = this->CaptureOpaqueDepth(context, vp, gl.Depth);

  Frame frame;
  frame.GL = &gl;
  frame.Context = context;
  frame.State = ostate;
  frame.Transforms = vtkTetFrame::Compute(
    ren, vol, this->Buffers->GetCenter(), this->Buffers->GetScale(), width, height, vp.GetAspect());
  frame.Width = width;
  frame.Height = height;
  this->ComputeRayStarts(ren->GetActiveCamera(), frame);

  const vtkTetGLUtilities::ScopedState saved(ostate);
  glDepthRange(0.0, 1.0); // the entry pass's depth ordering needs all of it
  // The renderer's scissor box is in window pixels; our targets start at 0.
  ostate->PushFramebufferBindings();
  ostate->vtkglViewport(0, 0, width, height);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglDisable(GL_SCISSOR_TEST);

  this->ClearRays(frame);
  if (frame.EyeTet >= 0 || frame.StartTet >= 0)
  {
    this->RunWalkPass(frame, true);
  }
  this->RunPeelLoop(frame);
  if (this->CollectStatistics)
  {
    this->CountTetsVisited(frame);
  }

  // Over the scene, in the renderer's viewport.
  ostate->PopFramebufferBindings();
  this->BeginComposite(context, vp);
  gl.Composite->Render(context, gl.Accum[frame.Current], gl.State[frame.Current],
    TET_STATE_MAX_SCALAR, this->Table, this->TransferFunction);
  this->EndComposite(context, vp);
  this->ForgetRenderProblems();
  vtkOpenGLCheckErrorMacro("failed after vtkGPUTetraRayCastMapper::RenderVolume");
}

//------------------------------------------------------------------------------
void vtkGPUTetraRayCastMapper::ComputeRayStarts(vtkCamera* camera, Frame& frame)
{
  Internals& gl = *frame.GL;
  const vtkTetFrame& frames = frame.Transforms;
  const glm::dmat4& mvp = frames.MVP;
  // Where t = 0 (near plane) and t = 1 (far plane) put the eye and the mesh.
  const bool parallel = camera->GetParallelProjection() != 0;
  double depthOrigin = 0.0;
  if (!parallel)
  {
    const double* range = camera->GetClippingRange();
    depthOrigin = -range[0] / (range[1] - range[0]); // the eye's t
    // Entries from the eye on, less the peels' tolerance: a ray from an eye
    // within rounding of a boundary face enters it at the eye's t, give or
    // take rounding, and must not lose it (nothing behind the eye passes
    // the entry test unless the eye is on that face to rounding).
    frame.ResumeStart = depthOrigin - TET_PEEL_TOLERANCE;
    const double eyeData[3] = { frames.EyeData.x, frames.EyeData.y, frames.EyeData.z };
    // An eye on the mesh's boundary to rounding sees the faces there
    // edge-on, and in float neither the entry pass nor the eye tet's test
    // can tell which side of them a ray leaves it on: parts of the picture
    // went black (a random camera sweep).  Such an eye's rays instead walk
    // from a point inside the mesh, 5e-6 of its size off the boundary (up to
    // 16 times that at a sharp corner), to their near-plane points, and
    // start from there: the rays themselves stay exact.
    // The scan of the boundary faces runs again only when the eye or the
    // mesh changed.
    Internals::StartCache& cache = gl.Start;
    if (frames.Eye.w > 0.0 &&
      (cache.Mesh != this->Mesh->GetMTime() || cache.Eye != frames.EyeData))
    {
      const double* b = this->Mesh->GetBounds();
      const double size = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) +
        (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
      double moved[3];
      cache.Tet = this->Mesh->NudgeOffBoundary(eyeData, 5e-6 * size, moved);
      cache.Moved = glm::dvec3(moved[0], moved[1], moved[2]);
      // An eye on a seam of duplicated points (O-grids) is on the boundary
      // of the mesh on both sides; a ray to the side Moved is not on leaves
      // the mesh through the seam on its way to the near plane, and entering
      // again through the seam's other copy, exactly at the eye, lost parts
      // of pictures.  Its start walk begins on that side instead: the same
      // offset from the eye, mirrored (outside the mesh, so unused, for an
      // eye on an outer face).
      cache.OtherTet = -1;
      if (cache.Tet >= 0)
      {
        const glm::dvec3 eye(eyeData[0], eyeData[1], eyeData[2]);
        cache.OtherMoved = 2.0 * eye - cache.Moved;
        const double other[3] = { cache.OtherMoved.x, cache.OtherMoved.y, cache.OtherMoved.z };
        cache.OtherTet = this->Mesh->FindTet(other);
      }
      cache.Eye = frames.EyeData;
      cache.Mesh = this->Mesh->GetMTime();
    }
    frame.StartTet = frames.Eye.w > 0.0 ? static_cast<int>(cache.Tet) : -1;
    if (frame.StartTet >= 0)
    {
      const glm::dvec3 center(
        this->Buffers->GetCenter()[0], this->Buffers->GetCenter()[1], this->Buffers->GetCenter()[2]);
      frame.StartPoint = glm::vec3((cache.Moved - center) / this->Buffers->GetScale());
      const auto& v = this->Mesh->GetTets()[frame.StartTet];
      frame.StartVertices = glm::ivec4(v[0], v[1], v[2], v[3]);
      frame.OtherStartTet = static_cast<int>(cache.OtherTet);
      if (frame.OtherStartTet >= 0)
      {
        frame.OtherStartPoint =
          glm::vec3((cache.OtherMoved - center) / this->Buffers->GetScale());
        const auto& o = this->Mesh->GetTets()[frame.OtherStartTet];
        frame.OtherStartVertices = glm::ivec4(o[0], o[1], o[2], o[3]);
      }
    }
    frame.EyeTet = frames.Eye.w > 0.0
      ? static_cast<int>(this->Mesh->FindTet(eyeData, gl.EyeTetHint))
      : -1;
    if (frame.EyeTet >= 0)
    {
      gl.EyeTetHint = frame.EyeTet;
      const auto& v = this->Mesh->GetTets()[frame.EyeTet];
      frame.EyeVertices = glm::ivec4(v[0], v[1], v[2], v[3]);
    }
  }
  else
  {
    // Entry faces behind the near plane count (camera inside the mesh).
    double tmin = 0.0;
    for (int corner = 0; corner < 8; ++corner)
    {
      const glm::dvec4 p = mvp *
        glm::dvec4(corner & 1 ? 1.0 : -1.0, corner & 2 ? 1.0 : -1.0, corner & 4 ? 1.0 : -1.0, 1);
      tmin = std::min(tmin, 0.5 * (p.z / p.w + 1.0));
    }
    depthOrigin = tmin - 1e-3 * (1.0 - tmin);
  }
  frame.DepthOrigin = depthOrigin;
  frame.DepthScale = 1.0 / (1.0 - depthOrigin);
  for (int c = 0; c < 4; ++c)
  {
    frame.AbsMVP[c] = glm::abs(mvp[c]);
  }
  const vtkIdType numTets = this->Mesh->GetNumberOfTets();
  frame.MaxSteps = this->MaximumStepsPerRay > 0
    ? this->MaximumStepsPerRay
    : static_cast<int>(std::min<double>(static_cast<double>(numTets) + 16.0,
        std::max(4096.0, 64.0 * std::cbrt(static_cast<double>(numTets)))));
}

//------------------------------------------------------------------------------
void vtkGPUTetraRayCastMapper::ClearRays(Frame& frame)
{
  // Nothing composited; every ray resumes from the eye (or anywhere).
  Internals& gl = *frame.GL;
  vtkOpenGLState* ostate = frame.State;
  frame.Current = 0;
  gl.WalkFBO[frame.Current]->Bind();
  gl.WalkFBO[frame.Current]->ActivateDrawBuffers(1);
  ostate->vtkglClearColor(0, 0, 0, 0);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  gl.WalkFBO[frame.Current]->ActivateDrawBuffer(1);
  float state[4];
  state[TET_STATE_RESUME] = static_cast<float>(frame.ResumeStart);
  state[TET_STATE_MAX_SCALAR] = static_cast<float>(TET_NO_SCALAR);
  state[TET_STATE_STEPS] = 0.0f;
  state[TET_STATE_DONE] = 0.0f;
  ostate->vtkglClearColor(state[0], state[1], state[2], state[3]);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
}

//------------------------------------------------------------------------------
void vtkGPUTetraRayCastMapper::RunWalkPass(Frame& frame, bool fromEye)
{
  Internals& gl = *frame.GL;
  vtkOpenGLState* ostate = frame.State;
  const int width = frame.Width;
  const int height = frame.Height;
  const int cur = frame.Current;
  vtkOpenGLQuadHelper& quad = *gl.WalkQuad[fromEye ? 1 : 0];
  vtkShaderProgram* walk = quad.Program;
  const int next = 1 - cur;
  if (!fromEye)
  {
    // Rays without an entry face keep their state: copied, and the walk
    // runs only where the entry pass left a depth below 1 (the quad at
    // depth 1, GL_GREATER), so the rasterizer's early depth test skips
    // the shader for every other pixel.
    gl.WalkFBO[cur]->Bind(GL_READ_FRAMEBUFFER);
    gl.WalkFBO[next]->Bind(GL_DRAW_FRAMEBUFFER);
    // In this order: vtkOpenGLState's draw-buffer cache compares the first
    // buffer only, so the first blit may still write both attachments (the
    // second then puts the state right), and ending on attachment 1 makes
    // the walk's ActivateDrawBuffers(2) below reach GL (after attachment 0
    // it was skipped, and the walk wrote no state).
    for (int i = 0; i < 2; ++i)
    {
      gl.WalkFBO[cur]->ActivateReadBuffer(i);
      gl.WalkFBO[next]->ActivateDrawBuffer(i);
      ostate->vtkglBlitFramebuffer(
        0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
  }
  gl.WalkFBO[next]->Bind();
  gl.WalkFBO[next]->ActivateDrawBuffers(2);
  if (fromEye)
  {
    ostate->vtkglDisable(GL_DEPTH_TEST);
  }
  else
  {
    ostate->vtkglEnable(GL_DEPTH_TEST);
    ostate->vtkglDepthFunc(GL_GREATER);
    ostate->vtkglDepthMask(GL_FALSE);
    glDepthRange(1.0, 1.0);
  }
  frame.Context->GetShaderCache()->ReadyShaderProgram(walk);
  quad.VAO->Bind();
  this->Buffers->Activate(walk);
  this->Table->Activate(walk);
  this->TransferFunction->Activate(walk);
  gl.Accum[cur]->Activate();
  gl.State[cur]->Activate();
  gl.Entry->Activate();
  gl.OpaqueDepth->Activate();
  walk->SetUniformi("tetAccum", gl.Accum[cur]->GetTextureUnit());
  walk->SetUniformi("tetState", gl.State[cur]->GetTextureUnit());
  walk->SetUniformi("tetEntry", gl.Entry->GetTextureUnit());
  walk->SetUniformi("tetOpaqueDepth", gl.OpaqueDepth->GetTextureUnit());
  frame.Transforms.SetRayUniforms(walk);
  frame.Transforms.SetLengthUniforms(walk);
  this->SetClippingUniforms(walk);
  this->GetLighting().SetUniforms(walk, frame.Transforms);
  walk->SetUniformi("tetEyeTet", frame.EyeTet);
  const glm::ivec4& ev = frame.EyeVertices;
  const int ev01[2] = { ev.x, ev.y };
  const int ev23[2] = { ev.z, ev.w };
  walk->SetUniform2i("tetEyeVertices01", ev01);
  walk->SetUniform2i("tetEyeVertices23", ev23);
  walk->SetUniform3f("tetStartPoint", glm::value_ptr(frame.StartPoint));
  walk->SetUniformi("tetStartTet", frame.StartTet);
  const glm::ivec4& sv = frame.StartVertices;
  const int sv01[2] = { sv.x, sv.y };
  const int sv23[2] = { sv.z, sv.w };
  walk->SetUniform2i("tetStartVertices01", sv01);
  walk->SetUniform2i("tetStartVertices23", sv23);
  walk->SetUniform3f("tetOtherStartPoint", glm::value_ptr(frame.OtherStartPoint));
  walk->SetUniformi("tetOtherStartTet", frame.OtherStartTet);
  const glm::ivec4& ov = frame.OtherStartVertices;
  const int ov01[2] = { ov.x, ov.y };
  const int ov23[2] = { ov.z, ov.w };
  walk->SetUniform2i("tetOtherStartVertices01", ov01);
  walk->SetUniform2i("tetOtherStartVertices23", ov23);
  walk->SetUniformi("tetMaxSteps", frame.MaxSteps);
  walk->SetUniformf("tetOpacityThreshold", static_cast<float>(this->OpacityThreshold));
  walk->SetUniformf("tetPeelTolerance", static_cast<float>(TET_PEEL_TOLERANCE));
  quad.Render();
  glDepthRange(0.0, 1.0); // the entry pass's (the scene's comes back with `saved`)
  gl.Accum[cur]->Deactivate();
  gl.State[cur]->Deactivate();
  gl.Entry->Deactivate();
  gl.OpaqueDepth->Deactivate();
  this->TransferFunction->Deactivate();
  this->Table->Deactivate();
  this->Buffers->Deactivate();
  frame.Current = next;
  ++this->LastPasses;
}

//------------------------------------------------------------------------------
bool vtkGPUTetraRayCastMapper::RunEntryPass(Frame& frame, int listed)
{
  Internals& gl = *frame.GL;
  vtkOpenGLState* ostate = frame.State;
  const int cur = frame.Current;
  vtkShaderProgram* entry = gl.EntryProgram[listed > 0 ? 1 : 0];
  gl.EntryFBO->Bind();
  gl.EntryFBO->ActivateDrawBuffers(1);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LESS);
  ostate->vtkglDepthMask(GL_TRUE);
  ostate->vtkglClearColor(0, 0, 0, 0);
  ostate->vtkglClearDepth(1.0);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  frame.Context->GetShaderCache()->ReadyShaderProgram(entry);
  this->Buffers->Activate(entry);
  gl.State[cur]->Activate();
  gl.OpaqueDepth->Activate();
  if (listed > 0)
  {
    gl.Mask->Activate(entry);
  }
  entry->SetUniformi("tetState", gl.State[cur]->GetTextureUnit());
  entry->SetUniformi("tetOpaqueDepth", gl.OpaqueDepth->GetTextureUnit());
  vtkTetGLUtilities::SetUniformMatrix(entry, "tetEntryMVP", frame.Transforms.MVP);
  vtkTetGLUtilities::SetUniformMatrix(entry, "tetEntryAbsMVP", frame.AbsMVP);
  const glm::vec4 eyeHomogeneous(frame.Transforms.Eye);
  entry->SetUniform4f("tetEntryEye", glm::value_ptr(eyeHomogeneous));
  entry->SetUniformf("tetGrowPixels", gl.GrowPixels);
  frame.Transforms.SetRayUniforms(entry);
  entry->SetUniformf("tetDepthOrigin", static_cast<float>(frame.DepthOrigin));
  entry->SetUniformf("tetDepthScale", static_cast<float>(frame.DepthScale));
  gl.EmptyVAO->Bind();
  // No near/far clipping: entries between the eye and the near plane (or
  // behind it, in parallel projection) start rays for a camera inside.
  glEnable(GL_DEPTH_CLAMP);
  ++this->LastEntryPasses;
  const GLsizei faceVertices = static_cast<GLsizei>(3 * this->Buffers->GetNumberOfBoundaryFaces());
  glBeginQuery(GL_SAMPLES_PASSED, gl.Query);
  glDrawArrays(GL_TRIANGLES, 0, listed > 0 ? 3 * listed : faceVertices);
  glEndQuery(GL_SAMPLES_PASSED);
  glDisable(GL_DEPTH_CLAMP);
  gl.EmptyVAO->Release();
  if (listed > 0)
  {
    gl.Mask->Deactivate();
  }
  gl.State[cur]->Deactivate();
  gl.OpaqueDepth->Deactivate();
  this->Buffers->Deactivate();
  GLuint samples = 0;
  glGetQueryObjectuiv(gl.Query, GL_QUERY_RESULT, &samples);
  return samples > 0;
}

//------------------------------------------------------------------------------
void vtkGPUTetraRayCastMapper::RunPeelLoop(Frame& frame)
{
  Internals& gl = *frame.GL;
  this->LastPeelLimitReached = false;
  gl.Mask->BeginFrame(this->Mesh, this->Buffers->GetCenter(), this->Buffers->GetScale(),
    frame.Transforms.MVP, frame.Transforms.Eye, frame.Width, frame.Height, gl.GrowPixels);
  gl.Mask->SetListing(this->EntryFaceLists == ENTRY_FACE_LISTS_ON ||
    (this->EntryFaceLists == ENTRY_FACE_LISTS_AUTOMATIC && gl.SoftwareRasterizer));
  for (int peel = 0;; ++peel)
  {
    // After the first peel, only rays that left the mesh through a face off
    // its convex hull can enter again: the pass draws the faces near them
    // (listed, -1: all), and without any the frame is complete.  (Listing
    // the first pass's faces too, the front ones, saved nothing measurable.)
    const int listed = peel > 0
      ? gl.Mask->ListFaces(frame.Context, gl.State[frame.Current], gl.Entry)
      : -1;
    frame.State->vtkglViewport(0, 0, frame.Width, frame.Height);
    if (listed == 0)
    {
      break;
    }
    if (peel > 0 && gl.Mask->HasFailed())
    {
      this->ReportRenderProblem(
        "Could not list the boundary faces for the ray caster's entry passes; they draw all of "
        "them.",
        true);
    }
    if (peel >= this->MaximumPeels)
    {
      this->LastPeelLimitReached = true;
      if (!this->PeelLimitWarned)
      {
        this->PeelLimitWarned = true;
        vtkWarningMacro("Reached MaximumPeels (" << this->MaximumPeels
                                                 << ") re-entries into the mesh; rays that "
                                                    "re-enter more often are cut short.");
      }
      break;
    }
    // Entry: the nearest front boundary face beyond each ray's last exit.
    if (!this->RunEntryPass(frame, listed))
    {
      break;
    }
    this->RunWalkPass(frame, false);
  }
}

//------------------------------------------------------------------------------
void vtkGPUTetraRayCastMapper::CountTetsVisited(Frame& frame)
{
  Internals& gl = *frame.GL;
  std::vector<float> steps(static_cast<size_t>(frame.Width) * frame.Height);
  gl.WalkFBO[frame.Current]->Bind(GL_READ_FRAMEBUFFER);
  gl.WalkFBO[frame.Current]->ActivateReadBuffer(1);
  // GL_RED, GL_GREEN, GL_BLUE and GL_ALPHA are consecutive.
  vtkTetGLUtilities::ReadPixels(frame.State, frame.Width, frame.Height, GL_RED + TET_STATE_STEPS,
    GL_FLOAT, steps.data(), 4);
  double total = 0.0;
  for (float s : steps)
  {
    total += s;
  }
  this->LastTetsVisited = static_cast<vtkIdType>(total);
}

//------------------------------------------------------------------------------
void vtkGPUTetraRayCastMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OpacityThreshold: " << this->OpacityThreshold << "\n";
  os << indent << "MaximumPeels: " << this->MaximumPeels << "\n";
  os << indent << "MaximumStepsPerRay: " << this->MaximumStepsPerRay << "\n";
  os << indent << "EntryFaceLists: " << this->EntryFaceLists << "\n";
  os << indent << "LastEntryPasses: " << this->LastEntryPasses << "\n";
}
