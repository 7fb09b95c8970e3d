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
#include "vtkTetMesh.h"
#include "vtkTetMeshBuffers.h"
#include "vtkTetOpaqueDepth.h"
#include "vtkTetPreIntegrationTable.h"
#include "vtkTetRayCastEntryMask.h"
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
#include <string>
#include <vector>

vtkStandardNewMacro(vtkGPUTetraRayCastMapper);

//------------------------------------------------------------------------------
// The GL objects of one context: render targets, programs, the query.
class vtkGPUTetraRayCastMapper::Internals
{
public:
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
    return vtkTetVolumeMapper::NewRenderTarget(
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
      this->WalkFBO[i] = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      this->WalkFBO[i]->SetContext(this->Context);
      this->Context->GetState()->PushFramebufferBindings();
      this->WalkFBO[i]->Bind();
      this->WalkFBO[i]->AddColorAttachment(0, this->Accum[i]);
      this->WalkFBO[i]->AddColorAttachment(1, this->State[i]);
      // Read-only: the walk runs only where the entry pass found a face.
      this->WalkFBO[i]->AddDepthAttachment(this->EntryDepth);
      this->WalkFBO[i]->ActivateDrawBuffers(2);
      const bool ok = this->WalkFBO[i]->CheckFrameBufferStatus(GL_FRAMEBUFFER);
      this->Context->GetState()->PopFramebufferBindings();
      if (!ok)
      {
        return false;
      }
    }
    this->EntryFBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->EntryFBO->SetContext(this->Context);
    this->Context->GetState()->PushFramebufferBindings();
    this->EntryFBO->Bind();
    this->EntryFBO->AddColorAttachment(0, this->Entry);
    this->EntryFBO->AddDepthAttachment(this->EntryDepth);
    this->EntryFBO->ActivateDrawBuffers(1);
    const bool ok = this->EntryFBO->CheckFrameBufferStatus(GL_FRAMEBUFFER);
    this->Context->GetState()->PopFramebufferBindings();
    return ok;
  }

  void ReleaseTargets()
  {
    vtkWindow* w = this->Context;
    for (int i = 0; i < 2; ++i)
    {
      if (this->WalkFBO[i])
      {
        this->WalkFBO[i]->ReleaseGraphicsResources(w);
      }
      for (vtkTextureObject* t : { this->Accum[i].Get(), this->State[i].Get() })
      {
        if (t)
        {
          t->ReleaseGraphicsResources(w);
        }
      }
      this->WalkFBO[i] = nullptr;
      this->Accum[i] = this->State[i] = nullptr;
    }
    if (this->EntryFBO)
    {
      this->EntryFBO->ReleaseGraphicsResources(w);
    }
    this->Depth->ReleaseGraphicsResources(w);
    for (vtkTextureObject* t : { this->Entry.Get(), this->EntryDepth.Get() })
    {
      if (t)
      {
        t->ReleaseGraphicsResources(w);
      }
    }
    this->EntryFBO = nullptr;
    this->Entry = this->EntryDepth = nullptr;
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

  int width, height, originX, originY;
  ren->GetTiledSizeAndOrigin(&width, &height, &originX, &originY);
  if (width <= 0 || height <= 0)
  {
    return;
  }
  if (!gl.Resize(width, height))
  {
    this->ReportRenderProblem("Could not create the ray caster's render targets.");
    return;
  }
  // The opaque scene's depth, before we bind anything of ours.
  gl.Depth->Capture(context, originX, originY, width, height);
  gl.OpaqueDepth = gl.Depth->GetTexture();

  vtkCamera* camera = ren->GetActiveCamera();
  const vtkTetVolumeMapper::Frames frames = this->ComputeFrames(ren, vol, width, height);
  const glm::dmat4& mvp = frames.MVP;
  const glm::dmat4& invMVP = frames.InverseMVP;
  const glm::mat3 lengthMatrix(frames.LengthMatrix);
  const double lengthScale = frames.LengthScale;

  // Where t = 0 (near plane) and t = 1 (far plane) put the eye and the mesh.
  const bool parallel = camera->GetParallelProjection() != 0;
  double depthOrigin = 0.0;
  double resumeStart = -3.0e38;
  int eyeTet = -1;
  glm::ivec4 eyeVertices(0);
  glm::vec3 startPoint(0.0f);
  int startTet = -1;
  glm::ivec4 startVertices(0);
  if (!parallel)
  {
    const double* range = camera->GetClippingRange();
    depthOrigin = -range[0] / (range[1] - range[0]); // the eye's t
    // Entries from the eye on, less the peels' tolerance: a ray from an eye
    // within rounding of a boundary face enters it at the eye's t, give or
    // take rounding, and must not lose it (nothing behind the eye passes
    // the entry test unless the eye is on that face to rounding).
    resumeStart = depthOrigin - 2e-5;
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
    StartCache& cache = this->Start;
    if (frames.Eye.w > 0.0 &&
      (cache.Mesh != this->Mesh->GetMTime() || cache.Eye != frames.EyeData))
    {
      const double* b = this->Mesh->GetBounds();
      const double size = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) +
        (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
      double moved[3];
      cache.Tet = this->Mesh->NudgeOffBoundary(eyeData, 5e-6 * size, moved);
      cache.Moved = glm::dvec3(moved[0], moved[1], moved[2]);
      cache.Eye = frames.EyeData;
      cache.Mesh = this->Mesh->GetMTime();
    }
    startTet = frames.Eye.w > 0.0 ? static_cast<int>(cache.Tet) : -1;
    if (startTet >= 0)
    {
      const glm::dvec3 center(
        this->Buffers->GetCenter()[0], this->Buffers->GetCenter()[1], this->Buffers->GetCenter()[2]);
      startPoint = glm::vec3((cache.Moved - center) / this->Buffers->GetScale());
      const auto& v = this->Mesh->GetTets()[startTet];
      startVertices = glm::ivec4(v[0], v[1], v[2], v[3]);
    }
    eyeTet = frames.Eye.w > 0.0
      ? static_cast<int>(this->Mesh->FindTet(eyeData, this->EyeTetHint))
      : -1;
    if (eyeTet >= 0)
    {
      this->EyeTetHint = eyeTet;
      const auto& v = this->Mesh->GetTets()[eyeTet];
      eyeVertices = glm::ivec4(v[0], v[1], v[2], v[3]);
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
  const double depthScale = 1.0 / (1.0 - depthOrigin);
  glm::dmat4 absMVP; // for the entry pass's bound on its window positions' rounding
  for (int c = 0; c < 4; ++c)
  {
    absMVP[c] = glm::abs(mvp[c]);
  }
  const glm::vec4 eyeHomogeneous(frames.Eye);
  const vtkIdType numTets = this->Mesh->GetNumberOfTets();
  const int maxSteps = this->MaximumStepsPerRay > 0
    ? this->MaximumStepsPerRay
    : static_cast<int>(std::min<double>(static_cast<double>(numTets) + 16.0,
        std::max(4096.0, 64.0 * std::cbrt(static_cast<double>(numTets)))));
  const bool mip = this->BlendMode == vtkUnstructuredGridVolumeMapper::MAXIMUM_INTENSITY_BLEND;

  const ScopedGLState saved(ostate);
  glDepthRange(0.0, 1.0); // the entry pass's depth ordering needs all of it
  // The renderer's scissor box is in window pixels; our targets start at 0.
  ostate->PushFramebufferBindings();
  ostate->vtkglViewport(0, 0, width, height);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglDisable(GL_SCISSOR_TEST);

  // Start state: nothing composited, resume from the eye (or anywhere).
  int cur = 0;
  gl.WalkFBO[cur]->Bind();
  gl.WalkFBO[cur]->ActivateDrawBuffers(1);
  ostate->vtkglClearColor(0, 0, 0, 0);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  gl.WalkFBO[cur]->ActivateDrawBuffer(1);
  ostate->vtkglClearColor(static_cast<float>(resumeStart), -3.0e38f, 0, 0);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);

  auto runWalk = [&](bool fromEye) {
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
    context->GetShaderCache()->ReadyShaderProgram(walk);
    quad.VAO->Bind();
    this->Buffers->Activate(walk);
    this->Table->Activate(walk);
    gl.Accum[cur]->Activate();
    gl.State[cur]->Activate();
    gl.Entry->Activate();
    gl.OpaqueDepth->Activate();
    walk->SetUniformi("tetAccum", gl.Accum[cur]->GetTextureUnit());
    walk->SetUniformi("tetState", gl.State[cur]->GetTextureUnit());
    walk->SetUniformi("tetEntry", gl.Entry->GetTextureUnit());
    walk->SetUniformi("tetOpaqueDepth", gl.OpaqueDepth->GetTextureUnit());
    SetUniformMatrix(walk, "tetInvMVP", invMVP);
    SetPixelRayUniforms(walk, invMVP);
    walk->SetUniformMatrix3x3("tetLengthMatrix", const_cast<float*>(glm::value_ptr(lengthMatrix)));
    walk->SetUniformf("tetLengthScale", static_cast<float>(lengthScale));
    const float viewport[2] = { static_cast<float>(width), static_cast<float>(height) };
    walk->SetUniform2f("tetViewportSize", viewport);
    walk->SetUniformi("tetEyeTet", eyeTet);
    const int ev01[2] = { eyeVertices.x, eyeVertices.y };
    const int ev23[2] = { eyeVertices.z, eyeVertices.w };
    walk->SetUniform2i("tetEyeVertices01", ev01);
    walk->SetUniform2i("tetEyeVertices23", ev23);
    walk->SetUniform3f("tetStartPoint", glm::value_ptr(startPoint));
    walk->SetUniformi("tetStartTet", startTet);
    const int sv01[2] = { startVertices.x, startVertices.y };
    const int sv23[2] = { startVertices.z, startVertices.w };
    walk->SetUniform2i("tetStartVertices01", sv01);
    walk->SetUniform2i("tetStartVertices23", sv23);
    walk->SetUniformi("tetMaxSteps", maxSteps);
    walk->SetUniformf("tetOpacityThreshold", static_cast<float>(this->OpacityThreshold));
    walk->SetUniformf("tetPeelTolerance", 2e-5f);
    quad.Render();
    glDepthRange(0.0, 1.0); // the entry pass's (the scene's comes back with `saved`)
    gl.Accum[cur]->Deactivate();
    gl.State[cur]->Deactivate();
    gl.Entry->Deactivate();
    gl.OpaqueDepth->Deactivate();
    this->Table->Deactivate();
    this->Buffers->Deactivate();
    cur = next;
    ++this->LastPasses;
  };

  if (eyeTet >= 0 || startTet >= 0)
  {
    runWalk(true);
  }

  const GLsizei faceVertices = static_cast<GLsizei>(3 * this->Buffers->GetNumberOfBoundaryFaces());
  this->LastPeelLimitReached = false;
  gl.Mask->BeginFrame(this->Mesh, this->Buffers->GetCenter(), this->Buffers->GetScale(), mvp,
    frames.Eye, width, height, gl.GrowPixels);
  gl.Mask->SetListing(this->EntryFaceLists == ENTRY_FACE_LISTS_ON ||
    (this->EntryFaceLists == ENTRY_FACE_LISTS_AUTOMATIC && gl.SoftwareRasterizer));
  for (int peel = 0;; ++peel)
  {
    // After the first peel, only rays that left the mesh through a face off
    // its convex hull can enter again: the pass draws the faces near them
    // (listed, -1: all), and without any the frame is complete.  (Listing
    // the first pass's faces too, the front ones, saved nothing measurable.)
    const int listed = peel > 0 ? gl.Mask->ListFaces(context, gl.State[cur], gl.Entry) : -1;
    ostate->vtkglViewport(0, 0, width, height);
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
    vtkShaderProgram* entry = gl.EntryProgram[listed > 0 ? 1 : 0];
    // Entry: the nearest front boundary face beyond each ray's last exit.
    gl.EntryFBO->Bind();
    gl.EntryFBO->ActivateDrawBuffers(1);
    ostate->vtkglEnable(GL_DEPTH_TEST);
    ostate->vtkglDepthFunc(GL_LESS);
    ostate->vtkglDepthMask(GL_TRUE);
    ostate->vtkglClearColor(0, 0, 0, 0);
    ostate->vtkglClearDepth(1.0);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    context->GetShaderCache()->ReadyShaderProgram(entry);
    this->Buffers->Activate(entry);
    gl.State[cur]->Activate();
    gl.OpaqueDepth->Activate();
    if (listed > 0)
    {
      gl.Mask->Activate(entry);
    }
    entry->SetUniformi("tetState", gl.State[cur]->GetTextureUnit());
    entry->SetUniformi("tetOpaqueDepth", gl.OpaqueDepth->GetTextureUnit());
    SetUniformMatrix(entry, "tetEntryMVP", mvp);
    SetUniformMatrix(entry, "tetEntryAbsMVP", absMVP);
    entry->SetUniform4f("tetEntryEye", glm::value_ptr(eyeHomogeneous));
    entry->SetUniformf("tetGrowPixels", gl.GrowPixels);
    SetUniformMatrix(entry, "tetInvMVP", invMVP);
    SetPixelRayUniforms(entry, invMVP);
    const float viewport[2] = { static_cast<float>(width), static_cast<float>(height) };
    entry->SetUniform2f("tetViewportSize", viewport);
    entry->SetUniformf("tetDepthOrigin", static_cast<float>(depthOrigin));
    entry->SetUniformf("tetDepthScale", static_cast<float>(depthScale));
    gl.EmptyVAO->Bind();
    // No near/far clipping: entries between the eye and the near plane (or
    // behind it, in parallel projection) start rays for a camera inside.
    glEnable(GL_DEPTH_CLAMP);
    ++this->LastEntryPasses;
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
    if (samples == 0)
    {
      break;
    }
    runWalk(false);
  }

  if (this->CollectStatistics)
  {
    std::vector<float> steps(static_cast<size_t>(width) * height);
    gl.WalkFBO[cur]->Bind(GL_READ_FRAMEBUFFER);
    gl.WalkFBO[cur]->ActivateReadBuffer(1);
    GLint packAlignment = 4;
    ostate->vtkglGetIntegerv(GL_PACK_ALIGNMENT, &packAlignment);
    ostate->vtkglPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_BLUE, GL_FLOAT, steps.data());
    ostate->vtkglPixelStorei(GL_PACK_ALIGNMENT, packAlignment);
    double total = 0.0;
    for (float s : steps)
    {
      total += s;
    }
    this->LastTetsVisited = static_cast<vtkIdType>(total);
  }

  // Over the scene, in the renderer's viewport.
  ostate->PopFramebufferBindings();
  ostate->vtkglViewport(originX, originY, width, height);
  gl.Composite->Render(context, gl.Accum[cur], gl.State[cur], 1, mip, this->Table);
  this->ForgetRenderProblems();
  vtkOpenGLCheckErrorMacro("failed after vtkGPUTetraRayCastMapper::RenderVolume");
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
