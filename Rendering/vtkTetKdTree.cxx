#include "vtkTetKdTree.h"

#include <algorithm>

//------------------------------------------------------------------------------
void vtkTetKdTree::Build(std::vector<glm::dvec3> points)
{
  this->Points = std::move(points);
  std::vector<glm::dvec3>& pts = this->Points;
  std::vector<Node>& nodes = this->Nodes;
  nodes.clear();
  if (pts.empty())
  {
    return;
  }
  nodes.push_back({ glm::dvec3(0.0), glm::dvec3(0.0), 0, static_cast<int>(pts.size()), -1 });
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    const int begin = nodes[i].Begin;
    const int end = nodes[i].End;
    glm::dvec3 lo = pts[begin];
    glm::dvec3 hi = lo;
    for (int j = begin; j < end; ++j)
    {
      lo = glm::min(lo, pts[j]);
      hi = glm::max(hi, pts[j]);
    }
    nodes[i].Centre = 0.5 * (lo + hi);
    nodes[i].Half = 0.5 * (hi - lo);
    if (end - begin <= 16)
    {
      continue;
    }
    const glm::dvec3 extent = hi - lo;
    const int axis =
      extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    const int mid = begin + (end - begin) / 2;
    std::nth_element(pts.begin() + begin, pts.begin() + mid, pts.begin() + end,
      [axis](const glm::dvec3& u, const glm::dvec3& v) { return u[axis] < v[axis]; });
    nodes[i].Child = static_cast<int>(nodes.size());
    nodes.push_back({ glm::dvec3(0.0), glm::dvec3(0.0), begin, mid, -1 });
    nodes.push_back({ glm::dvec3(0.0), glm::dvec3(0.0), mid, end, -1 });
  }
}

//------------------------------------------------------------------------------
glm::dvec3 vtkTetKdTree::GetCentre() const
{
  return this->Nodes.empty() ? glm::dvec3(0.0) : this->Nodes[0].Centre;
}

glm::dvec3 vtkTetKdTree::GetHalfSize() const
{
  return this->Nodes.empty() ? glm::dvec3(0.0) : this->Nodes[0].Half;
}

//------------------------------------------------------------------------------
bool vtkTetKdTree::AllBehind(
  const glm::dvec3& n, const glm::dvec3& a, double limit, double& budget) const
{
  const std::vector<Node>& nodes = this->Nodes;
  const std::vector<glm::dvec3>& pts = this->Points;
  std::vector<int>& stack = this->Stack;
  if (nodes.empty())
  {
    return true;
  }
  stack.assign(1, 0);
  while (!stack.empty())
  {
    const Node& node = nodes[stack.back()];
    stack.pop_back();
    if (glm::dot(n, node.Centre - a) + glm::dot(glm::abs(n), node.Half) <= limit)
    {
      continue; // all behind the plane
    }
    if (node.Child < 0)
    {
      budget -= node.End - node.Begin;
      for (int j = node.Begin; j < node.End; ++j)
      {
        if (glm::dot(n, pts[j] - a) > limit)
        {
          return false;
        }
      }
      continue;
    }
    // The child reaching further in front last on the stack: popped first.
    const Node& c0 = nodes[node.Child];
    const Node& c1 = nodes[node.Child + 1];
    const bool firstFurther = glm::dot(n, c0.Centre - a) + glm::dot(glm::abs(n), c0.Half) >
      glm::dot(n, c1.Centre - a) + glm::dot(glm::abs(n), c1.Half);
    stack.push_back(firstFurther ? node.Child + 1 : node.Child);
    stack.push_back(firstFurther ? node.Child : node.Child + 1);
  }
  return true;
}
