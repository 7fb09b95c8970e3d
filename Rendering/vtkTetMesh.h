/**
 * @class   vtkTetMesh
 * @brief   A tetrahedral mesh prepared for GPU volume rendering.
 *
 * vtkTetMesh turns any vtkDataSet into what both TetVolume mappers and
 * vtkMPVONCVisibilitySort need:
 *  - positively oriented tetrahedra (inverted ones are re-oriented and
 *    counted; zero-volume and invalid ones are dropped and counted),
 *  - the face adjacency: for tet t, Neighbor(t, i) is the tet across the face
 *    opposite vertex i, or -1 on the boundary,
 *  - the boundary faces, each as tet * 4 + face, and which of them lie on
 *    the mesh's convex hull (a ray that leaves through one of those can
 *    never come back in).
 *
 * Cells that are not tetrahedra are split with vtkDataSetTriangleFilter
 * (which keeps the point and cell data); 0D, 1D and 2D cells are ignored and
 * counted.  The adjacency is found in O(n) time: each tet's faces go into
 * the bucket of their smallest vertex, and each bucket is sorted by the
 * other two (in parallel).  A face shared by more than two tets is
 * non-manifold: it is counted, and each tet keeps it as a boundary face
 * rather than being linked to an arbitrary partner.
 *
 * Face i of tet (v0, v1, v2, v3) is the one opposite vertex i; its vertices,
 * in the order GetFaceVertices() gives them, wind counter-clockwise seen from
 * outside the tet.
 *
 * Build() reports its progress as ProgressEvent with the fraction done
 * (a double*) as call data.
 *
 * Scalars are not part of the mesh: GetPreparedGrid() is the tetrahedral
 * grid the tets index (its points and point data are the input's, its cell
 * data is per tet of the split), and GetTetCell(t) the cell of that grid a
 * tet came from.
 */

#ifndef vtkTetMesh_h
#define vtkTetMesh_h

#include "vtkObject.h"
#include "vtkRenderingTetVolumeModule.h" // For export macro
#include "vtkSmartPointer.h"             // For ivars
#include "vtkType.h"                     // For vtkIdType

#include <array>  // For std::array
#include <string> // For std::string
#include <vector> // For std::vector

class vtkAlgorithm;
class vtkDataSet;
class vtkUnstructuredGrid;

class VTKRENDERINGTETVOLUME_EXPORT vtkTetMesh : public vtkObject
{
public:
  static vtkTetMesh* New();
  vtkTypeMacro(vtkTetMesh, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Merge points that have exactly the same coordinates before building the
   * adjacency (needed for meshes written cell by cell).  Off by default.
   */
  vtkSetMacro(MergeDuplicatePoints, bool);
  vtkGetMacro(MergeDuplicatePoints, bool);
  vtkBooleanMacro(MergeDuplicatePoints, bool);
  ///@}

  ///@{
  /**
   * Drop tets of zero volume (on by default).  Off keeps them, e.g. to count
   * a mesh's boundary as read.
   */
  vtkSetMacro(DropDegenerateTets, bool);
  vtkGetMacro(DropDegenerateTets, bool);
  vtkBooleanMacro(DropDegenerateTets, bool);
  ///@}

  /**
   * Build the mesh from a dataset.  Returns false, with GetLastError() saying
   * why, when nothing renderable is left (no input, no points, no 3D cells).
   */
  bool Build(vtkDataSet* input);

  /**
   * For a time series on an input that had to be split (or cleaned): take
   * the input's new point data into the prepared grid without rebuilding.
   * Possible where the prepared grid kept the input's points as they were
   * (same ids and coordinates) and the input's cell data has not changed
   * since the Build(); false where a Build() is needed.
   */
  bool UpdatePointData(vtkDataSet* input);

  /**
   * The reason the last Build() failed, empty after a success.
   */
  const std::string& GetLastError() const { return this->LastError; }

  /**
   * The tetrahedral grid the mesh was made from (the input itself when it was
   * already made of tetrahedra only).
   */
  vtkUnstructuredGrid* GetPreparedGrid() const;

  vtkIdType GetNumberOfPoints() const
  {
    return static_cast<vtkIdType>(this->Points.size() / 3);
  }
  vtkIdType GetNumberOfTets() const { return static_cast<vtkIdType>(this->Tets.size()); }

  /** Point coordinates in double precision, x y z per point. */
  const std::vector<double>& GetPoints() const { return this->Points; }
  /** Vertex ids of each tet, positively oriented. */
  const std::vector<std::array<int, 4>>& GetTets() const { return this->Tets; }
  /** Neighbour across the face opposite each vertex, -1 on the boundary. */
  const std::vector<std::array<int, 4>>& GetNeighbors() const { return this->Neighbors; }
  /** Boundary faces, each encoded as tet * 4 + face. */
  const std::vector<int>& GetBoundaryFaces() const { return this->BoundaryFaces; }
  /**
   * Per boundary face (in GetBoundaryFaces() order), 1 where every boundary
   * vertex lies behind the face's plane (within 1e-9 of the mesh's size):
   * the face is on the convex hull.  0 for the others; 0 for all of them on
   * a mesh whose tets fold over each other (then interior vertices may lie
   * outside), and for those left when classifying would cost too much
   * (2e8 point tests; flat sides count once per plane, but a float-stored
   * oblique side is flat only to float rounding and is tested face by face,
   * and rightly kept off the hull).
   */
  const std::vector<unsigned char>& GetHullFaces() const { return this->HullFaces; }
  /** The cell of GetPreparedGrid() each tet comes from. */
  const std::vector<vtkIdType>& GetTetCells() const { return this->TetCells; }
  /** The point each point was merged into (identity unless merging). */
  const std::vector<int>& GetPointMap() const { return this->PointMap; }

  /** The three vertices of face f of tet t, counter-clockwise from outside. */
  std::array<int, 3> GetFaceVertices(vtkIdType t, int f) const;

  /** The local vertex indices of face f, counter-clockwise from outside. */
  static const int FaceVertexIndex[4][3];

  ///@{
  /** What the last Build() found. */
  vtkIdType GetNumberOfInputCells() const { return this->NumberOfInputCells; }
  vtkIdType GetNumberOfSplitCells() const { return this->NumberOfSplitCells; }
  vtkIdType GetNumberOfIgnoredCells() const { return this->NumberOfIgnoredCells; }
  /** Tets skipped as ghosts (vtkGhostType DUPLICATECELL or HIDDENCELL). */
  vtkIdType GetNumberOfGhostTets() const { return this->NumberOfGhostTets; }
  vtkIdType GetNumberOfDegenerateTets() const { return this->NumberOfDegenerateTets; }
  /** Cells dropped as invalid: point ids out of range, wrong id counts, NaN/Inf points. */
  vtkIdType GetNumberOfInvalidTets() const { return this->NumberOfInvalidTets; }
  vtkIdType GetNumberOfInvertedTets() const { return this->NumberOfInvertedTets; }
  vtkIdType GetNumberOfNonManifoldFaces() const { return this->NumberOfNonManifoldFaces; }
  vtkIdType GetNumberOfMergedPoints() const { return this->NumberOfMergedPoints; }
  vtkIdType GetNumberOfBoundaryFaces() const
  {
    return static_cast<vtkIdType>(this->BoundaryFaces.size());
  }
  vtkIdType GetNumberOfHullFaces() const { return this->NumberOfHullFaces; }
  ///@}

  /** Build's stages, for GetStageSeconds(). */
  enum Stages
  {
    PREPARE_GRID = 0, // valid volume cells, split into tets
    READ_POINTS,      // coordinates, duplicate points merged
    GATHER_TETS,      // oriented, degenerate and ghost tets dropped
    ADJACENCY,        // neighbours and boundary faces
    HULL_FACES,       // boundary faces on the convex hull
    NUMBER_OF_STAGES
  };

  /** Wall-clock seconds the last Build() spent in a stage. */
  double GetStageSeconds(int stage) const
  {
    return stage >= 0 && stage < NUMBER_OF_STAGES ? this->StageSeconds[stage] : 0.0;
  }

  /**
   * How many times Build() ran on this object: a time series whose scalars
   * alone change must not rebuild the mesh.
   */
  int GetNumberOfBuilds() const { return this->NumberOfBuilds; }

  /** Bounds of the points used by tets: xmin xmax ymin ymax zmin zmax. */
  const double* GetBounds() const { return this->Bounds; }

  /**
   * The tet that contains point p (within a small relative tolerance), or -1.
   * Tries hint and its neighbours first, so a camera that moves a little
   * costs O(1); otherwise a linear scan.
   */
  vtkIdType FindTet(const double p[3], vtkIdType hint = -1) const;

  /**
   * For a point within `margin` of the mesh's boundary (on either side): a
   * point `moved` inside the mesh, at most 16 margin from p, at least
   * margin from the planes of the boundary faces near p (it moves along
   * the mean of their inward normals), and the tet holding it; -1 (moved =
   * p) for any other point, or where no such point is found.  An eye on the
   * boundary to rounding sees the faces there edge-on and cannot tell in
   * float which side of them a ray leaves it on; the ray caster walks each
   * of its rays from `moved` to the ray's near-plane point instead.
   */
  vtkIdType NudgeOffBoundary(const double p[3], double margin, double moved[3]) const;

protected:
  vtkTetMesh();
  ~vtkTetMesh() override;

  bool Fail(const std::string& message);
  void ReportProgress(double fraction);
  void ForwardProgress(vtkAlgorithm* filter);
  // Build's stages, in order.
  bool PrepareGrid(vtkDataSet* input); // PreparedGrid: valid volume cells, split into tets
  void ReadPoints();                   // Points, and PointMap (duplicates merged)
  void GatherTets();                   // Tets: oriented, degenerate and ghost ones dropped
  void BuildAdjacency();
  void FindHullFaces();

  bool MergeDuplicatePoints = false;
  bool DropDegenerateTets = true;
  std::string LastError;

  vtkSmartPointer<vtkUnstructuredGrid> PreparedGrid;
  std::vector<double> Points;
  std::vector<std::array<int, 4>> Tets;
  std::vector<std::array<int, 4>> Neighbors;
  std::vector<int> BoundaryFaces;
  std::vector<unsigned char> HullFaces;
  std::vector<vtkIdType> TetCells;
  std::vector<int> PointMap;
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };

  vtkIdType NumberOfInputCells = 0;
  vtkIdType NumberOfSplitCells = 0;
  vtkIdType NumberOfIgnoredCells = 0;
  vtkIdType NumberOfGhostTets = 0;
  vtkIdType NumberOfDegenerateTets = 0;
  vtkIdType NumberOfInvalidTets = 0;
  vtkIdType NumberOfInvertedTets = 0;
  vtkIdType NumberOfNonManifoldFaces = 0;
  vtkIdType NumberOfMergedPoints = 0;
  vtkIdType NumberOfHullFaces = 0;
  // For UpdatePointData(): the split input, whether its points are the
  // prepared grid's, and its cell data's time.
  vtkDataSet* SplitInput = nullptr;
  bool SplitKeptPoints = false;
  vtkMTimeType SplitCellDataTime = 0;
  double StageSeconds[NUMBER_OF_STAGES] = {};
  int NumberOfBuilds = 0;

private:
  vtkTetMesh(const vtkTetMesh&) = delete;
  void operator=(const vtkTetMesh&) = delete;
};

#endif
