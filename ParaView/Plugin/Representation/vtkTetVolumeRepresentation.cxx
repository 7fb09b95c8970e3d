#include "vtkTetVolumeRepresentation.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCellTypes.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataSet.h"
#include "vtkGPUCellProjectionMapper.h"
#include "vtkGPUTetraRayCastMapper.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODVolume.h"
#include "vtkPVRenderView.h"
#include "vtkRenderWindow.h"
#include "vtkVolumeProperty.h"
#include "vtkVolumeRepresentationPreprocessor.h"

#include <cstring>
#include <sstream>

vtkStandardNewMacro(vtkTetVolumeRepresentation);

//------------------------------------------------------------------------------
vtkTetVolumeRepresentation::vtkTetVolumeRepresentation()
{
  this->RayCast = vtkGPUTetraRayCastMapper::New();
  this->CellProjection = vtkGPUCellProjectionMapper::New();
  this->AddVolumeMapper(RayCastName(), this->RayCast);
  this->AddVolumeMapper(CellProjectionName(), this->CellProjection);
  this->SetTetVolumeMapper(RayCastName());
}

//------------------------------------------------------------------------------
void vtkTetVolumeRepresentation::SetTetVolumeMapper(const char* name)
{
  if (!name || (strcmp(name, RayCastName()) != 0 && strcmp(name, CellProjectionName()) != 0))
  {
    vtkErrorMacro("Unknown TetVolume mapper \"" << (name ? name : "(null)") << "\"; use \""
                                                << RayCastName() << "\" or \""
                                                << CellProjectionName() << "\".");
    return;
  }
  if (this->ActiveMapperName != name)
  {
    // The mapper left behind gives its GL objects back now, while the
    // view's window is current-able; left to its destructor, they would be
    // released after ParaView closed the window (GLXBadContext at exit).
    this->ReleaseMapperResources();
    this->ActiveMapperName = name;
    this->Superclass::SetActiveVolumeMapper(name);
  }
}

//------------------------------------------------------------------------------
void vtkTetVolumeRepresentation::ReleaseMapperResources()
{
  vtkPVRenderView* view = vtkPVRenderView::SafeDownCast(this->GetView());
  vtkRenderWindow* window = view ? view->GetRenderWindow() : nullptr;
  if (window)
  {
    this->RayCast->ReleaseGraphicsResources(window);
    this->CellProjection->ReleaseGraphicsResources(window);
  }
}

//------------------------------------------------------------------------------
bool vtkTetVolumeRepresentation::RemoveFromView(vtkView* view)
{
  this->ReleaseMapperResources();
  return this->Superclass::RemoveFromView(view);
}

//------------------------------------------------------------------------------
void vtkTetVolumeRepresentation::SetActiveVolumeMapper(const char* name)
{
  if (name && (strcmp(name, RayCastName()) == 0 || strcmp(name, CellProjectionName()) == 0))
  {
    this->SetTetVolumeMapper(name);
  }
}

//------------------------------------------------------------------------------
vtkTetVolumeRepresentation::~vtkTetVolumeRepresentation()
{
  this->RayCast->Delete();
  this->CellProjection->Delete();
}

//------------------------------------------------------------------------------
int vtkTetVolumeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_UPDATE())
  {
    // Exact pieces: see the class comment.
    vtkPVRenderView::SetRedistributionModeToSplitBoundaryCells(inInfo, this);
    // With no cell on any rank there is nothing to order, and ParaView
    // 5.11's kd-tree (vtkDIYKdTreeUtilities::GenerateCuts) aborts on an
    // empty point set; all ranks run this request, so the sum is safe.
    vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
    if (controller && controller->GetNumberOfProcesses() > 1)
    {
      vtkDataSet* piece = vtkDataSet::SafeDownCast(this->Preprocessor->GetOutputDataObject(0));
      vtkIdType local = piece ? piece->GetNumberOfCells() : 0, total = 0;
      controller->AllReduce(&local, &total, 1, vtkCommunicator::SUM_OP);
      if (total == 0)
      {
        outInfo->Remove(vtkPVRenderView::NEED_ORDERED_COMPOSITING());
        vtkPVRenderView::SetOrderedCompositingConfiguration(inInfo, this, 0);
      }
    }
  }
  else if (request_type == vtkPVView::REQUEST_RENDER())
  {
    // A rank with no cells (more ranks than pieces, or a kd-tree box
    // outside the mesh) has nothing to draw; the mappers would call that
    // bad input.
    vtkAlgorithmOutput* port = vtkPVRenderView::GetPieceProducer(inInfo, this);
    vtkDataSet* piece =
      port ? vtkDataSet::SafeDownCast(port->GetProducer()->GetOutputDataObject(port->GetIndex()))
           : nullptr;
    if (!piece || piece->GetNumberOfCells() == 0)
    {
      this->Actor->SetMapper(nullptr);
      return 1;
    }
    // ParaView's volume skips a piece without the chosen array silently
    // (vtkPVLODVolume::CanRender), so the mappers would never say it.
    if (!this->CheckPiece(piece))
    {
      this->Actor->SetMapper(nullptr);
      return 1;
    }
    // ParaView's colour map chooses magnitude or a component of vectors.
    vtkVolumeProperty* property = this->Property.GetPointer();
    vtkColorTransferFunction* ctf = property ? property->GetRGBTransferFunction(0) : nullptr;
    if (ctf && property->GetIndependentComponents())
    {
      const bool component = ctf->GetVectorMode() == vtkScalarsToColors::COMPONENT;
      const int mode = component ? vtkTetVolumeMapper::COMPONENT : vtkTetVolumeMapper::MAGNITUDE;
      vtkTetVolumeMapper* mappers[] = { this->RayCast, this->CellProjection };
      for (vtkTetVolumeMapper* mapper : mappers)
      {
        mapper->SetVectorMode(mode);
        mapper->SetVectorComponent(ctf->GetVectorComponent());
      }
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkTetVolumeRepresentation::CheckPiece(vtkDataSet* piece)
{
  // Counting the cell types is a pass over the cells: once per new piece.
  if (piece != this->CheckedPiece || piece->GetMTime() != this->CheckedPieceTime)
  {
    this->CheckedPiece = piece;
    this->CheckedPieceTime = piece->GetMTime();
    this->PieceFlatCells = 0;
    for (vtkIdType c = 0; c < piece->GetNumberOfCells(); ++c)
    {
      this->PieceFlatCells += vtkCellTypes::GetDimension(piece->GetCellType(c)) < 3 ? 1 : 0;
    }
  }
  const vtkIdType cells = piece->GetNumberOfCells();
  vtkAbstractVolumeMapper* mapper = this->GetActiveVolumeMapper();
  const char* name = mapper->GetArrayName();
  int cellFlag = 0;
  const bool scalars = vtkAbstractMapper::GetScalars(piece, mapper->GetScalarMode(),
                         mapper->GetArrayAccessMode(), mapper->GetArrayId(), name, cellFlag) != nullptr;

  std::ostringstream problem;
  bool drawable = false;
  if (this->PieceFlatCells == cells)
  {
    problem << "it has no 3D cells (only points, lines or surfaces); nothing is drawn.";
  }
  else if (!scalars && (!name || !name[0]))
  {
    problem << "no array is chosen to render (Coloring); nothing is drawn.";
  }
  else if (!scalars)
  {
    const bool cellData = mapper->GetScalarMode() == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA;
    problem << "it has no " << (cellData ? "cell" : "point") << " array '" << name
            << "'; nothing is drawn.";
  }
  else
  {
    drawable = true;
    if (this->PieceFlatCells > 0)
    {
      problem << this->PieceFlatCells
              << " of its cells are not 3D (points, lines or surfaces) and are not drawn.";
    }
  }
  if (problem.str().empty())
  {
    this->LastPieceProblem.clear();
    return true;
  }
  std::ostringstream message;
  message << "TetVolume: the data";
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    message << " on rank " << controller->GetLocalProcessId() << " of "
            << controller->GetNumberOfProcesses();
  }
  message << " (" << cells << " cells): " << problem.str();
  // Once per problem, not once per frame.
  if (message.str() != this->LastPieceProblem)
  {
    this->LastPieceProblem = message.str();
    if (drawable)
    {
      vtkWarningMacro(<< this->LastPieceProblem);
    }
    else
    {
      vtkErrorMacro(<< this->LastPieceProblem);
    }
  }
  return drawable;
}

//------------------------------------------------------------------------------
void vtkTetVolumeRepresentation::SetTetBlendMode(int mode)
{
  this->RayCast->SetBlendMode(mode);
  this->CellProjection->SetBlendMode(mode);
}

//------------------------------------------------------------------------------
void vtkTetVolumeRepresentation::SetTetOpacityConvention(int convention)
{
  this->RayCast->SetOpacityConvention(convention);
  this->CellProjection->SetOpacityConvention(convention);
}

//------------------------------------------------------------------------------
void vtkTetVolumeRepresentation::SetTetMergeDuplicatePoints(bool merge)
{
  this->RayCast->SetMergeDuplicatePoints(merge);
  this->CellProjection->SetMergeDuplicatePoints(merge);
}

//------------------------------------------------------------------------------
void vtkTetVolumeRepresentation::SetTetOpacityThreshold(double threshold)
{
  this->RayCast->SetOpacityThreshold(threshold);
}

//------------------------------------------------------------------------------
void vtkTetVolumeRepresentation::SetTetShade(bool shade)
{
  this->Property->SetShade(shade ? 1 : 0);
}

void vtkTetVolumeRepresentation::SetTetAmbient(double ambient)
{
  this->Property->SetAmbient(ambient);
}

void vtkTetVolumeRepresentation::SetTetDiffuse(double diffuse)
{
  this->Property->SetDiffuse(diffuse);
}

void vtkTetVolumeRepresentation::SetTetSpecular(double specular)
{
  this->Property->SetSpecular(specular);
}

void vtkTetVolumeRepresentation::SetTetSpecularPower(double power)
{
  this->Property->SetSpecularPower(power);
}

//------------------------------------------------------------------------------
void vtkTetVolumeRepresentation::SetTetMaximumPeels(int peels)
{
  this->RayCast->SetMaximumPeels(peels);
}

//------------------------------------------------------------------------------
void vtkTetVolumeRepresentation::SetTetMaximumStepsPerRay(int steps)
{
  this->RayCast->SetMaximumStepsPerRay(steps);
}

//------------------------------------------------------------------------------
vtkGPUTetraRayCastMapper* vtkTetVolumeRepresentation::GetRayCastMapper()
{
  return this->RayCast;
}

//------------------------------------------------------------------------------
vtkGPUCellProjectionMapper* vtkTetVolumeRepresentation::GetCellProjectionMapper()
{
  return this->CellProjection;
}

//------------------------------------------------------------------------------
void vtkTetVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RayCast: " << this->RayCast << "\n";
  os << indent << "CellProjection: " << this->CellProjection << "\n";
}
