/**
 * @class   vtkTetKdTree
 * @brief   A kd-tree of points for plane queries: do all the points lie
 *          behind a plane?
 *
 * Nodes split at the median of their box's longest side, down to 16 points
 * a leaf.  A query skips a node whole when its box lies behind the plane
 * and descends first into the child reaching further in front, so a plane
 * with a point in front usually stops at the first leaf.  vtkTetMesh uses it
 * to find the boundary faces on the convex hull.
 *
 * Private to the module (GLM in the interface): neither installed nor
 * wrapped.
 */

#ifndef vtkTetKdTree_h
#define vtkTetKdTree_h

#include <glm/glm.hpp> // For the points

#include <vector> // For std::vector

class vtkTetKdTree
{
public:
  /** Build the tree over `points` (reordered and kept). */
  void Build(std::vector<glm::dvec3> points);

  /** The bounding box of all the points (centre and half its extent). */
  glm::dvec3 GetCentre() const;
  glm::dvec3 GetHalfSize() const;

  /**
   * Whether no point p has dot(n, p - a) > limit.  `budget` goes down by
   * the points tested.
   */
  bool AllBehind(const glm::dvec3& n, const glm::dvec3& a, double limit, double& budget) const;

private:
  struct Node
  {
    glm::dvec3 Centre, Half;
    int Begin, End, Child; // children Child and Child + 1; -1: a leaf
  };
  std::vector<glm::dvec3> Points;
  std::vector<Node> Nodes;
  mutable std::vector<int> Stack;
};

#endif
