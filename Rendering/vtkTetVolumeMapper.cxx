#include "vtkTetVolumeMapper.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPlaneCollection.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTetGLM.h"
#include "vtkTetGLUtilities.h"
#include "vtkTetLighting.h"
#include "vtkTetMesh.h"
#include "vtkTetMeshBuffers.h"
#include "vtkTetOpaqueDepth.h"
#include "vtkTetPreIntegrationTable.h"
#include "vtkTetReducedImage.h"
#include "vtkTetTransferFunction.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <sstream>

//------------------------------------------------------------------------------
vtkTetVolumeMapper::vtkTetVolumeMapper()
{
  this->Mesh = vtkSmartPointer<vtkTetMesh>::New();
  this->TransferFunction = vtkSmartPointer<vtkTetTransferFunction>::New();
  this->Table = vtkSmartPointer<vtkTetPreIntegrationTable>::New();
  this->Buffers = vtkSmartPointer<vtkTetMeshBuffers>::New();
  this->ReducedImage = vtkSmartPointer<vtkTetReducedImage>::New();
  this->Lighting.reset(new vtkTetLighting);
  // Mesh preparation is the long part of a first frame: it is the mapper's
  // progress (ProgressEvent, GetProgress()).
  vtkNew<vtkCallbackCommand> forward;
  forward->SetClientData(this);
  forward->SetCallback([](vtkObject*, unsigned long, void* self, void* fraction) {
    static_cast<vtkTetVolumeMapper*>(self)->UpdateProgress(*static_cast<double*>(fraction));
  });
  this->Mesh->AddObserver(vtkCommand::ProgressEvent, forward);
}

vtkTetVolumeMapper::~vtkTetVolumeMapper() = default;

//------------------------------------------------------------------------------
int vtkTetVolumeMapper::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

void vtkTetVolumeMapper::SetInputData(vtkDataSet* input)
{
  this->SetInputDataInternal(0, input);
}

void vtkTetVolumeMapper::SetInputData(vtkUnstructuredGridBase* input)
{
  this->SetInputDataInternal(0, input);
}

//------------------------------------------------------------------------------
std::string vtkTetVolumeMapper::ComposeShader(const char* source, const std::string& defines) const
{
  return vtkTetGLUtilities::ComposeShader(source, this->GetShaderVariant() + defines);
}

//------------------------------------------------------------------------------
std::string vtkTetVolumeMapper::GetShaderVariant() const
{
  const bool mip = this->BlendMode == vtkUnstructuredGridVolumeMapper::MAXIMUM_INTENSITY_BLEND;
  const int planes = this->GetNumberOfClipPlanesUsed();
  return this->Buffers->GetShaderDefines() + (mip ? "#define TET_MAXIMUM_INTENSITY\n" : "") +
    (planes > 0 ? "#define TET_CLIP_PLANES " + std::to_string(planes) + "\n" : "") +
    this->Lighting->GetDefines();
}

//------------------------------------------------------------------------------
int vtkTetVolumeMapper::GetNumberOfClipPlanesUsed() const
{
  return this->ClippingPlanes ? std::min(this->ClippingPlanes->GetNumberOfItems(), 6) : 0;
}

//------------------------------------------------------------------------------
void vtkTetVolumeMapper::SetClippingUniforms(vtkShaderProgram* program) const
{
  const int count = this->GetNumberOfClipPlanesUsed();
  if (count > 0)
  {
    program->SetUniform4fv("tetClipPlanes", count, this->ClipPlanes);
  }
}

//------------------------------------------------------------------------------
void vtkTetVolumeMapper::ComputeClipPlanes(vtkVolume* vol)
{
  const int count = this->GetNumberOfClipPlanesUsed();
  // Data coordinates are center + scale * normalized ones.
  const double* center = this->Buffers->GetCenter();
  const double scale = this->Buffers->GetScale();
  for (int i = 0; i < count; ++i)
  {
    double eq[4];
    this->GetClippingPlaneInDataCoords(vol->GetMatrix(), i, eq);
    const glm::dvec3 normal(eq[0], eq[1], eq[2]);
    const double length = glm::length(normal);
    const double offset = glm::dot(normal, glm::dvec3(center[0], center[1], center[2])) + eq[3];
    // A plane without a normal keeps all or nothing, by its offset's sign.
    const glm::dvec4 p = length > 0.0 && std::isfinite(length)
      ? glm::dvec4(normal / length, offset / (length * scale))
      : glm::dvec4(0.0, 0.0, 0.0, offset >= 0.0 ? 1.0 : -1.0);
    for (int k = 0; k < 4; ++k)
    {
      this->ClipPlanes[i][k] = static_cast<float>(p[k]);
    }
  }
}

//------------------------------------------------------------------------------
void vtkTetVolumeMapper::ReportInputError(const std::string& message)
{
  if (message != this->LastInputError)
  {
    this->LastInputError = message;
    vtkErrorMacro("Cannot render this input: " << message);
  }
}

//------------------------------------------------------------------------------
void vtkTetVolumeMapper::ReportRenderProblem(const std::string& message, bool warning)
{
  this->RenderProblemReported = true;
  if (message != this->LastRenderProblem)
  {
    this->LastRenderProblem = message;
    if (warning)
    {
      vtkWarningMacro(<< message);
    }
    else
    {
      vtkErrorMacro(<< message);
    }
  }
}

//------------------------------------------------------------------------------
void vtkTetVolumeMapper::ForgetRenderProblems()
{
  if (!this->RenderProblemReported)
  {
    this->LastRenderProblem.clear();
  }
}

//------------------------------------------------------------------------------
bool vtkTetVolumeMapper::ExtractScalars(vtkDataSet* grid)
{
  int cellFlag = 0;
  vtkDataArray* array = vtkAbstractMapper::GetScalars(grid, this->ScalarMode,
    this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!array)
  {
    this->ReportInputError("it has no scalars to render (for a named array use "
                           "SelectScalarArray and SetScalarModeToUsePointFieldData or "
                           "SetScalarModeToUseCellFieldData)");
    return false;
  }
  std::ostringstream selection;
  selection << this->ScalarMode << ' ' << this->ArrayAccessMode << ' ' << this->ArrayId << ' '
            << (this->ArrayName ? this->ArrayName : "") << ' ' << this->VectorMode << ' '
            << this->VectorComponent << ' ' << cellFlag;
  if (array == this->LastScalarArray && array->GetMTime() == this->LastScalarArrayTime &&
    selection.str() == this->LastScalarSelection)
  {
    return true;
  }
  const int comps = array->GetNumberOfComponents();
  if (this->VectorMode == COMPONENT && this->VectorComponent >= comps)
  {
    std::ostringstream msg;
    msg << "scalar component " << this->VectorComponent << " was asked for, but the array '"
        << (array->GetName() ? array->GetName() : "") << "' has " << comps;
    this->ReportInputError(msg.str());
    return false;
  }
  const int component = comps == 1 ? 0 : this->VectorComponent;
  const bool magnitude = comps > 1 && this->VectorMode == MAGNITUDE;
  auto value = [&](vtkIdType id) {
    if (!magnitude)
    {
      return array->GetComponent(id, component);
    }
    double sum = 0.0;
    for (int c = 0; c < comps; ++c)
    {
      const double v = array->GetComponent(id, c);
      sum += v * v;
    }
    return std::sqrt(sum);
  };

  this->CellScalars = cellFlag == 1;
  const vtkIdType expected =
    this->CellScalars ? grid->GetNumberOfCells() : grid->GetNumberOfPoints();
  if (array->GetNumberOfTuples() < expected)
  {
    this->ReportInputError("its scalar array is shorter than the mesh");
    return false;
  }
  if (this->CellScalars)
  {
    const auto& cells = this->Mesh->GetTetCells();
    this->ScalarValues.resize(cells.size());
    for (size_t t = 0; t < cells.size(); ++t)
    {
      this->ScalarValues[t] = static_cast<float>(value(cells[t]));
    }
  }
  else
  {
    const vtkIdType n = this->Mesh->GetNumberOfPoints();
    this->ScalarValues.resize(n);
    for (vtkIdType p = 0; p < n; ++p)
    {
      this->ScalarValues[p] = static_cast<float>(value(p));
    }
  }
  this->ScalarRange[0] = VTK_DOUBLE_MAX;
  this->ScalarRange[1] = VTK_DOUBLE_MIN;
  for (float v : this->ScalarValues)
  {
    if (std::isfinite(v))
    {
      this->ScalarRange[0] = std::min(this->ScalarRange[0], static_cast<double>(v));
      this->ScalarRange[1] = std::max(this->ScalarRange[1], static_cast<double>(v));
    }
  }
  this->LastScalarArray = array;
  this->LastScalarArrayTime = array->GetMTime();
  this->LastScalarSelection = selection.str();
  this->ScalarsUploadTime.Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkTetVolumeMapper::PrepareInput(vtkVolume* vol)
{
  if (this->GetNumberOfInputConnections(0) > 0 && this->GetInputAlgorithm())
  {
    this->GetInputAlgorithm()->Update();
  }
  vtkDataSet* input = this->GetDataSetInput();
  if (!input)
  {
    this->ReportInputError("no input (SetInputData or SetInputConnection)");
    return false;
  }
  // Geometry and topology decide the mesh; the data arrays only the scalars,
  // except for inputs that had to be split (their scalars live in the split).
  vtkMTimeType geometryTime = input->vtkObject::GetMTime();
  if (vtkPointSet* ps = vtkPointSet::SafeDownCast(input))
  {
    if (ps->GetPoints())
    {
      geometryTime = std::max(geometryTime, ps->GetPoints()->GetMTime());
    }
  }
  if (vtkUnstructuredGrid* ug = vtkUnstructuredGrid::SafeDownCast(input))
  {
    if (ug->GetCells())
    {
      geometryTime = std::max(geometryTime, ug->GetCells()->GetMTime());
    }
  }
  const vtkMTimeType dataTime = input->GetMTime();
  // A split input's new point data (a time step) reaches the split without
  // a rebuild where its points stayed as they were (vtkTetMesh::UpdatePointData).
  const bool split = this->MeshValid && this->Mesh->GetPreparedGrid() != input;
  if (input != this->LastInput || geometryTime != this->LastGeometryTime ||
    this->MergeDuplicatePoints != this->LastMerge ||
    (split && dataTime != this->LastDataTime && !this->Mesh->UpdatePointData(input)))
  {
    this->Mesh->SetMergeDuplicatePoints(this->MergeDuplicatePoints);
    this->MeshValid = this->Mesh->Build(input);
    this->LastInput = input;
    this->LastGeometryTime = geometryTime;
    this->LastMerge = this->MergeDuplicatePoints;
    this->LastScalarArray = nullptr;
    this->LastInputError.clear();
    if (!this->MeshValid)
    {
      this->ReportInputError(this->Mesh->GetLastError());
    }
  }
  this->LastDataTime = dataTime;
  if (!this->MeshValid)
  {
    return false;
  }
  if (!this->ExtractScalars(this->Mesh->GetPreparedGrid()))
  {
    return false;
  }
  if (!this->TransferFunction->Update(vol->GetProperty(), this->OpacityConvention))
  {
    this->ReportInputError(this->TransferFunction->GetLastError());
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkTetVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  const double start = vtkTimerLog::GetUniversalTime();
  this->LastTetsVisited = 0;
  this->LastPasses = 0;
  this->LastBytesUploaded = 0;
  vtkOpenGLRenderWindow* context = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!context)
  {
    this->ReportInputError("the render window is not an OpenGL one");
    return;
  }
  if (!this->PrepareInput(vol))
  {
    return;
  }
  // vtkCamera keeps at least 1e-20 between eye and focal point and between
  // the clipping planes; a mesh that small against them cannot be resolved
  // along the rays in float.  Say so instead of drawing nothing.
  const double* range = ren->GetActiveCamera()->GetClippingRange();
  if (!(vol->GetLength() > 1e-6 * (range[1] - range[0])))
  {
    this->ReportInputError("the mesh is too small for the camera's depth range (VTK's camera "
                           "keeps at least 1e-20 between its clipping planes): scale the data, "
                           "e.g. with the volume's matrix");
    return;
  }
  if (!this->Buffers->Update(context, this->Mesh, this->GetBufferLayout(), this->ScalarValues,
        this->CellScalars, this->ScalarsUploadTime.GetMTime()))
  {
    this->ReportInputError(std::string("it does not fit this GPU: ") + this->Buffers->GetLastError());
    return;
  }
  this->LastBytesUploaded = this->Buffers->GetLastUploadBytes();
  this->LastPrepareMilliseconds = 1000.0 * (vtkTimerLog::GetUniversalTime() - start);
  if (!this->Table->Update(context) || !this->TransferFunction->Upload(context))
  {
    return;
  }
  this->RenderProblemReported = false;
  this->ChooseImageSampleDistance(vol);
  const FrameViewport vp = this->GetFrameViewport(ren);
  if (vp.IsReduced() && !this->ReducedImage->Prepare(context, vp.RayWidth, vp.RayHeight))
  {
    this->ReportRenderProblem(
      "Could not make the coarse image of interactive frames: they are drawn in full.", true);
    this->FrameSampleDistance = 1.0;
  }
  this->LastImageSampleDistance = this->FrameSampleDistance > 1.0 && vp.IsReduced()
    ? static_cast<double>(vp.Width) / vp.RayWidth
    : 1.0;
  // As VTK's mappers time it: the frame, not the input's preparation.
  const double drawStart = vtkTimerLog::GetUniversalTime();
  if (this->ClippingPlanes && this->ClippingPlanes->GetNumberOfItems() > 6)
  {
    this->ReportRenderProblem("More than 6 clipping planes: only the first 6 are used.");
  }
  this->ComputeClipPlanes(vol);
  this->Lighting->Update(ren, vol->GetProperty(),
    this->BlendMode == vtkUnstructuredGridVolumeMapper::COMPOSITE_BLEND, this->CellScalars,
    std::max(std::abs(this->ScalarRange[0]), std::abs(this->ScalarRange[1])));
  if (this->Lighting->GetNumberOfIgnoredLights() > 0)
  {
    this->ReportRenderProblem("shading uses the first " +
        std::to_string(vtkTetLighting::MaxLights) + " switched-on lights; " +
        std::to_string(this->Lighting->GetNumberOfIgnoredLights()) + " more are left out",
      true);
  }
  this->RenderVolume(ren, vol, context);
  const double end = vtkTimerLog::GetUniversalTime();
  this->LastDrawSeconds = end - drawStart;
  this->TimeToDraw = this->LastDrawSeconds;
  this->LastInputError.clear();
  this->LastFrameMilliseconds = 1000.0 * (end - start);
}

//------------------------------------------------------------------------------
void vtkTetVolumeMapper::ChooseImageSampleDistance(vtkVolume* vol)
{
  if (this->AutoAdjustSampleDistances)
  {
    // A frame's cost grows with its pixels, 1 / d^2.  The first frame (no
    // time yet) and a still render's (hours allocated) come out at the
    // minimum; changes under 10% are not made, so that the coarse image's
    // size does not change every frame.
    const double allocated = vol->GetAllocatedRenderTime();
    double d = this->ImageSampleDistance;
    const double proposed = this->LastDrawSeconds > 0.0 && allocated > 0.0
      ? d * std::sqrt(this->LastDrawSeconds / allocated)
      : 0.0;
    if (std::abs(proposed - d) > 0.1 * d)
    {
      d = proposed;
    }
    d = std::min(d, static_cast<double>(this->MaximumImageSampleDistance));
    d = std::max(d, static_cast<double>(this->MinimumImageSampleDistance));
    // Set without Modified(), as VTK's mappers do: it is the frame's state.
    this->ImageSampleDistance = static_cast<float>(d);
  }
  this->FrameSampleDistance = this->ImageSampleDistance;
}

//------------------------------------------------------------------------------
vtkTetVolumeMapper::FrameViewport vtkTetVolumeMapper::GetFrameViewport(vtkRenderer* ren) const
{
  FrameViewport vp;
  ren->GetTiledSizeAndOrigin(&vp.Width, &vp.Height, &vp.OriginX, &vp.OriginY);
  vtkTetReducedImage::GetReducedSize(
    vp.Width, vp.Height, this->FrameSampleDistance, vp.RayWidth, vp.RayHeight);
  return vp;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkTetVolumeMapper::CaptureOpaqueDepth(
  vtkOpenGLRenderWindow* context, const FrameViewport& vp, vtkTetOpaqueDepth* depth)
{
  depth->Capture(context, vp.OriginX, vp.OriginY, vp.Width, vp.Height);
  if (!vp.IsReduced())
  {
    return depth->GetTexture();
  }
  return this->ReducedImage->ReduceDepth(context, depth->GetTexture(), vp.RayWidth, vp.RayHeight);
}

//------------------------------------------------------------------------------
void vtkTetVolumeMapper::BeginComposite(vtkOpenGLRenderWindow* context, const FrameViewport& vp)
{
  if (vp.IsReduced())
  {
    this->ReducedImage->BeginComposite(context, vp.RayWidth, vp.RayHeight);
  }
  else
  {
    context->GetState()->vtkglViewport(vp.OriginX, vp.OriginY, vp.Width, vp.Height);
  }
}

void vtkTetVolumeMapper::EndComposite(vtkOpenGLRenderWindow* context, const FrameViewport& vp)
{
  if (vp.IsReduced())
  {
    this->ReducedImage->EndComposite(context, vp.OriginX, vp.OriginY, vp.Width, vp.Height);
  }
}

//------------------------------------------------------------------------------
void vtkTetVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Buffers->ReleaseGraphicsResources(window);
  this->Table->ReleaseGraphicsResources(window);
  this->TransferFunction->ReleaseGraphicsResources(window);
  this->ReducedImage->ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
vtkTetMesh* vtkTetVolumeMapper::GetMesh() const
{
  return this->Mesh;
}

//------------------------------------------------------------------------------
vtkIdType vtkTetVolumeMapper::GetGPUMemoryBytes()
{
  return this->Buffers->GetGPUMemoryBytes();
}

double vtkTetVolumeMapper::GetGPUBytesPerTet()
{
  const vtkIdType tets = this->Mesh->GetNumberOfTets();
  return tets > 0 ? static_cast<double>(this->GetGPUMemoryBytes()) / tets : 0.0;
}

//------------------------------------------------------------------------------
void vtkTetVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VectorMode: " << this->VectorMode << "\n";
  os << indent << "VectorComponent: " << this->VectorComponent << "\n";
  os << indent << "OpacityConvention: " << this->OpacityConvention << "\n";
  os << indent << "MergeDuplicatePoints: " << this->MergeDuplicatePoints << "\n";
  os << indent << "CollectStatistics: " << this->CollectStatistics << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "MinimumImageSampleDistance: " << this->MinimumImageSampleDistance << "\n";
  os << indent << "MaximumImageSampleDistance: " << this->MaximumImageSampleDistance << "\n";
  os << indent << "AutoAdjustSampleDistances: " << this->AutoAdjustSampleDistances << "\n";
  os << indent << "LastImageSampleDistance: " << this->LastImageSampleDistance << "\n";
  os << indent << "LastTetsVisited: " << this->LastTetsVisited << "\n";
  os << indent << "LastPasses: " << this->LastPasses << "\n";
  os << indent << "LastFrameMilliseconds: " << this->LastFrameMilliseconds << "\n";
}
