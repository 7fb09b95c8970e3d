#include "vtkTetPointLocator.h"

#include "vtkTetMesh.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace
{
glm::dvec3 PointOf(const std::vector<double>& points, int id)
{
  return glm::dvec3(points[3 * id], points[3 * id + 1], points[3 * id + 2]);
}
}

//------------------------------------------------------------------------------
bool vtkTetPointLocator::TetContains(vtkIdType t, const double p[3], double tolerance) const
{
  const auto& tet = this->Mesh.GetTets()[t];
  glm::dvec3 v[4];
  for (int k = 0; k < 4; ++k)
  {
    v[k] = PointOf(this->Mesh.GetPoints(), tet[k]);
  }
  const glm::dvec3 q(p[0], p[1], p[2]);
  const double det = glm::dot(v[1] - v[0], glm::cross(v[2] - v[0], v[3] - v[0]));
  if (!(det > 0.0))
  {
    return false;
  }
  // Barycentric coordinates as signed sub-volumes.
  const double b1 = glm::dot(q - v[0], glm::cross(v[2] - v[0], v[3] - v[0])) / det;
  const double b2 = glm::dot(v[1] - v[0], glm::cross(q - v[0], v[3] - v[0])) / det;
  const double b3 = glm::dot(v[1] - v[0], glm::cross(v[2] - v[0], q - v[0])) / det;
  const double b0 = 1.0 - b1 - b2 - b3;
  return b0 >= -tolerance && b1 >= -tolerance && b2 >= -tolerance && b3 >= -tolerance;
}

//------------------------------------------------------------------------------
vtkIdType vtkTetPointLocator::NudgeOffBoundary(
  const double p[3], double margin, double moved[3]) const
{
  const glm::dvec3 q(p[0], p[1], p[2]);
  moved[0] = p[0];
  moved[1] = p[1];
  moved[2] = p[2];
  for (int i = 0; i < 3; ++i)
  {
    if (!(q[i] >= this->Mesh.GetBounds()[2 * i] - margin && q[i] <= this->Mesh.GetBounds()[2 * i + 1] + margin))
    {
      return -1;
    }
  }
  auto point = [this](int id) { return PointOf(this->Mesh.GetPoints(), id); };
  // The boundary faces within margin of p (point-triangle distance), by
  // their planes: inward unit normal and signed distance of p (+ inside).
  std::vector<std::pair<glm::dvec3, double>> near;
  glm::dvec3 sum(0.0);
  for (const int code : this->Mesh.GetBoundaryFaces())
  {
    const std::array<int, 3> f = this->Mesh.GetFaceVertices(code / 4, code % 4);
    const glm::dvec3 a = point(f[0]), b = point(f[1]), c = point(f[2]);
    if (glm::any(glm::lessThan(q, glm::min(a, glm::min(b, c)) - margin)) ||
      glm::any(glm::greaterThan(q, glm::max(a, glm::max(b, c)) + margin)))
    {
      continue;
    }
    const glm::dvec3 outward = glm::cross(b - a, c - a); // counter-clockwise from outside
    const double length = glm::length(outward);
    if (!(length > 0.0))
    {
      continue;
    }
    const glm::dvec3 n = -outward / length;
    const double plane = glm::dot(q - a, n);
    double d = std::abs(plane);
    const glm::dvec3 e[3] = { b - a, c - b, a - c };
    const glm::dvec3 o[3] = { a, b, c };
    bool inside = true;
    for (int k = 0; k < 3; ++k)
    {
      inside = inside && glm::dot(glm::cross(e[k], q - o[k]), outward) >= 0.0;
    }
    if (!inside)
    {
      d = std::numeric_limits<double>::max();
      for (int k = 0; k < 3; ++k)
      {
        const double u = glm::clamp(glm::dot(q - o[k], e[k]) / glm::dot(e[k], e[k]), 0.0, 1.0);
        d = std::min(d, glm::length(q - (o[k] + u * e[k])));
      }
    }
    if (d <= margin)
    {
      near.emplace_back(n, plane);
      sum += n;
    }
  }
  if (near.empty())
  {
    return -1;
  }
  // Inward, along the mean of those faces' normals, until p is margin from
  // each of their planes it moves away from (at most 16 margin).
  const double sumLength = glm::length(sum);
  const glm::dvec3 u = sumLength > 1e-6 ? sum / sumLength : near.front().first;
  double step = 0.0;
  for (const auto& face : near)
  {
    const double rate = glm::dot(u, face.first);
    if (rate > 1e-3)
    {
      step = std::max(step, (margin - face.second) / rate);
    }
  }
  const glm::dvec3 m = q + glm::clamp(step, 0.0, 16.0 * margin) * u;
  const double candidate[3] = { m.x, m.y, m.z };
  const vtkIdType t = this->FindTet(candidate);
  if (t >= 0)
  {
    moved[0] = m.x;
    moved[1] = m.y;
    moved[2] = m.z;
  }
  return t; // -1: through a sliver of mesh thinner than that
}

//------------------------------------------------------------------------------
vtkIdType vtkTetPointLocator::FindTet(const double p[3], vtkIdType hint) const
{
  const vtkIdType n = this->Mesh.GetNumberOfTets();
  if (n == 0)
  {
    return -1;
  }
  for (int i = 0; i < 3; ++i)
  {
    const double pad = 1e-9 * (this->Mesh.GetBounds()[2 * i + 1] - this->Mesh.GetBounds()[2 * i]);
    if (p[i] < this->Mesh.GetBounds()[2 * i] - pad || p[i] > this->Mesh.GetBounds()[2 * i + 1] + pad)
    {
      return -1;
    }
  }
  const double tolerance = 1e-9;
  if (hint >= 0 && hint < n)
  {
    if (this->TetContains(hint, p, tolerance))
    {
      return hint;
    }
    for (int f = 0; f < 4; ++f)
    {
      const int nb = this->Mesh.GetNeighbors()[hint][f];
      if (nb >= 0 && this->TetContains(nb, p, tolerance))
      {
        return nb;
      }
    }
  }
  for (vtkIdType t = 0; t < n; ++t)
  {
    if (this->TetContains(t, p, tolerance))
    {
      return t;
    }
  }
  return -1;
}

