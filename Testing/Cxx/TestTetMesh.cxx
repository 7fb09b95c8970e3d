// vtkTetMesh: exact counts on the real data, orientation, adjacency
// symmetry, degenerate/inverted/non-manifold/non-tet handling.
#include "TetVolumeTestUtilities.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkHexahedron.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkTetMesh.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <glm/glm.hpp>

#include <array>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <vector>

namespace
{
int failures = 0;

void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}

template <typename T>
void CheckEqual(T got, T expected, const std::string& what)
{
  if (got != expected)
  {
    std::cerr << "FAILED: " << what << ": got " << got << ", expected " << expected << "\n";
    ++failures;
  }
}

// Unit cubes on an integer lattice, each split into the 6 tets around its
// main diagonal, so that neighbouring cubes conform.  Place maps a lattice
// point into space (double points).
struct KuhnCubes
{
  vtkNew<vtkPoints> Points;
  vtkNew<vtkUnstructuredGrid> Grid;
  std::map<std::array<int, 3>, vtkIdType> Ids;
  std::function<glm::dvec3(const std::array<int, 3>&)> Place = [](const std::array<int, 3>& q) {
    return glm::dvec3(q[0], q[1], q[2]);
  };

  KuhnCubes()
  {
    this->Points->SetDataTypeToDouble();
    this->Grid->SetPoints(this->Points);
  }

  vtkIdType Id(const std::array<int, 3>& q)
  {
    auto it = this->Ids.find(q);
    if (it != this->Ids.end())
    {
      return it->second;
    }
    const glm::dvec3 p = this->Place(q);
    const vtkIdType n = this->Points->InsertNextPoint(p.x, p.y, p.z);
    this->Ids[q] = n;
    return n;
  }

  void AddCube(const std::array<int, 3>& corner)
  {
    const int axes[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
      { 2, 1, 0 } };
    for (const auto& order : axes)
    {
      std::array<int, 3> q = corner;
      vtkIdType tet[4];
      tet[0] = this->Id(q);
      for (int k = 0; k < 3; ++k)
      {
        ++q[order[k]];
        tet[k + 1] = this->Id(q);
      }
      this->Grid->InsertNextCell(VTK_TETRA, 4, tet);
    }
  }
};

// Every tet positively oriented, adjacency symmetric and geometric (the
// neighbour across face f shares exactly that face's vertices), boundary
// list consistent.
void CheckStructure(vtkTetMesh* mesh, const std::string& name)
{
  const auto& pts = mesh->GetPoints();
  const auto& tets = mesh->GetTets();
  const auto& nbrs = mesh->GetNeighbors();
  vtkIdType boundary = 0;
  for (size_t t = 0; t < tets.size(); ++t)
  {
    glm::dvec3 v[4];
    for (int k = 0; k < 4; ++k)
    {
      v[k] = glm::dvec3(pts[3 * tets[t][k]], pts[3 * tets[t][k] + 1], pts[3 * tets[t][k] + 2]);
    }
    const double det = glm::dot(v[1] - v[0], glm::cross(v[2] - v[0], v[3] - v[0]));
    if (!(det > 0.0))
    {
      Check(false, name + ": tet not positively oriented");
      return;
    }
    for (int f = 0; f < 4; ++f)
    {
      // Outward winding: the opposite vertex is behind the face.
      const auto fv = mesh->GetFaceVertices(t, f);
      glm::dvec3 a(pts[3 * fv[0]], pts[3 * fv[0] + 1], pts[3 * fv[0] + 2]);
      glm::dvec3 b(pts[3 * fv[1]], pts[3 * fv[1] + 1], pts[3 * fv[1] + 2]);
      glm::dvec3 c(pts[3 * fv[2]], pts[3 * fv[2] + 1], pts[3 * fv[2] + 2]);
      if (!(glm::dot(glm::cross(b - a, c - a), v[f] - a) < 0.0))
      {
        Check(false, name + ": face not wound outward");
        return;
      }
      const int n = nbrs[t][f];
      if (n < 0)
      {
        ++boundary;
        continue;
      }
      bool back = false;
      for (int g = 0; g < 4; ++g)
      {
        back = back || nbrs[n][g] == static_cast<int>(t);
      }
      std::set<int> mine(fv.begin(), fv.end());
      int shared = 0;
      for (int k = 0; k < 4; ++k)
      {
        shared += mine.count(tets[n][k]) ? 1 : 0;
      }
      if (!back || shared != 3)
      {
        Check(false, name + ": adjacency not symmetric or not across the face");
        return;
      }
    }
  }
  CheckEqual<vtkIdType>(boundary, mesh->GetNumberOfBoundaryFaces(), name + " boundary list");

  // Hull faces, by brute force: all boundary vertices behind the plane.
  const auto& faces = mesh->GetBoundaryFaces();
  const auto& hull = mesh->GetHullFaces();
  CheckEqual(hull.size(), faces.size(), name + " hull flags per boundary face");
  std::set<int> ids;
  for (int bf : faces)
  {
    for (int v : mesh->GetFaceVertices(bf / 4, bf % 4))
    {
      ids.insert(v);
    }
  }
  const double* b = mesh->GetBounds();
  const double size =
    glm::length(glm::dvec3(b[1] - b[0], b[3] - b[2], b[5] - b[4]));
  auto point = [&pts](int v) { return glm::dvec3(pts[3 * v], pts[3 * v + 1], pts[3 * v + 2]); };
  vtkIdType onHull = 0, wrong = 0;
  for (size_t i = 0; i < faces.size() && i < hull.size(); ++i)
  {
    const auto fv = mesh->GetFaceVertices(faces[i] / 4, faces[i] % 4);
    const glm::dvec3 a = point(fv[0]);
    const glm::dvec3 n = glm::cross(point(fv[1]) - a, point(fv[2]) - a);
    const double limit = glm::dot(n, a) + 1e-9 * size * glm::length(n);
    bool behind = glm::length(n) > 0.0;
    for (auto it = ids.begin(); behind && it != ids.end(); ++it)
    {
      behind = glm::dot(n, point(*it)) <= limit;
    }
    onHull += behind ? 1 : 0;
    wrong += (hull[i] != 0) != behind ? 1 : 0;
  }
  CheckEqual<vtkIdType>(wrong, 0, name + " hull flags that brute force disagrees with");
  CheckEqual<vtkIdType>(onHull, mesh->GetNumberOfHullFaces(), name + " hull face count");
}
}

int TestTetMesh(int argc, char* argv[])
{
  const std::string dir = tetvolume_test::DataDirectory(argc, argv);

  struct Expected
  {
    const char* Name;
    vtkIdType Points, Tets, Boundary, Hull;
  };
  const Expected real[] = { { "lox", 109744, 513375, 27676, 16650 },
    { "spx", 2896, 12936, 2760, 834 }, { "post", 2288, 8750, 1980, 1350 } };
  for (const Expected& e : real)
  {
    vtkSmartPointer<vtkDataSet> data = tetvolume_test::LoadDataset(dir, e.Name);
    vtkNew<vtkTetMesh> mesh;
    Check(mesh->Build(data), std::string(e.Name) + " builds");
    CheckEqual(mesh->GetNumberOfPoints(), e.Points, std::string(e.Name) + " points");
    CheckEqual(mesh->GetNumberOfTets(), e.Tets, std::string(e.Name) + " tets");
    CheckEqual(mesh->GetNumberOfBoundaryFaces(), e.Boundary, std::string(e.Name) + " boundary");
    CheckEqual(mesh->GetNumberOfHullFaces(), e.Hull, std::string(e.Name) + " hull faces");
    CheckEqual<vtkIdType>(mesh->GetNumberOfNonManifoldFaces(), 0, std::string(e.Name) + " non-manifold");
    CheckEqual<vtkIdType>(mesh->GetNumberOfDegenerateTets(), 0, std::string(e.Name) + " degenerate");
    CheckStructure(mesh, e.Name);
  }

  // Blunt Fin: 77 tets of zero volume; 13,516 boundary triangles as read,
  // 13,514 once they are dropped.
  {
    vtkSmartPointer<vtkDataSet> data = tetvolume_test::LoadDataset(dir, "bluntfin");
    vtkNew<vtkTetMesh> asRead;
    asRead->DropDegenerateTetsOff();
    Check(asRead->Build(data), "bluntfin builds (kept)");
    CheckEqual<vtkIdType>(asRead->GetNumberOfTets(), 187395, "bluntfin tets as read");
    CheckEqual<vtkIdType>(asRead->GetNumberOfDegenerateTets(), 77, "bluntfin zero-volume tets");
    CheckEqual<vtkIdType>(asRead->GetNumberOfBoundaryFaces(), 13516, "bluntfin boundary as read");
    CheckEqual<vtkIdType>(asRead->GetNumberOfNonManifoldFaces(), 0, "bluntfin non-manifold");
    vtkNew<vtkTetMesh> mesh;
    Check(mesh->Build(data), "bluntfin builds");
    CheckEqual<vtkIdType>(mesh->GetNumberOfTets(), 187395 - 77, "bluntfin tets kept");
    CheckEqual<vtkIdType>(mesh->GetNumberOfDegenerateTets(), 77, "bluntfin dropped");
    CheckEqual<vtkIdType>(mesh->GetNumberOfBoundaryFaces(), 13514, "bluntfin boundary");
    CheckEqual<vtkIdType>(mesh->GetNumberOfHullFaces(), 11020, "bluntfin hull faces");
    CheckStructure(mesh, "bluntfin");
  }

  // An L of three unit cubes, each split into the 6 tets of its main
  // diagonal (conforming across cubes).  Its 14 boundary squares are 28
  // triangles; the two squares in the inner corner (x = 1 and y = 1 there)
  // are off the convex hull, the other 24 triangles on it.
  {
    KuhnCubes cubes;
    for (const auto& cube : { std::array<int, 3>{ 0, 0, 0 }, std::array<int, 3>{ 1, 0, 0 },
           std::array<int, 3>{ 0, 1, 0 } })
    {
      cubes.AddCube(cube);
    }
    vtkUnstructuredGrid* grid = cubes.Grid;
    vtkNew<vtkTetMesh> mesh;
    Check(mesh->Build(grid), "L of cubes builds");
    CheckEqual<vtkIdType>(mesh->GetNumberOfTets(), 18, "L of cubes tets");
    CheckEqual<vtkIdType>(mesh->GetNumberOfBoundaryFaces(), 28, "L of cubes boundary");
    CheckEqual<vtkIdType>(mesh->GetNumberOfHullFaces(), 24, "L of cubes hull faces");
    CheckStructure(mesh, "L of cubes");

    // Ghost tets (a distributed piece's copies of its neighbour's cells)
    // are not part of the piece: the third cube's 6 marked DUPLICATECELL,
    // one of the first cube's HIDDENCELL, leave 11 tets.
    {
      vtkNew<vtkUnstructuredGrid> ghosted;
      ghosted->DeepCopy(grid);
      vtkNew<vtkUnsignedCharArray> ghost;
      ghost->SetName(vtkDataSetAttributes::GhostArrayName());
      ghost->SetNumberOfValues(ghosted->GetNumberOfCells());
      ghost->FillValue(0);
      for (vtkIdType c = 12; c < 18; ++c)
      {
        ghost->SetValue(c, vtkDataSetAttributes::DUPLICATECELL);
      }
      ghost->SetValue(0, vtkDataSetAttributes::HIDDENCELL);
      ghosted->GetCellData()->AddArray(ghost);
      vtkNew<vtkTetMesh> piece;
      Check(piece->Build(ghosted), "ghosts build");
      CheckEqual<vtkIdType>(piece->GetNumberOfTets(), 11, "ghosts: tets kept");
      CheckEqual<vtkIdType>(piece->GetNumberOfGhostTets(), 7, "ghosts: tets skipped");
      CheckStructure(piece, "ghosts");
    }

    // Points within a margin of the boundary move off it, inward.
    const double margin = 1e-3;
    struct Case
    {
      const char* Name;
      glm::dvec3 P;
      bool Moves;
      bool Inside;
      // The nearby boundary planes (x = c for axis k < 3, as k, c, side):
      // the moved point must lie at least margin beyond each on `side`.
      std::vector<std::array<double, 3>> Planes;
    };
    const Case cases[] = {
      { "on the top face", { 0.5, 0.5, 1.0 }, true, true, { { 2, 1, -1 } } },
      { "just above the top face", { 0.5, 0.5, 1.0 + 1e-6 }, true, true, { { 2, 1, -1 } } },
      { "on a convex corner", { 0.0, 0.0, 0.0 }, true, true,
        { { 0, 0, 1 }, { 1, 0, 1 }, { 2, 0, 1 } } },
      { "on the inner corner's edge", { 1.0, 1.0, 0.5 }, true, true,
        { { 0, 1, -1 }, { 1, 1, -1 } } },
      { "inside, far from the boundary", { 0.5, 0.5, 0.5 }, false, true, {} },
      { "far outside", { 5.0, 5.0, 5.0 }, false, false, {} },
    };
    for (const Case& c : cases)
    {
      const double p[3] = { c.P.x, c.P.y, c.P.z };
      double moved[3];
      const vtkIdType tet = mesh->NudgeOffBoundary(p, margin, moved);
      const bool did = tet >= 0;
      const glm::dvec3 m(moved[0], moved[1], moved[2]);
      bool ok = did == c.Moves && (mesh->FindTet(moved) >= 0) == c.Inside &&
        (!did || mesh->FindTet(moved) == tet) &&
        glm::length(m - c.P) <= 16.0 * margin;
      for (const auto& plane : c.Planes)
      {
        ok = ok && plane[2] * (m[static_cast<int>(plane[0])] - plane[1]) >= margin * (1 - 1e-9);
      }
      std::cout << "nudge " << c.Name << ": " << (did ? "moved by " : "not moved ")
                << glm::length(m - c.P) << "\n";
      Check(ok, (std::string("nudge off the boundary: ") + c.Name).c_str());
    }
  }

  // A big L-shaped slab, turned so that no side is axis-aligned: 200 x 200
  // x 1 cubes less a 100 x 100 quadrant, 6 tets each.  Its 121,600
  // boundary triangles are all on the convex hull but the 400 of the two
  // walls in the inner corner.  (Above about 97,000 boundary faces the
  // search used to give up; the oblique flat sides are the costly case.)
  // Double points: in float, such sides are flat only to 1e-7, and the
  // search (tolerance 1e-9 of the size) rightly keeps them off the hull.
  {
    KuhnCubes cubes;
    const double c = std::cos(0.7), sn = std::sin(0.7);
    cubes.Place = [c, sn](const std::array<int, 3>& q) {
      // About the x axis, then the z axis.
      const double y1 = c * q[1] - sn * q[2], z1 = sn * q[1] + c * q[2];
      return glm::dvec3(c * q[0] - sn * y1, sn * q[0] + c * y1, z1);
    };
    for (int x = 0; x < 200; ++x)
    {
      for (int y = 0; y < 200; ++y)
      {
        if (x < 100 || y < 100)
        {
          cubes.AddCube({ x, y, 0 });
        }
      }
    }
    vtkUnstructuredGrid* grid = cubes.Grid;
    vtkNew<vtkTetMesh> mesh;
    const auto start = std::chrono::steady_clock::now();
    Check(mesh->Build(grid), "slab builds");
    const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cout << "L slab: " << mesh->GetNumberOfTets() << " tets, "
              << mesh->GetNumberOfBoundaryFaces() << " boundary faces, " << mesh->GetNumberOfHullFaces() << " on the hull, built in "
              << ms << " ms\n";
    CheckEqual<vtkIdType>(mesh->GetNumberOfTets(), 180000, "slab tets");
    CheckEqual<vtkIdType>(mesh->GetNumberOfBoundaryFaces(), 121600, "slab boundary");
    CheckEqual<vtkIdType>(mesh->GetNumberOfHullFaces(), 121200, "slab hull faces");
  }

  // Two tets folded over their shared face (the second's far vertex on the
  // first's side): interior vertices of such a mesh may lie outside the
  // boundary's hull, so no face is marked.
  {
    vtkNew<vtkPoints> pts;
    const double p[][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
      { 0.2, 0.2, 0.5 } };
    for (const auto& q : p)
    {
      pts->InsertNextPoint(q);
    }
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(pts);
    const vtkIdType first[4] = { 0, 1, 2, 3 };
    const vtkIdType folded[4] = { 0, 1, 2, 4 };
    grid->InsertNextCell(VTK_TETRA, 4, first);
    grid->InsertNextCell(VTK_TETRA, 4, folded);
    vtkNew<vtkTetMesh> mesh;
    Check(mesh->Build(grid), "folded pair builds");
    CheckEqual<vtkIdType>(mesh->GetNumberOfBoundaryFaces(), 6, "folded pair boundary");
    CheckEqual<vtkIdType>(mesh->GetNumberOfHullFaces(), 0, "folded pair hull faces");
  }

  // Hand-made cases: an inverted tet, a zero-volume tet, a non-manifold face
  // (three tets on one triangle), a hexahedron and a triangle.
  {
    vtkNew<vtkPoints> pts;
    const double p[][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0, 0, -1 },
      { 1, 1, 1 }, { 2, 0, 0 }, { 0.5, 0.5, 0 } };
    for (const auto& q : p)
    {
      pts->InsertNextPoint(q);
    }
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(pts);
    const vtkIdType positive[4] = { 0, 1, 2, 3 };
    const vtkIdType inverted[4] = { 0, 1, 2, 4 };  // det < 0
    const vtkIdType third[4] = { 0, 1, 2, 5 };     // shares face 0 1 2 too
    const vtkIdType flat[4] = { 0, 1, 6, 7 };      // coplanar: zero volume
    grid->InsertNextCell(VTK_TETRA, 4, positive);
    grid->InsertNextCell(VTK_TETRA, 4, inverted);
    grid->InsertNextCell(VTK_TETRA, 4, third);
    grid->InsertNextCell(VTK_TETRA, 4, flat);
    vtkNew<vtkTetMesh> mesh;
    Check(mesh->Build(grid), "hand-made builds");
    CheckEqual<vtkIdType>(mesh->GetNumberOfTets(), 3, "hand-made tets");
    CheckEqual<vtkIdType>(mesh->GetNumberOfInvertedTets(), 1, "hand-made inverted");
    CheckEqual<vtkIdType>(mesh->GetNumberOfDegenerateTets(), 1, "hand-made degenerate");
    CheckEqual<vtkIdType>(mesh->GetNumberOfNonManifoldFaces(), 1, "hand-made non-manifold");
    CheckEqual<vtkIdType>(mesh->GetNumberOfBoundaryFaces(), 12, "hand-made boundary");
    CheckStructure(mesh, "hand-made");
  }
  {
    // A unit cube hexahedron plus a triangle: split into tets, triangle ignored.
    vtkNew<vtkPoints> pts;
    for (int i = 0; i < 8; ++i)
    {
      const int x = (i == 1 || i == 2 || i == 5 || i == 6) ? 1 : 0;
      const int y = (i == 2 || i == 3 || i == 6 || i == 7) ? 1 : 0;
      pts->InsertNextPoint(x, y, i >= 4 ? 1 : 0);
    }
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(pts);
    const vtkIdType hex[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
    const vtkIdType tri[3] = { 0, 1, 2 };
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
    grid->InsertNextCell(VTK_TRIANGLE, 3, tri);
    vtkNew<vtkTetMesh> mesh;
    Check(mesh->Build(grid), "hexahedron builds");
    CheckEqual<vtkIdType>(mesh->GetNumberOfSplitCells(), 1, "hexahedron split");
    CheckEqual<vtkIdType>(mesh->GetNumberOfIgnoredCells(), 1, "triangle ignored");
    Check(mesh->GetNumberOfTets() >= 5, "hexahedron gives at least 5 tets");
    CheckEqual<vtkIdType>(mesh->GetNumberOfBoundaryFaces(), 12, "cube boundary triangles");
    CheckStructure(mesh, "hexahedron");
    double volume = 0.0;
    for (const auto& t : mesh->GetTets())
    {
      const auto& P = mesh->GetPoints();
      glm::dvec3 v[4];
      for (int k = 0; k < 4; ++k)
      {
        v[k] = glm::dvec3(P[3 * t[k]], P[3 * t[k] + 1], P[3 * t[k] + 2]);
      }
      volume += glm::dot(v[1] - v[0], glm::cross(v[2] - v[0], v[3] - v[0])) / 6.0;
    }
    Check(std::abs(volume - 1.0) < 1e-12, "hexahedron tets fill the cube");
    const double inside[3] = { 0.3, 0.6, 0.2 };
    const double outside[3] = { 1.3, 0.6, 0.2 };
    Check(mesh->FindTet(inside) >= 0, "FindTet inside");
    CheckEqual<vtkIdType>(mesh->FindTet(outside), -1, "FindTet outside");
  }
  {
    // Broken connectivity: ids out of range or negative, wrong id counts.
    // Those cells are dropped and counted; the valid tet remains.
    vtkNew<vtkPoints> pts;
    pts->InsertNextPoint(0, 0, 0);
    pts->InsertNextPoint(1, 0, 0);
    pts->InsertNextPoint(0, 1, 0);
    pts->InsertNextPoint(0, 0, 1);
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(pts);
    const vtkIdType good[4] = { 0, 1, 2, 3 };
    const vtkIdType far[4] = { 0, 1, 2, 99 };
    const vtkIdType negative[8] = { 0, 1, 2, 3, -1, 1, 2, 3 };
    const vtkIdType shortTet[3] = { 0, 1, 2 };
    grid->InsertNextCell(VTK_TETRA, 4, good);
    grid->InsertNextCell(VTK_TETRA, 4, far);
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, negative);
    grid->InsertNextCell(VTK_TETRA, 3, shortTet);
    vtkNew<vtkTetMesh> mesh;
    Check(mesh->Build(grid), "broken connectivity still builds the valid tet");
    CheckEqual<vtkIdType>(mesh->GetNumberOfTets(), 1, "broken connectivity: tets");
    CheckEqual<vtkIdType>(mesh->GetNumberOfInvalidTets(), 3, "broken connectivity: invalid cells");
  }
  {
    // Bad input: nothing, no cells, only surface cells, NaN coordinates.
    vtkNew<vtkTetMesh> mesh;
    Check(!mesh->Build(nullptr) && !std::string(mesh->GetLastError()).empty(), "null input");
    vtkNew<vtkUnstructuredGrid> empty;
    Check(!mesh->Build(empty), "empty grid");
    vtkNew<vtkPoints> pts;
    pts->InsertNextPoint(0, 0, 0);
    pts->InsertNextPoint(1, 0, 0);
    pts->InsertNextPoint(0, 1, 0);
    pts->InsertNextPoint(0, 0, std::nan(""));
    vtkNew<vtkUnstructuredGrid> surface;
    surface->SetPoints(pts);
    const vtkIdType tri[3] = { 0, 1, 2 };
    surface->InsertNextCell(VTK_TRIANGLE, 3, tri);
    Check(!mesh->Build(surface), "surface-only grid");
    vtkNew<vtkUnstructuredGrid> nan;
    nan->SetPoints(pts);
    const vtkIdType tet[4] = { 0, 1, 2, 3 };
    nan->InsertNextCell(VTK_TETRA, 4, tet);
    Check(!mesh->Build(nan), "NaN coordinates");
    CheckEqual<vtkIdType>(mesh->GetNumberOfInvalidTets(), 1, "NaN tet counted invalid");
  }
  if (failures)
  {
    std::cerr << failures << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
