/**
 * @class vtkTetVolumeRepresentation
 * @brief ParaView's Volume representation of unstructured grids with the
 * TetVolume mappers.
 *
 * vtkUnstructuredGridVolumeRepresentation with vtkGPUTetraRayCastMapper
 * ("TetVolume ray cast") and vtkGPUCellProjectionMapper ("TetVolume cell
 * projection") registered, and their settings forwarded to both.  The
 * transfer functions, the scalar array and its association are ParaView's,
 * set by the superclass.
 *
 * In parallel, ParaView redistributes the mesh over the ranks along a
 * kd-tree and IceT composites the ranks' pictures in the kd-tree's
 * visibility order.  Cells crossing a kd-tree plane are split at that plane
 * (vtkRedistributeDataSetFilter's SPLIT_BOUNDARY_CELLS), so each rank holds
 * exactly the mesh inside its box: the segment of a ray in each box is
 * integrated exactly, and compositing the boxes in order gives the one-rank
 * picture (the default, assigning each cell to one rank, leaves cells
 * sticking out of their box and the order of the pieces along a ray wrong
 * there).  A rank whose piece is empty draws nothing, silently; a mesh with
 * no cell on any rank asks for no ordered compositing (ParaView 5.11's
 * kd-tree aborts on it).  A piece without 3D cells or without the chosen
 * array draws nothing and says so once, with its rank (CheckPiece).
 */
#ifndef vtkTetVolumeRepresentation_h
#define vtkTetVolumeRepresentation_h

#include "vtkRemotingTetVolumeModule.h" // for export macro
#include "vtkUnstructuredGridVolumeRepresentation.h"

#include <string> // for std::string

class vtkDataSet;
class vtkGPUCellProjectionMapper;
class vtkGPUTetraRayCastMapper;

class VTKREMOTINGTETVOLUME_EXPORT vtkTetVolumeRepresentation
  : public vtkUnstructuredGridVolumeRepresentation
{
public:
  static vtkTetVolumeRepresentation* New();
  vtkTypeMacro(vtkTetVolumeRepresentation, vtkUnstructuredGridVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The names under which the two mappers are registered. */
  static const char* RayCastName() { return "TetVolume ray cast"; }
  static const char* CellProjectionName() { return "TetVolume cell projection"; }

  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  /**
   * The mapper, by one of the two names above.  ParaView's own SelectMapper
   * property (inherited, "Projected tetra" by default) reaches
   * SetActiveVolumeMapper too; only our names are taken there, so the
   * order in which the two properties are pushed does not matter.
   */
  void SetTetVolumeMapper(const char* name);
  void SetActiveVolumeMapper(const char* name) override;

  ///@{
  /**
   * Forwarded to both mappers: BlendMode (composite 0, maximum intensity
   * 1), OpacityConvention, MergeDuplicatePoints.  Mapper settings change the
   * picture, not the data, so they do not make the representation execute
   * again (in parallel that would redistribute the mesh again).
   */
  void SetTetBlendMode(int mode);
  void SetTetOpacityConvention(int convention);
  void SetTetMergeDuplicatePoints(bool merge);
  ///@}

  ///@{
  /** Forwarded to the ray caster. */
  void SetTetOpacityThreshold(double threshold);
  void SetTetMaximumPeels(int peels);
  void SetTetMaximumStepsPerRay(int steps);
  ///@}

  ///@{
  /**
   * Shading, forwarded to the volume property (component 0): both mappers
   * light each tet with its scalar gradient under the view's lights (exact,
   * see the README).  ParaView 5.11's own Shade is an image-volume property.
   */
  void SetTetShade(bool shade);
  void SetTetAmbient(double ambient);
  void SetTetDiffuse(double diffuse);
  void SetTetSpecular(double specular);
  void SetTetSpecularPower(double power);
  ///@}

  vtkGPUTetraRayCastMapper* GetRayCastMapper();
  vtkGPUCellProjectionMapper* GetCellProjectionMapper();

protected:
  vtkTetVolumeRepresentation();
  ~vtkTetVolumeRepresentation() override;

  /** Gives the mappers' GL objects back while the view's window lives. */
  bool RemoveFromView(vtkView* view) override;

private:
  vtkTetVolumeRepresentation(const vtkTetVolumeRepresentation&) = delete;
  void operator=(const vtkTetVolumeRepresentation&) = delete;

  void ReleaseMapperResources();

  /**
   * Whether this rank's piece can be drawn: it has 3D cells and the array
   * the mapper renders.  Says what is wrong once, with the rank (a missing
   * array would otherwise go unsaid: ParaView skips such a volume).
   */
  bool CheckPiece(vtkDataSet* piece);

  std::string LastPieceProblem;
  vtkDataSet* CheckedPiece = nullptr; // compared, never dereferenced
  vtkMTimeType CheckedPieceTime = 0;
  vtkIdType PieceFlatCells = 0;

  std::string ActiveMapperName;
  vtkGPUTetraRayCastMapper* RayCast;
  vtkGPUCellProjectionMapper* CellProjection;
};

#endif
