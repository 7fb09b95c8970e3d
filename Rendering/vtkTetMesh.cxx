#include "vtkTetMesh.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkIdList.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkTetKdTree.h"
#include "vtkTetPointLocator.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <unordered_map>

vtkStandardNewMacro(vtkTetMesh);

// Outward, counter-clockwise faces of a positively oriented tet; face i is
// the one opposite vertex i.
const int vtkTetMesh::FaceVertexIndex[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 },
  { 0, 2, 1 } };

namespace
{
// Open-addressing hash of sorted face triples: expected O(1) per face, no
// per-face allocation (a std::map of faces is several times slower on 2M faces).
class FaceTable
{
public:
  explicit FaceTable(size_t faces)
  {
    size_t capacity = 16;
    while (capacity < 2 * faces)
    {
      capacity <<= 1;
    }
    this->Mask = capacity - 1;
    this->Slots.assign(capacity, Slot{});
  }

  struct Slot
  {
    int Key[3] = { -1, -1, -1 };
    int First = -1;  // half-face tet * 4 + face
    int Second = -1; // its partner
    int Count = 0;
  };

  Slot& Find(const int key[3])
  {
    uint64_t h = static_cast<uint32_t>(key[0]) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<uint32_t>(key[1]) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<uint32_t>(key[2]) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    size_t i = static_cast<size_t>(h ^ (h >> 29)) & this->Mask;
    for (;;)
    {
      Slot& s = this->Slots[i];
      if (s.Count == 0 ||
        (s.Key[0] == key[0] && s.Key[1] == key[1] && s.Key[2] == key[2]))
      {
        return s;
      }
      i = (i + 1) & this->Mask;
    }
  }

  std::vector<Slot> Slots;

private:
  size_t Mask = 0;
};

// The point `id` of a flat x, y, z array.
glm::dvec3 PointOf(const std::vector<double>& points, int id)
{
  return glm::dvec3(points[3 * id], points[3 * id + 1], points[3 * id + 2]);
}

// Point count of a 3D cell type we can split into tets: 0 for cells we
// ignore (lower dimensions, polyhedra), -1 for variable counts.
int VolumeCellSize(int type)
{
  switch (type)
  {
    case VTK_TETRA:
      return 4;
    case VTK_PYRAMID:
      return 5;
    case VTK_WEDGE:
      return 6;
    case VTK_VOXEL:
    case VTK_HEXAHEDRON:
      return 8;
    case VTK_PENTAGONAL_PRISM:
      return 10;
    case VTK_HEXAGONAL_PRISM:
      return 12;
    case VTK_QUADRATIC_TETRA:
      return 10;
    case VTK_QUADRATIC_PYRAMID:
      return 13;
    case VTK_QUADRATIC_WEDGE:
      return 15;
    case VTK_QUADRATIC_HEXAHEDRON:
      return 20;
    case VTK_TRIQUADRATIC_HEXAHEDRON:
      return 27;
    default:
      return 0;
  }
}

void SortThree(int k[3])
{
  if (k[0] > k[1])
  {
    std::swap(k[0], k[1]);
  }
  if (k[1] > k[2])
  {
    std::swap(k[1], k[2]);
  }
  if (k[0] > k[1])
  {
    std::swap(k[0], k[1]);
  }
}
}

//------------------------------------------------------------------------------
vtkTetMesh::vtkTetMesh() = default;
vtkTetMesh::~vtkTetMesh() = default;

//------------------------------------------------------------------------------
void vtkTetMesh::ReportProgress(double fraction)
{
  this->InvokeEvent(vtkCommand::ProgressEvent, &fraction);
}

//------------------------------------------------------------------------------
void vtkTetMesh::ForwardProgress(vtkAlgorithm* filter)
{
  // Splitting is the first half of the work on inputs that need it.
  vtkNew<vtkCallbackCommand> forward;
  forward->SetClientData(this);
  forward->SetCallback([](vtkObject* caller, unsigned long, void* self, void*) {
    static_cast<vtkTetMesh*>(self)->ReportProgress(
      0.5 * static_cast<vtkAlgorithm*>(caller)->GetProgress());
  });
  filter->AddObserver(vtkCommand::ProgressEvent, forward);
}

//------------------------------------------------------------------------------
vtkUnstructuredGrid* vtkTetMesh::GetPreparedGrid() const
{
  return this->PreparedGrid;
}

//------------------------------------------------------------------------------
bool vtkTetMesh::Fail(const std::string& message)
{
  this->LastError = message;
  this->Tets.clear();
  this->Neighbors.clear();
  this->BoundaryFaces.clear();
  this->HullFaces.clear();
  this->NumberOfHullFaces = 0;
  this->TetCells.clear();
  this->Modified();
  return false;
}

//------------------------------------------------------------------------------
std::array<int, 3> vtkTetMesh::GetFaceVertices(vtkIdType t, int f) const
{
  const auto& tet = this->Tets[t];
  return { tet[FaceVertexIndex[f][0]], tet[FaceVertexIndex[f][1]], tet[FaceVertexIndex[f][2]] };
}

//------------------------------------------------------------------------------
bool vtkTetMesh::Build(vtkDataSet* input)
{
  this->LastError.clear();
  this->NumberOfInputCells = this->NumberOfSplitCells = this->NumberOfIgnoredCells = 0;
  this->NumberOfGhostTets = 0;
  this->NumberOfDegenerateTets = this->NumberOfInvalidTets = this->NumberOfInvertedTets = 0;
  this->NumberOfNonManifoldFaces = this->NumberOfMergedPoints = 0;
  this->Points.clear();
  this->PointMap.clear();
  this->PreparedGrid = nullptr;

  if (!input)
  {
    return this->Fail("no input");
  }
  if (input->GetNumberOfPoints() == 0)
  {
    return this->Fail("the input has no points");
  }
  if (input->GetNumberOfCells() == 0)
  {
    return this->Fail("the input has no cells");
  }
  if (input->GetNumberOfPoints() >= std::numeric_limits<int>::max() ||
    input->GetNumberOfCells() >= std::numeric_limits<int>::max() / 8)
  {
    return this->Fail("the input is too large for 32-bit tet indices");
  }
  this->NumberOfInputCells = input->GetNumberOfCells();

  if (!this->PrepareGrid(input))
  {
    return false;
  }
  vtkUnstructuredGrid* grid = this->PreparedGrid;
  if (grid->GetNumberOfPoints() == 0 || grid->GetNumberOfCells() == 0)
  {
    return this->Fail("the input has no 3D cells");
  }
  this->ReadPoints();
  this->ReportProgress(0.5);
  this->GatherTets();
  if (this->Tets.empty())
  {
    return this->Fail("the input has no tetrahedra of non-zero volume");
  }

  this->ReportProgress(0.7);
  this->BuildAdjacency();
  this->ReportProgress(0.9);
  this->FindHullFaces();
  this->ReportProgress(1.0);
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkTetMesh::PrepareGrid(vtkDataSet* input)
{
  // Use a tets-only unstructured grid as it is; split anything else.  Cells
  // of an unstructured grid are checked first (point ids in range, the
  // right count for their type), since VTK's filters trust them blindly.
  vtkUnstructuredGrid* ug = vtkUnstructuredGrid::SafeDownCast(input);
  if (ug)
  {
    const vtkIdType numInputPoints = ug->GetNumberOfPoints();
    std::vector<vtkIdType> keep;
    bool tetsOnly = true;
    vtkNew<vtkIdList> cellIds;
    for (vtkIdType c = 0; c < ug->GetNumberOfCells(); ++c)
    {
      const int type = ug->GetCellType(c);
      const int expected = VolumeCellSize(type);
      if (expected == 0)
      {
        ++this->NumberOfIgnoredCells; // 0D, 1D, 2D or unsupported
        continue;
      }
      ug->GetCellPoints(c, cellIds);
      bool valid = expected < 0 || cellIds->GetNumberOfIds() == expected;
      for (vtkIdType k = 0; k < cellIds->GetNumberOfIds() && valid; ++k)
      {
        valid = cellIds->GetId(k) >= 0 && cellIds->GetId(k) < numInputPoints;
      }
      if (!valid)
      {
        ++this->NumberOfInvalidTets;
        continue;
      }
      if (type != VTK_TETRA)
      {
        ++this->NumberOfSplitCells;
        tetsOnly = false;
      }
      keep.push_back(c);
    }
    if (keep.empty())
    {
      return this->Fail("the input has no valid 3D cells");
    }
    if (tetsOnly && static_cast<vtkIdType>(keep.size()) == ug->GetNumberOfCells())
    {
      this->PreparedGrid = ug;
    }
    else
    {
      // Only the valid volume cells, with the same points and data.
      vtkNew<vtkUnstructuredGrid> clean;
      clean->SetPoints(ug->GetPoints());
      clean->GetPointData()->ShallowCopy(ug->GetPointData());
      clean->GetCellData()->CopyAllocate(ug->GetCellData(), static_cast<vtkIdType>(keep.size()));
      clean->Allocate(static_cast<vtkIdType>(keep.size()));
      for (vtkIdType c : keep)
      {
        ug->GetCellPoints(c, cellIds);
        const vtkIdType id = clean->InsertNextCell(ug->GetCellType(c), cellIds);
        clean->GetCellData()->CopyData(ug->GetCellData(), c, id);
      }
      if (tetsOnly)
      {
        this->PreparedGrid = clean;
      }
      else
      {
        vtkNew<vtkDataSetTriangleFilter> split;
        split->SetInputData(clean);
        split->TetrahedraOnlyOn();
        this->ForwardProgress(split);
        split->Update();
        this->PreparedGrid = split->GetOutput();
      }
    }
  }
  else
  {
    for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
    {
      (VolumeCellSize(input->GetCellType(c)) != 0 ? this->NumberOfSplitCells
                                                  : this->NumberOfIgnoredCells)++;
    }
    vtkNew<vtkDataSetTriangleFilter> split;
    split->SetInputData(input);
    split->TetrahedraOnlyOn();
    this->ForwardProgress(split);
    split->Update();
    this->PreparedGrid = split->GetOutput();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkTetMesh::ReadPoints()
{
  vtkUnstructuredGrid* grid = this->PreparedGrid;
  const vtkIdType numPoints = grid->GetNumberOfPoints();
  this->Points.resize(3 * numPoints);
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    grid->GetPoint(p, &this->Points[3 * p]);
  }

  this->PointMap.resize(numPoints);
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    this->PointMap[p] = static_cast<int>(p);
  }
  if (this->MergeDuplicatePoints)
  {
    // Exact coordinate matches only: merging by tolerance would change the
    // mesh's geometry, which is not ours to decide.
    struct Key
    {
      double X, Y, Z;
      bool operator==(const Key& o) const { return X == o.X && Y == o.Y && Z == o.Z; }
    };
    struct KeyHash
    {
      size_t operator()(const Key& k) const
      {
        const std::hash<double> h;
        return h(k.X) ^ (h(k.Y) * 31) ^ (h(k.Z) * 1000003);
      }
    };
    std::unordered_map<Key, int, KeyHash> seen;
    seen.reserve(numPoints);
    for (vtkIdType p = 0; p < numPoints; ++p)
    {
      const Key k{ this->Points[3 * p], this->Points[3 * p + 1], this->Points[3 * p + 2] };
      auto ins = seen.emplace(k, static_cast<int>(p));
      if (!ins.second)
      {
        this->PointMap[p] = ins.first->second;
        ++this->NumberOfMergedPoints;
      }
    }
  }

}

//------------------------------------------------------------------------------
void vtkTetMesh::GatherTets()
{
  vtkUnstructuredGrid* grid = this->PreparedGrid;
  const vtkIdType numPoints = grid->GetNumberOfPoints();
  // Tets: validate, orient, drop degenerate ones.
  const vtkIdType numCells = grid->GetNumberOfCells();
  this->Tets.clear();
  this->Tets.reserve(numCells);
  this->TetCells.clear();
  this->TetCells.reserve(numCells);
  for (int i = 0; i < 3; ++i)
  {
    this->Bounds[2 * i] = std::numeric_limits<double>::max();
    this->Bounds[2 * i + 1] = -std::numeric_limits<double>::max();
  }
  vtkCellArray* cells = grid->GetCells();
  vtkNew<vtkIdList> ids;
  // Ghost cells (a distributed mesh's copies of its neighbours' cells, or
  // blanked ones) belong to another piece or to none: counting them would
  // integrate them twice where pieces are composited.
  vtkUnsignedCharArray* ghosts = grid->GetCellGhostArray();
  const unsigned char ghostMask =
    vtkDataSetAttributes::DUPLICATECELL | vtkDataSetAttributes::HIDDENCELL;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA)
    {
      ++this->NumberOfIgnoredCells;
      continue;
    }
    if (ghosts && (ghosts->GetValue(c) & ghostMask))
    {
      ++this->NumberOfGhostTets;
      continue;
    }
    cells->GetCellAtId(c, ids);
    if (ids->GetNumberOfIds() != 4)
    {
      ++this->NumberOfInvalidTets;
      continue;
    }
    std::array<int, 4> tet;
    bool valid = true;
    for (int k = 0; k < 4; ++k)
    {
      const vtkIdType id = ids->GetId(k);
      valid = valid && id >= 0 && id < numPoints;
      tet[k] = valid ? this->PointMap[id] : -1;
    }
    glm::dvec3 v[4];
    for (int k = 0; k < 4 && valid; ++k)
    {
      v[k] = glm::dvec3(
        this->Points[3 * tet[k]], this->Points[3 * tet[k] + 1], this->Points[3 * tet[k] + 2]);
      valid = std::isfinite(v[k].x) && std::isfinite(v[k].y) && std::isfinite(v[k].z);
    }
    if (!valid)
    {
      ++this->NumberOfInvalidTets;
      continue;
    }
    const double det = glm::dot(v[1] - v[0], glm::cross(v[2] - v[0], v[3] - v[0]));
    const bool repeated = tet[0] == tet[1] || tet[0] == tet[2] || tet[0] == tet[3] ||
      tet[1] == tet[2] || tet[1] == tet[3] || tet[2] == tet[3];
    if (repeated || det == 0.0 || !std::isfinite(det))
    {
      ++this->NumberOfDegenerateTets;
      if (this->DropDegenerateTets || repeated)
      {
        continue;
      }
    }
    if (det < 0.0)
    {
      std::swap(tet[2], tet[3]);
      ++this->NumberOfInvertedTets;
    }
    for (int k = 0; k < 4; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        this->Bounds[2 * i] = std::min(this->Bounds[2 * i], v[k][i]);
        this->Bounds[2 * i + 1] = std::max(this->Bounds[2 * i + 1], v[k][i]);
      }
    }
    this->Tets.push_back(tet);
    this->TetCells.push_back(c);
  }
}

//------------------------------------------------------------------------------
void vtkTetMesh::BuildAdjacency()
{
  const size_t numTets = this->Tets.size();
  this->Neighbors.assign(numTets, { -1, -1, -1, -1 });
  FaceTable table(4 * numTets);
  for (size_t t = 0; t < numTets; ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      int key[3] = { this->Tets[t][FaceVertexIndex[f][0]], this->Tets[t][FaceVertexIndex[f][1]],
        this->Tets[t][FaceVertexIndex[f][2]] };
      SortThree(key);
      FaceTable::Slot& s = table.Find(key);
      const int halfFace = static_cast<int>(4 * t + f);
      if (s.Count == 0)
      {
        std::copy(key, key + 3, s.Key);
        s.First = halfFace;
      }
      else if (s.Count == 1)
      {
        s.Second = halfFace;
      }
      ++s.Count;
    }
  }
  this->BoundaryFaces.clear();
  for (const FaceTable::Slot& s : table.Slots)
  {
    if (s.Count == 2)
    {
      this->Neighbors[s.First / 4][s.First % 4] = s.Second / 4;
      this->Neighbors[s.Second / 4][s.Second % 4] = s.First / 4;
    }
    else if (s.Count > 2)
    {
      ++this->NumberOfNonManifoldFaces;
    }
  }
  // Boundary faces in tet order, so the list does not depend on the hash.
  for (size_t t = 0; t < numTets; ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      if (this->Neighbors[t][f] < 0)
      {
        this->BoundaryFaces.push_back(static_cast<int>(4 * t + f));
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkTetMesh::FindHullFaces()
{
  const size_t numFaces = this->BoundaryFaces.size();
  this->HullFaces.assign(numFaces, 0);
  this->NumberOfHullFaces = 0;
  auto point = [this](int v) { return PointOf(this->Points, v); };
  // Only boundary vertices are tested below, which holds when the tets do
  // not fold over each other: across every interior face, the neighbour's
  // far vertex lies in front of the face.  A folded mesh gets no hull faces.
  for (size_t t = 0; t < this->Tets.size(); ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      const int n = this->Neighbors[t][f];
      if (n <= static_cast<int>(t))
      {
        continue;
      }
      const std::array<int, 3> fv = this->GetFaceVertices(static_cast<vtkIdType>(t), f);
      const auto& nv = this->Tets[n];
      const int far = nv[0] ^ nv[1] ^ nv[2] ^ nv[3] ^ fv[0] ^ fv[1] ^ fv[2];
      const glm::dvec3 a = point(fv[0]);
      if (!(glm::dot(glm::cross(point(fv[1]) - a, point(fv[2]) - a), point(far) - a) > 0.0))
      {
        return;
      }
    }
  }
  // The hull's vertices are boundary vertices: only those are tested, in a
  // kd-tree whose nodes are skipped whole when their box lies behind the
  // plane.  A face inside the hull stops at the first point in front, which
  // is usually near; one on the hull descends only into boxes its plane
  // cuts.  Faces of one flat side share a plane and its verdict: an oblique
  // side's boxes all cut it, and testing its points once per face would
  // cost the square of their number.
  std::vector<int> ids;
  ids.reserve(3 * numFaces);
  for (int bf : this->BoundaryFaces)
  {
    for (int v : this->GetFaceVertices(bf / 4, bf % 4))
    {
      ids.push_back(v);
    }
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  if (ids.empty())
  {
    return;
  }
  std::vector<glm::dvec3> pts(ids.size());
  for (size_t i = 0; i < ids.size(); ++i)
  {
    pts[i] = point(ids[i]);
  }
  vtkTetKdTree tree;
  tree.Build(std::move(pts));
  const glm::dvec3 centre = tree.GetCentre();
  const double size =
    std::max(2.0 * glm::length(tree.GetHalfSize()), std::numeric_limits<double>::min());
  // A bound on the work, for meshes whose sides defeat both: past it the
  // faces left stay unmarked, which only means rays leaving there look
  // further.
  double budget = 2.0e8;
  // Verdicts by plane (unit normal and offset, relative to the size, in
  // steps of 2^-33: far below the 1e-9 the test allows).
  std::map<std::array<long long, 4>, bool> planes;
  for (size_t i = 0; i < numFaces && budget > 0.0; ++i)
  {
    const std::array<int, 3> f =
      this->GetFaceVertices(this->BoundaryFaces[i] / 4, this->BoundaryFaces[i] % 4);
    const glm::dvec3 a = point(f[0]);
    const glm::dvec3 n = glm::cross(point(f[1]) - a, point(f[2]) - a); // outward
    const double length = glm::length(n);
    if (!(length > 0.0))
    {
      continue;
    }
    const glm::dvec3 unit = n / length;
    const double scale = 8589934592.0; // 2^33
    const std::array<long long, 4> key = { std::llround(unit.x * scale),
      std::llround(unit.y * scale), std::llround(unit.z * scale),
      std::llround(glm::dot(unit, a - centre) / size * scale) };
    auto found = planes.find(key);
    const bool hull =
      found != planes.end() ? found->second : (planes[key] = tree.AllBehind(unit, a, 1e-9 * size, budget));
    if (hull)
    {
      this->HullFaces[i] = 1;
      ++this->NumberOfHullFaces;
    }
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkTetMesh::FindTet(const double p[3], vtkIdType hint) const
{
  return vtkTetPointLocator(*this).FindTet(p, hint);
}

//------------------------------------------------------------------------------
vtkIdType vtkTetMesh::NudgeOffBoundary(const double p[3], double margin, double moved[3]) const
{
  return vtkTetPointLocator(*this).NudgeOffBoundary(p, margin, moved);
}

//------------------------------------------------------------------------------
void vtkTetMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MergeDuplicatePoints: " << this->MergeDuplicatePoints << "\n";
  os << indent << "DropDegenerateTets: " << this->DropDegenerateTets << "\n";
  os << indent << "Points: " << this->GetNumberOfPoints() << "\n";
  os << indent << "Tets: " << this->GetNumberOfTets() << "\n";
  os << indent << "BoundaryFaces: " << this->BoundaryFaces.size() << "\n";
  os << indent << "HullFaces: " << this->NumberOfHullFaces << "\n";
  os << indent << "SplitCells: " << this->NumberOfSplitCells << "\n";
  os << indent << "IgnoredCells: " << this->NumberOfIgnoredCells << "\n";
  os << indent << "GhostTets: " << this->NumberOfGhostTets << "\n";
  os << indent << "DegenerateTets: " << this->NumberOfDegenerateTets << "\n";
  os << indent << "InvalidTets: " << this->NumberOfInvalidTets << "\n";
  os << indent << "InvertedTets: " << this->NumberOfInvertedTets << "\n";
  os << indent << "NonManifoldFaces: " << this->NumberOfNonManifoldFaces << "\n";
}
