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
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkTetKdTree.h"
#include "vtkTetPointLocator.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <unordered_map>

vtkStandardNewMacro(vtkTetMesh);

// Outward, counter-clockwise faces of a positively oriented tet; face i is
// the one opposite vertex i.
const int vtkTetMesh::FaceVertexIndex[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 },
  { 0, 2, 1 } };

namespace
{
// Calls f(offsets, connectivity) with the cell array's own storage (32- or
// 64-bit ids): reading it directly needs no vtkIdList per cell, and is
// thread-safe.
template <typename F>
void VisitCells(vtkCellArray* cells, F&& f)
{
  if (cells->IsStorage64Bit())
  {
    f(cells->GetOffsetsArray64()->GetPointer(0), cells->GetConnectivityArray64()->GetPointer(0));
  }
  else
  {
    f(cells->GetOffsetsArray32()->GetPointer(0), cells->GetConnectivityArray32()->GetPointer(0));
  }
}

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

// Whether every cell of the grid is a tet with four point ids in range.
bool IsValidTetGrid(vtkUnstructuredGrid* ug)
{
  const vtkIdType numCells = ug->GetNumberOfCells();
  const vtkIdType numPoints = ug->GetNumberOfPoints();
  if (ug->GetCellTypesArray()->GetNumberOfValues() < numCells)
  {
    return false;
  }
  const unsigned char* types = ug->GetCellTypesArray()->GetPointer(0);
  std::atomic<bool> valid(true);
  VisitCells(ug->GetCells(), [&](const auto* offsets, const auto* ids) {
    vtkSMPTools::For(0, numCells, [&](vtkIdType begin, vtkIdType end) {
      bool ok = valid.load(std::memory_order_relaxed);
      for (vtkIdType c = begin; c < end && ok; ++c)
      {
        ok = types[c] == VTK_TETRA && offsets[c + 1] - offsets[c] == 4;
        for (auto k = offsets[c]; k < offsets[c] + 4 && ok; ++k)
        {
          ok = ids[k] >= 0 && ids[k] < numPoints;
        }
      }
      if (!ok)
      {
        valid = false;
      }
    });
  });
  return valid;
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
  ++this->NumberOfBuilds;
  std::fill(this->StageSeconds, this->StageSeconds + NUMBER_OF_STAGES, 0.0);
  this->LastError.clear();
  this->NumberOfInputCells = this->NumberOfSplitCells = this->NumberOfIgnoredCells = 0;
  this->NumberOfGhostTets = 0;
  this->NumberOfDegenerateTets = this->NumberOfInvalidTets = this->NumberOfInvertedTets = 0;
  this->NumberOfNonManifoldFaces = this->NumberOfMergedPoints = 0;
  this->Points.clear();
  this->PointMap.clear();
  this->PreparedGrid = nullptr;
  this->SplitInput = nullptr;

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

  double clock = vtkTimerLog::GetUniversalTime();
  auto stageDone = [this, &clock](int stage) {
    const double now = vtkTimerLog::GetUniversalTime();
    this->StageSeconds[stage] = now - clock;
    clock = now;
  };
  if (!this->PrepareGrid(input))
  {
    return false;
  }
  stageDone(PREPARE_GRID);
  vtkUnstructuredGrid* grid = this->PreparedGrid;
  if (grid->GetNumberOfPoints() == 0 || grid->GetNumberOfCells() == 0)
  {
    return this->Fail("the input has no 3D cells");
  }
  this->ReadPoints();
  stageDone(READ_POINTS);
  this->ReportProgress(0.5);
  this->GatherTets();
  stageDone(GATHER_TETS);
  if (this->Tets.empty())
  {
    return this->Fail("the input has no tetrahedra of non-zero volume");
  }

  this->ReportProgress(0.7);
  this->BuildAdjacency();
  stageDone(ADJACENCY);
  this->ReportProgress(0.9);
  this->FindHullFaces();
  stageDone(HULL_FACES);
  this->ReportProgress(1.0);
  if (grid != input)
  {
    this->SplitInput = input;
    this->SplitCellDataTime = input->GetCellData()->GetMTime();
    // The same points in the same order (vtkDataSetTriangleFilter stores
    // them as float).
    this->SplitKeptPoints = grid->GetNumberOfPoints() == input->GetNumberOfPoints();
    const bool asFloat = grid->GetPoints()->GetDataType() == VTK_FLOAT;
    for (vtkIdType p = 0; p < input->GetNumberOfPoints() && this->SplitKeptPoints; ++p)
    {
      double x[3];
      input->GetPoint(p, x);
      for (int i = 0; i < 3; ++i)
      {
        const double stored = asFloat ? static_cast<float>(x[i]) : x[i];
        this->SplitKeptPoints = this->SplitKeptPoints && stored == this->Points[3 * p + i];
      }
    }
  }
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkTetMesh::UpdatePointData(vtkDataSet* input)
{
  if (!input || input != this->SplitInput || !this->SplitKeptPoints || !this->PreparedGrid ||
    input->GetCellData()->GetMTime() != this->SplitCellDataTime ||
    input->GetNumberOfPoints() != this->PreparedGrid->GetNumberOfPoints())
  {
    return false;
  }
  this->PreparedGrid->GetPointData()->ShallowCopy(input->GetPointData());
  return true;
}

//------------------------------------------------------------------------------
bool vtkTetMesh::PrepareGrid(vtkDataSet* input)
{
  // Use a tets-only unstructured grid as it is; split anything else.  Cells
  // of an unstructured grid are checked first (point ids in range, the
  // right count for their type), since VTK's filters trust them blindly.
  vtkUnstructuredGrid* ug = vtkUnstructuredGrid::SafeDownCast(input);
  if (ug && ug->GetCells() && ug->GetCellTypesArray() && IsValidTetGrid(ug))
  {
    this->PreparedGrid = ug; // the common case, checked in parallel without copies
    return true;
  }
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
  vtkDataArray* coords = grid->GetPoints()->GetData();
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType p = begin; p < end; ++p)
    {
      coords->GetTuple(p, &this->Points[3 * p]);
    }
  });
  this->PointMap.resize(numPoints);
  std::iota(this->PointMap.begin(), this->PointMap.end(), 0);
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
  const vtkIdType numCells = grid->GetNumberOfCells();
  const unsigned char* types = grid->GetCellTypesArray()->GetPointer(0);
  // Ghost cells (a distributed mesh's copies of its neighbours' cells, or
  // blanked ones) belong to another piece or to none: counting them would
  // integrate them twice where pieces are composited.
  vtkUnsignedCharArray* ghostArray = grid->GetCellGhostArray();
  const unsigned char* ghosts = ghostArray ? ghostArray->GetPointer(0) : nullptr;
  const unsigned char ghostMask =
    vtkDataSetAttributes::DUPLICATECELL | vtkDataSetAttributes::HIDDENCELL;

  // Each cell's oriented tet, in its own slot (in parallel), or a first id
  // of -1 where it is dropped; the slots left empty are closed up after.
  struct Tally
  {
    vtkIdType Ignored = 0, Ghost = 0, Invalid = 0, Degenerate = 0, Inverted = 0, Dropped = 0;
    glm::dvec3 Lo = glm::dvec3(std::numeric_limits<double>::max());
    glm::dvec3 Hi = glm::dvec3(-std::numeric_limits<double>::max());
  };
  vtkSMPThreadLocal<Tally> tallies;
  this->Tets.resize(numCells);
  const bool dropDegenerate = this->DropDegenerateTets;
  VisitCells(grid->GetCells(), [&](const auto* offsets, const auto* ids) {
    vtkSMPTools::For(0, numCells, [&](vtkIdType begin, vtkIdType end) {
      Tally& tally = tallies.Local();
      for (vtkIdType c = begin; c < end; ++c)
      {
        std::array<int, 4>& tet = this->Tets[c];
        tet[0] = -1;
        ++tally.Dropped;
        if (types[c] != VTK_TETRA)
        {
          ++tally.Ignored;
          continue;
        }
        if (ghosts && (ghosts[c] & ghostMask))
        {
          ++tally.Ghost;
          continue;
        }
        if (offsets[c + 1] - offsets[c] != 4)
        {
          ++tally.Invalid;
          continue;
        }
        std::array<int, 4> v4;
        bool valid = true;
        for (int k = 0; k < 4 && valid; ++k)
        {
          const auto id = ids[offsets[c] + k];
          valid = id >= 0 && id < numPoints;
          v4[k] = valid ? this->PointMap[id] : -1;
        }
        glm::dvec3 v[4];
        for (int k = 0; k < 4 && valid; ++k)
        {
          v[k] = PointOf(this->Points, v4[k]);
          valid = std::isfinite(v[k].x) && std::isfinite(v[k].y) && std::isfinite(v[k].z);
        }
        if (!valid)
        {
          ++tally.Invalid;
          continue;
        }
        const double det = glm::dot(v[1] - v[0], glm::cross(v[2] - v[0], v[3] - v[0]));
        const bool repeated = v4[0] == v4[1] || v4[0] == v4[2] || v4[0] == v4[3] ||
          v4[1] == v4[2] || v4[1] == v4[3] || v4[2] == v4[3];
        if (repeated || det == 0.0 || !std::isfinite(det))
        {
          ++tally.Degenerate;
          if (dropDegenerate || repeated)
          {
            continue;
          }
        }
        if (det < 0.0)
        {
          std::swap(v4[2], v4[3]);
          ++tally.Inverted;
        }
        for (int k = 0; k < 4; ++k)
        {
          tally.Lo = glm::min(tally.Lo, v[k]);
          tally.Hi = glm::max(tally.Hi, v[k]);
        }
        tet = v4;
        --tally.Dropped;
      }
    });
  });
  glm::dvec3 lo(std::numeric_limits<double>::max());
  glm::dvec3 hi(-std::numeric_limits<double>::max());
  vtkIdType dropped = 0;
  for (const Tally& tally : tallies)
  {
    this->NumberOfIgnoredCells += tally.Ignored;
    this->NumberOfGhostTets += tally.Ghost;
    this->NumberOfInvalidTets += tally.Invalid;
    this->NumberOfDegenerateTets += tally.Degenerate;
    this->NumberOfInvertedTets += tally.Inverted;
    dropped += tally.Dropped;
    lo = glm::min(lo, tally.Lo);
    hi = glm::max(hi, tally.Hi);
  }
  for (int i = 0; i < 3; ++i)
  {
    this->Bounds[2 * i] = lo[i];
    this->Bounds[2 * i + 1] = hi[i];
  }
  this->TetCells.resize(static_cast<size_t>(numCells - dropped));
  if (dropped == 0)
  {
    std::iota(this->TetCells.begin(), this->TetCells.end(), vtkIdType(0));
    return;
  }
  size_t kept = 0;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    if (this->Tets[c][0] >= 0)
    {
      this->Tets[kept] = this->Tets[c];
      this->TetCells[kept++] = c;
    }
  }
  this->Tets.resize(kept);
  this->Tets.shrink_to_fit();
}

//------------------------------------------------------------------------------
void vtkTetMesh::BuildAdjacency()
{
  // Each half-face (tet * 4 + face) goes into the bucket of its smallest
  // vertex; within a bucket, half-faces with the same other two vertices
  // are one face.  Buckets are small (a vertex's tets), independent of each
  // other and sorted in parallel: O(n) memory of 4 ints per tet, no hashing.
  const int numTets = static_cast<int>(this->Tets.size());
  const int numPoints = static_cast<int>(this->GetNumberOfPoints());
  this->Neighbors.assign(numTets, { -1, -1, -1, -1 });
  // A tet's three faces without its smallest vertex start at it; the one
  // opposite it at its second smallest.
  auto lowestTwo = [](const std::array<int, 4>& v, int& first, int& second) {
    first = 0;
    for (int k = 1; k < 4; ++k)
    {
      first = v[k] < v[first] ? k : first;
    }
    second = first == 0 ? 1 : 0;
    for (int k = 0; k < 4; ++k)
    {
      second = k != first && v[k] < v[second] ? k : second;
    }
  };
  std::vector<int> start(static_cast<size_t>(numPoints) + 1, 0);
  for (const std::array<int, 4>& v : this->Tets)
  {
    int first, second;
    lowestTwo(v, first, second);
    start[v[first] + 1] += 3;
    start[v[second] + 1] += 1;
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int> halfFaces(static_cast<size_t>(4) * numTets);
  {
    std::vector<int> next(start.begin(), start.end() - 1);
    for (int t = 0; t < numTets; ++t)
    {
      const std::array<int, 4>& v = this->Tets[t];
      int first, second;
      lowestTwo(v, first, second);
      for (int f = 0; f < 4; ++f)
      {
        halfFaces[next[v[f == first ? second : first]]++] = 4 * t + f;
      }
    }
  }
  struct Entry
  {
    int B, C, HalfFace;
    bool operator<(const Entry& o) const
    {
      return B != o.B ? B < o.B : (C != o.C ? C < o.C : HalfFace < o.HalfFace);
    }
  };
  vtkSMPThreadLocal<std::vector<Entry>> scratch;
  vtkSMPThreadLocal<vtkIdType> nonManifold(0);
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    std::vector<Entry>& entries = scratch.Local();
    vtkIdType& count = nonManifold.Local();
    for (vtkIdType m = begin; m < end; ++m)
    {
      entries.clear();
      for (int i = start[m]; i < start[m + 1]; ++i)
      {
        const int h = halfFaces[i];
        const std::array<int, 4>& v = this->Tets[h / 4];
        int key[3] = { v[FaceVertexIndex[h % 4][0]], v[FaceVertexIndex[h % 4][1]],
          v[FaceVertexIndex[h % 4][2]] };
        SortThree(key);
        entries.push_back({ key[1], key[2], h });
      }
      std::sort(entries.begin(), entries.end());
      for (size_t i = 0; i < entries.size();)
      {
        size_t j = i + 1;
        while (j < entries.size() && entries[j].B == entries[i].B && entries[j].C == entries[i].C)
        {
          ++j;
        }
        if (j - i == 2)
        {
          const int h0 = entries[i].HalfFace;
          const int h1 = entries[i + 1].HalfFace;
          this->Neighbors[h0 / 4][h0 % 4] = h1 / 4;
          this->Neighbors[h1 / 4][h1 % 4] = h0 / 4;
        }
        else if (j - i > 2)
        {
          ++count; // non-manifold: each tet keeps it as a boundary face
        }
        i = j;
      }
    }
  });
  for (vtkIdType count : nonManifold)
  {
    this->NumberOfNonManifoldFaces += count;
  }
  // Boundary faces in tet order, so the list does not depend on the buckets.
  this->BoundaryFaces.clear();
  for (int t = 0; t < numTets; ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      if (this->Neighbors[t][f] < 0)
      {
        this->BoundaryFaces.push_back(4 * t + f);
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
  std::atomic<bool> folded(false);
  vtkSMPTools::For(0, this->GetNumberOfTets(), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType t = begin; t < end && !folded.load(std::memory_order_relaxed); ++t)
    {
      for (int f = 0; f < 4; ++f)
      {
        const int n = this->Neighbors[t][f];
        if (n <= static_cast<int>(t))
        {
          continue;
        }
        const std::array<int, 3> fv = this->GetFaceVertices(t, f);
        const auto& nv = this->Tets[n];
        const int far = nv[0] ^ nv[1] ^ nv[2] ^ nv[3] ^ fv[0] ^ fv[1] ^ fv[2];
        const glm::dvec3 a = point(fv[0]);
        if (!(glm::dot(glm::cross(point(fv[1]) - a, point(fv[2]) - a), point(far) - a) > 0.0))
        {
          folded = true;
        }
      }
    }
  });
  if (folded)
  {
    return;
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
