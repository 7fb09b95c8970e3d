#include "vtkMPVONCVisibilitySort.h"

#include "vtkCamera.h"
#include "vtkDataSet.h"
#include "vtkGarbageCollector.h"
#include "vtkIdTypeArray.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkTetGLM.h"
#include "vtkTetMesh.h"
#include "vtkUnstructuredGrid.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>

vtkStandardNewMacro(vtkMPVONCVisibilitySort);

namespace
{
// Index of the lowest set bit of a 4-bit face mask (entry 0 unused).
const int LowestBit[16] = { 0, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0 };

enum : uint8_t
{
  Unvisited = 0,
  OnStack = 1,
  Done = 2
};

// The camera as seen from the model frame.
struct View
{
  // Homogeneous eye in the model frame: the eye point (w > 0) in
  // perspective, the point at infinity towards the viewer (w = 0) in
  // parallel projection.  A face plane P (outward normal, offset) has the
  // eye on its outer side exactly when dot(P, Eye) > 0, for both.
  glm::dvec4 Eye = glm::dvec4(0.0);
  glm::dmat4 Model = glm::dmat4(1.0);
  glm::dvec3 WorldEye = glm::dvec3(0.0);
  glm::dvec3 Dop = glm::dvec3(0.0, 0.0, -1.0);
  bool Parallel = false;
};

// False when the model transform cannot be inverted.
bool MakeView(vtkCamera* camera, vtkMatrix4x4* model, View& view)
{
  view.Model = vtkTetToGLM(model);
  const double det = glm::determinant(view.Model);
  const bool invertible = det != 0.0 && std::isfinite(det);
  if (!invertible)
  {
    view.Model = glm::dmat4(1.0);
  }
  double p[3], dop[3];
  camera->GetPosition(p);
  camera->GetDirectionOfProjection(dop);
  view.WorldEye = glm::dvec3(p[0], p[1], p[2]);
  view.Dop = glm::dvec3(dop[0], dop[1], dop[2]);
  view.Parallel = camera->GetParallelProjection() != 0;
  const glm::dvec4 worldEye =
    view.Parallel ? glm::dvec4(-view.Dop, 0.0) : glm::dvec4(view.WorldEye, 1.0);
  view.Eye = glm::inverse(view.Model) * worldEye;
  if (view.Eye.w < 0.0)
  {
    view.Eye = -view.Eye; // keep "outer side" meaning dot > 0
  }
  return invertible;
}

// Iterative DFS along "is behind" edges, emitting in post-order: every tet
// comes after all the tets behind it.  An edge to a tet on the stack closes
// a cycle and is skipped.
struct DepthFirstSearch
{
  const std::array<int, 4>* Neighbors;
  uint8_t* Pred; // per tet: faces whose neighbour is behind; consumed
  uint8_t* Mark;
  int* Stack;
  int* Order;
  int Count;
  vtkIdType Cycles;

  void Visit(int root)
  {
    if (this->Mark[root] != Unvisited)
    {
      return;
    }
    int sp = 0;
    this->Stack[sp++] = root;
    this->Mark[root] = OnStack;
    while (sp > 0)
    {
      const int t = this->Stack[sp - 1];
      unsigned m = this->Pred[t];
      bool descended = false;
      while (m)
      {
        const int f = LowestBit[m];
        m &= m - 1;
        const int u = this->Neighbors[t][f];
        const uint8_t k = this->Mark[u];
        if (k == Unvisited)
        {
          this->Pred[t] = static_cast<uint8_t>(m); // resume here
          this->Mark[u] = OnStack;
          this->Stack[sp++] = u;
          descended = true;
          break;
        }
        if (k == OnStack)
        {
          ++this->Cycles;
        }
      }
      if (!descended)
      {
        --sp;
        this->Mark[t] = Done;
        this->Order[this->Count++] = t;
      }
    }
  }
};
}

//------------------------------------------------------------------------------
struct vtkMPVONCVisibilitySort::vtkInternals
{
  // Interior face between tets t < u: A = 4 t + f, B = 4 u + g, Plane is the
  // face plane with its normal pointing out of t.
  struct InteriorFace
  {
    glm::dvec4 Plane;
    int A;
    int B;
  };
  struct BoundaryFace
  {
    glm::dvec4 Plane; // normal pointing out of the mesh
    glm::dvec3 Centroid;
    int Tet;
  };

  // What the tables were built from.
  vtkTetMesh* Mesh = nullptr;
  vtkMTimeType MeshMTime = 0;
  vtkDataSet* BuiltInput = nullptr;
  vtkMTimeType BuiltInputMTime = 0;
  bool BuildFailed = false;
  bool Tables = false;
  int IdSpace = vtkMPVONCVisibilitySort::INPUT_CELL_IDS;

  int NumberOfTets = 0;
  std::vector<InteriorFace> Faces;
  std::vector<BoundaryFace> Boundary;
  std::vector<vtkIdType> Extras;      // output ids that are not tets (dropped cells)
  std::vector<int> CellToTet;         // output id -> tet, -1 for extras
  const vtkIdType* TetToId = nullptr; // tet -> output id; nullptr: identity

  // Per-frame scratch, sized once per mesh.
  std::vector<uint8_t> Pred;
  std::vector<uint8_t> Mark;
  std::vector<int> Stack;
  std::vector<int> Order;
  std::vector<int> Position;
  std::vector<std::pair<double, int>> Roots;

  // The view the last order was computed for.
  bool HaveOrder = false;
  int OrderDirection = vtkVisibilitySort::BACK_TO_FRONT;
  glm::dvec4 Eye = glm::dvec4(0.0);
  double CameraPosition[3] = { 0, 0, 0 };
  double CameraFocalPoint[3] = { 0, 0, 0 };
  double CameraDop[3] = { 0, 0, 0 };
  int CameraParallel = 0;
  double Matrix[16] = { 0 };

  // Traversal.
  bool Ready = false;
  vtkIdType Cursor = 0;

  vtkIdType CountViolations(const glm::dvec4& eye, const int* position) const
  {
    vtkIdType violations = 0;
    for (const InteriorFace& face : this->Faces)
    {
      const double s = glm::dot(face.Plane, eye);
      const int pa = position[face.A >> 2];
      const int pb = position[face.B >> 2];
      // s > 0: the eye is on u's side, so t must come first back to front.
      violations += (s > 0.0 && pa > pb) || (s < 0.0 && pb > pa);
    }
    return violations;
  }

  void Reverse()
  {
    std::reverse(this->Order.begin(), this->Order.end());
    this->OrderDirection = this->OrderDirection == vtkVisibilitySort::BACK_TO_FRONT
      ? vtkVisibilitySort::FRONT_TO_BACK
      : vtkVisibilitySort::BACK_TO_FRONT;
  }
};

//------------------------------------------------------------------------------
vtkMPVONCVisibilitySort::vtkMPVONCVisibilitySort()
  : Internals(std::make_unique<vtkInternals>())
{
  this->Batch = vtkSmartPointer<vtkIdTypeArray>::New();
}

vtkMPVONCVisibilitySort::~vtkMPVONCVisibilitySort() = default;

//------------------------------------------------------------------------------
void vtkMPVONCVisibilitySort::ReportReferences(vtkGarbageCollector* collector)
{
  this->Superclass::ReportReferences(collector);
  vtkGarbageCollectorReport(collector, this->OwnMesh, "OwnMesh");
  vtkGarbageCollectorReport(collector, this->SharedMesh, "SharedMesh");
}

//------------------------------------------------------------------------------
void vtkMPVONCVisibilitySort::SetTetMesh(vtkTetMesh* mesh)
{
  if (this->SharedMesh != mesh)
  {
    this->SharedMesh = mesh;
    this->Internals->Tables = false;
    this->Internals->HaveOrder = false;
    this->Modified();
  }
}

vtkTetMesh* vtkMPVONCVisibilitySort::GetTetMesh()
{
  return this->SharedMesh ? this->SharedMesh.Get() : this->OwnMesh.Get();
}

//------------------------------------------------------------------------------
int vtkMPVONCVisibilitySort::GetCellIdSpace()
{
  if (this->SharedMesh)
  {
    return TET_IDS;
  }
  return this->Internals->Tables ? this->Internals->IdSpace : INPUT_CELL_IDS;
}

const char* vtkMPVONCVisibilitySort::GetCellIdSpaceAsString()
{
  switch (this->GetCellIdSpace())
  {
    case TET_IDS:
      return "TetIds";
    case PREPARED_GRID_CELL_IDS:
      return "PreparedGridCellIds";
    default:
      return "InputCellIds";
  }
}

//------------------------------------------------------------------------------
const std::vector<int>& vtkMPVONCVisibilitySort::GetOrder() const
{
  return this->Internals->Order;
}

//------------------------------------------------------------------------------
bool vtkMPVONCVisibilitySort::UpdateMesh()
{
  vtkInternals& in = *this->Internals;
  const auto start = std::chrono::steady_clock::now();
  vtkTetMesh* mesh = this->SharedMesh;
  if (!mesh)
  {
    if (!this->Input)
    {
      vtkErrorMacro("No input to sort.");
      return false;
    }
    const vtkMTimeType inputTime = this->Input->GetMTime();
    if (!this->OwnMesh || this->Input != in.BuiltInput || inputTime != in.BuiltInputMTime)
    {
      if (!this->OwnMesh)
      {
        this->OwnMesh = vtkSmartPointer<vtkTetMesh>::New();
      }
      in.Tables = false;
      in.HaveOrder = false;
      in.BuiltInput = this->Input;
      in.BuiltInputMTime = inputTime;
      in.BuildFailed = !this->OwnMesh->Build(this->Input);
      if (in.BuildFailed)
      {
        vtkErrorMacro("Cannot sort the input: " << this->OwnMesh->GetLastError());
        this->LastBuildSeconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      }
    }
    if (in.BuildFailed)
    {
      return false;
    }
    mesh = this->OwnMesh;
  }
  if (mesh->GetNumberOfTets() == 0)
  {
    vtkErrorMacro("The shared vtkTetMesh has no tets (not built?).");
    in.Tables = false;
    return false;
  }
  if (!in.Tables || mesh != in.Mesh || mesh->GetMTime() != in.MeshMTime)
  {
    in.Mesh = mesh;
    in.MeshMTime = mesh->GetMTime();
    this->BuildTables();
    this->LastBuildSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkMPVONCVisibilitySort::BuildTables()
{
  vtkInternals& in = *this->Internals;
  vtkTetMesh* mesh = in.Mesh;
  const int n = static_cast<int>(mesh->GetNumberOfTets());
  const auto& tets = mesh->GetTets();
  const auto& neighbors = mesh->GetNeighbors();
  const double* points = mesh->GetPoints().data();
  const auto point = [points](int p)
  { return glm::dvec3(points[3 * p], points[3 * p + 1], points[3 * p + 2]); };
  // Plane of face f of tet t, normal pointing out of t.  The winding gives
  // the side; the opposite vertex only guards against a mis-wound face.
  const auto facePlane = [&](int t, int f, glm::dvec3& centroid)
  {
    const glm::dvec3 a = point(tets[t][vtkTetMesh::FaceVertexIndex[f][0]]);
    const glm::dvec3 b = point(tets[t][vtkTetMesh::FaceVertexIndex[f][1]]);
    const glm::dvec3 c = point(tets[t][vtkTetMesh::FaceVertexIndex[f][2]]);
    centroid = (a + b + c) / 3.0;
    glm::dvec3 normal = glm::cross(b - a, c - a);
    if (glm::dot(normal, point(tets[t][f]) - centroid) > 0.0)
    {
      normal = -normal;
    }
    return glm::dvec4(normal, -glm::dot(normal, centroid));
  };

  in.NumberOfTets = n;
  in.Faces.clear();
  in.Faces.reserve(2 * static_cast<size_t>(n) + 4);
  for (int t = 0; t < n; ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      const int u = neighbors[t][f];
      if (u <= t)
      {
        continue; // boundary, or the pair is done from u
      }
      // u's face back to t is the one opposite u's vertex not on face f.
      int g = -1;
      for (int k = 0; k < 4 && g < 0; ++k)
      {
        const int v = tets[u][k];
        bool onFace = false;
        for (int j = 0; j < 4; ++j)
        {
          onFace = onFace || (j != f && tets[t][j] == v);
        }
        g = onFace ? -1 : k;
      }
      if (g < 0 || neighbors[u][g] != t)
      {
        continue; // inconsistent adjacency: no constraint rather than a wrong one
      }
      glm::dvec3 centroid;
      in.Faces.push_back({ facePlane(t, f, centroid), 4 * t + f, 4 * u + g });
    }
  }
  in.Boundary.clear();
  in.Boundary.reserve(mesh->GetBoundaryFaces().size());
  for (const int half : mesh->GetBoundaryFaces())
  {
    vtkInternals::BoundaryFace face;
    face.Tet = half >> 2;
    face.Plane = facePlane(face.Tet, half & 3, face.Centroid);
    in.Boundary.push_back(face);
  }

  // Output ids: tets of a shared mesh, otherwise cells of the prepared grid
  // (the input itself for tets-only grids) including the dropped ones.
  in.Extras.clear();
  if (this->SharedMesh)
  {
    in.IdSpace = TET_IDS;
    in.TetToId = nullptr;
    in.CellToTet.resize(n);
    for (int t = 0; t < n; ++t)
    {
      in.CellToTet[t] = t;
    }
  }
  else
  {
    vtkUnstructuredGrid* grid = mesh->GetPreparedGrid();
    in.IdSpace = grid == this->Input ? INPUT_CELL_IDS : PREPARED_GRID_CELL_IDS;
    const auto& tetCells = mesh->GetTetCells();
    in.TetToId = tetCells.data();
    const vtkIdType numCells = grid ? grid->GetNumberOfCells() : 0;
    in.CellToTet.assign(numCells, -1);
    for (int t = 0; t < n; ++t)
    {
      in.CellToTet[tetCells[t]] = t;
    }
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      if (in.CellToTet[c] < 0)
      {
        in.Extras.push_back(c);
      }
    }
  }

  in.Pred.assign(n, 0);
  in.Mark.assign(n, Unvisited);
  in.Stack.assign(n, 0);
  in.Order.assign(n, 0);
  in.Position.assign(n, 0);
  in.Roots.clear();
  in.Roots.reserve(in.Boundary.size());
  in.Tables = true;
  in.HaveOrder = false;
  in.Ready = false;
  ++this->NumberOfMeshBuilds;
}

//------------------------------------------------------------------------------
bool vtkMPVONCVisibilitySort::NeedsSort()
{
  const vtkInternals& in = *this->Internals;
  if (!in.HaveOrder)
  {
    return true;
  }
  double p[3], fp[3], dop[3];
  this->Camera->GetPosition(p);
  this->Camera->GetFocalPoint(fp);
  this->Camera->GetDirectionOfProjection(dop);
  for (int i = 0; i < 3; ++i)
  {
    if (p[i] != in.CameraPosition[i] || fp[i] != in.CameraFocalPoint[i] ||
      dop[i] != in.CameraDop[i])
    {
      return true;
    }
  }
  if (this->Camera->GetParallelProjection() != in.CameraParallel)
  {
    return true;
  }
  for (int i = 0; i < 16; ++i)
  {
    if (this->ModelTransform->GetElement(i / 4, i % 4) != in.Matrix[i])
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkMPVONCVisibilitySort::Sort()
{
  vtkInternals& in = *this->Internals;
  const auto start = std::chrono::steady_clock::now();

  View view;
  if (!MakeView(this->Camera, this->ModelTransform, view))
  {
    vtkWarningMacro("The model transform is singular; sorting without it.");
  }
  in.Eye = view.Eye;
  this->Camera->GetPosition(in.CameraPosition);
  this->Camera->GetFocalPoint(in.CameraFocalPoint);
  this->Camera->GetDirectionOfProjection(in.CameraDop);
  in.CameraParallel = this->Camera->GetParallelProjection();
  for (int i = 0; i < 16; ++i)
  {
    in.Matrix[i] = this->ModelTransform->GetElement(i / 4, i % 4);
  }

  // MPVO relation: for each interior face, the tet the eye is not facing is
  // behind the other one.  Branch-free, one pass over the faces.
  uint8_t* pred = in.Pred.data();
  std::fill(in.Pred.begin(), in.Pred.end(), uint8_t(0));
  const glm::dvec4 eye = view.Eye;
  for (const vtkInternals::InteriorFace& face : in.Faces)
  {
    const double s = glm::dot(face.Plane, eye);
    pred[face.B >> 2] |= static_cast<uint8_t>((s > 0.0) << (face.B & 3));
    pred[face.A >> 2] |= static_cast<uint8_t>((s < 0.0) << (face.A & 3));
  }

  // MPVONC roots: tets the viewer looks into through a boundary face,
  // farthest face first, so what lies behind them is emitted first.
  in.Roots.clear();
  for (size_t i = 0; i < in.Boundary.size(); ++i)
  {
    const vtkInternals::BoundaryFace& face = in.Boundary[i];
    if (glm::dot(face.Plane, eye) > 0.0)
    {
      glm::dvec4 w = view.Model * glm::dvec4(face.Centroid, 1.0);
      if (w.w != 0.0 && w.w != 1.0)
      {
        w /= w.w;
      }
      const glm::dvec3 c(w);
      const double depth = view.Parallel ? glm::dot(c - view.WorldEye, view.Dop)
                                         : glm::dot(c - view.WorldEye, c - view.WorldEye);
      in.Roots.emplace_back(depth, static_cast<int>(i));
    }
  }
  std::sort(in.Roots.begin(), in.Roots.end(),
    [](const std::pair<double, int>& a, const std::pair<double, int>& b)
    { return a.first > b.first || (a.first == b.first && a.second < b.second); });
  this->NumberOfRoots = static_cast<vtkIdType>(in.Roots.size());

  std::fill(in.Mark.begin(), in.Mark.end(), uint8_t(Unvisited));
  DepthFirstSearch dfs{ in.Mesh->GetNeighbors().data(), pred, in.Mark.data(), in.Stack.data(),
    in.Order.data(), 0, 0 };
  for (const auto& root : in.Roots)
  {
    dfs.Visit(in.Boundary[root.second].Tet);
  }
  // Whatever no front-facing boundary tet reaches: the tet holding the eye,
  // tets behind edge-on faces only, leftovers of cycles.
  for (int t = 0; t < in.NumberOfTets; ++t)
  {
    dfs.Visit(t);
  }
  this->NumberOfCyclesBroken = dfs.Cycles;
  in.OrderDirection = BACK_TO_FRONT;
  if (this->Direction == FRONT_TO_BACK)
  {
    in.Reverse();
  }
  in.HaveOrder = true;
  ++this->NumberOfSorts;
  this->LastSortTime.Modified(); // the base class stamp, as other sorts keep it
  this->LastSortSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

//------------------------------------------------------------------------------
void vtkMPVONCVisibilitySort::InitTraversal()
{
  vtkInternals& in = *this->Internals;
  in.Ready = false;
  in.Cursor = 0;
  if (!this->Camera)
  {
    vtkErrorMacro("No camera to sort for.");
    return;
  }
  if (!this->UpdateMesh())
  {
    return;
  }
  if (this->NeedsSort())
  {
    this->Sort();
  }
  else if ((this->Direction == FRONT_TO_BACK) != (in.OrderDirection == FRONT_TO_BACK))
  {
    in.Reverse();
  }
  in.Ready = true;
}

//------------------------------------------------------------------------------
vtkIdTypeArray* vtkMPVONCVisibilitySort::GetNextCells()
{
  vtkInternals& in = *this->Internals;
  if (!in.Ready)
  {
    return nullptr;
  }
  const vtkIdType numExtras = static_cast<vtkIdType>(in.Extras.size());
  const vtkIdType numTets = static_cast<vtkIdType>(in.Order.size());
  const vtkIdType total = numExtras + numTets;
  if (in.Cursor >= total)
  {
    return nullptr;
  }
  const vtkIdType count =
    std::min<vtkIdType>(std::max(this->MaxCellsReturned, 1), total - in.Cursor);
  this->Batch->SetNumberOfTuples(count); // only grows the allocation
  vtkIdType* out = this->Batch->GetPointer(0);
  const vtkIdType* toId = in.TetToId;
  const int* order = in.Order.data();
  // Back to front the dropped cells come first; front to back, last and
  // reversed, so the two directions are exact reverses.
  const bool backToFront = in.OrderDirection == BACK_TO_FRONT;
  for (vtkIdType k = 0; k < count; ++k)
  {
    const vtkIdType i = in.Cursor + k;
    if (backToFront)
    {
      out[k] =
        i < numExtras ? in.Extras[i] : (toId ? toId[order[i - numExtras]] : order[i - numExtras]);
    }
    else
    {
      out[k] =
        i < numTets ? (toId ? toId[order[i]] : order[i]) : in.Extras[numExtras - 1 - (i - numTets)];
    }
  }
  in.Cursor += count;
  this->Batch->Modified();
  return this->Batch;
}

//------------------------------------------------------------------------------
vtkIdType vtkMPVONCVisibilitySort::CountOrderViolations()
{
  vtkInternals& in = *this->Internals;
  if (!in.Tables || !in.HaveOrder)
  {
    return -1;
  }
  const int n = in.NumberOfTets;
  int* position = in.Position.data();
  const bool backToFront = in.OrderDirection == BACK_TO_FRONT;
  for (int i = 0; i < n; ++i)
  {
    position[in.Order[i]] = backToFront ? i : n - 1 - i;
  }
  return in.CountViolations(in.Eye, position);
}

//------------------------------------------------------------------------------
vtkIdType vtkMPVONCVisibilitySort::CountOrderViolations(vtkVisibilitySort* other)
{
  if (!other)
  {
    return -1;
  }
  if (other == this)
  {
    this->InitTraversal();
    return this->CountOrderViolations();
  }
  if (!this->SharedMesh && !this->Input && other->GetInput())
  {
    this->SetInput(other->GetInput());
  }
  if (!other->GetCamera())
  {
    vtkErrorMacro("The other sort has no camera.");
    return -1;
  }
  if (!this->UpdateMesh())
  {
    return -1;
  }
  vtkInternals& in = *this->Internals;
  View view;
  MakeView(other->GetCamera(), other->GetModelTransform(), view);

  const int n = in.NumberOfTets;
  int* position = in.Position.data();
  std::fill(in.Position.begin(), in.Position.end(), -1);
  const vtkIdType numIds = static_cast<vtkIdType>(in.CellToTet.size());
  int next = 0;
  bool valid = true;
  other->InitTraversal();
  for (vtkIdTypeArray* ids = other->GetNextCells(); ids; ids = other->GetNextCells())
  {
    const vtkIdType count = ids->GetNumberOfTuples();
    for (vtkIdType k = 0; k < count && valid; ++k)
    {
      const vtkIdType id = ids->GetValue(k);
      const int t = id >= 0 && id < numIds ? in.CellToTet[id] : -2;
      if (t == -1)
      {
        continue; // a dropped zero-volume cell: unconstrained
      }
      if (t < 0 || position[t] >= 0)
      {
        vtkErrorMacro("The other sort returned " << (t < 0 ? "an invalid" : "a repeated") << " id "
                                                 << id << ".");
        valid = false;
        break;
      }
      position[t] = next++;
    }
  }
  if (!valid)
  {
    return -1;
  }
  if (next != n)
  {
    vtkErrorMacro("The other sort returned " << next << " of " << n << " tets.");
    return -1;
  }
  if (other->GetDirection() == FRONT_TO_BACK)
  {
    for (int t = 0; t < n; ++t)
    {
      position[t] = n - 1 - position[t];
    }
  }
  return in.CountViolations(view.Eye, position);
}

//------------------------------------------------------------------------------
void vtkMPVONCVisibilitySort::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const vtkInternals& in = *this->Internals;
  os << indent << "TetMesh: " << this->GetTetMesh() << (this->SharedMesh ? " (shared)" : "")
     << "\n";
  os << indent << "CellIdSpace: " << this->GetCellIdSpaceAsString() << "\n";
  os << indent << "Tets: " << in.NumberOfTets << "\n";
  os << indent << "InteriorFaces: " << in.Faces.size() << "\n";
  os << indent << "BoundaryFaces: " << in.Boundary.size() << "\n";
  os << indent << "DroppedCells: " << in.Extras.size() << "\n";
  os << indent << "NumberOfRoots: " << this->NumberOfRoots << "\n";
  os << indent << "NumberOfCyclesBroken: " << this->NumberOfCyclesBroken << "\n";
  os << indent << "NumberOfSorts: " << this->NumberOfSorts << "\n";
  os << indent << "NumberOfMeshBuilds: " << this->NumberOfMeshBuilds << "\n";
  os << indent << "LastSortTime: " << this->LastSortSeconds << "\n";
  os << indent << "LastBuildTime: " << this->LastBuildSeconds << "\n";
}
