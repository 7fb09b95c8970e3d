/**
 * @class   vtkTetPointLocator
 * @brief   Point location in a vtkTetMesh: the tet holding a point, and a
 *          point just inside the mesh for one on its boundary to rounding.
 *
 * The ray caster needs both for the eye: the tet it starts its rays in, and
 * for an eye on the boundary (where float side tests cannot tell which side
 * of the faces there a ray leaves on) a point just inside to walk each ray
 * from.  vtkTetMesh::FindTet and vtkTetMesh::NudgeOffBoundary forward here.
 *
 * Private to the module: neither installed nor wrapped.
 */

#ifndef vtkTetPointLocator_h
#define vtkTetPointLocator_h

#include "vtkType.h" // For vtkIdType

class vtkTetMesh;

class vtkTetPointLocator
{
public:
  explicit vtkTetPointLocator(const vtkTetMesh& mesh)
    : Mesh(mesh)
  {
  }

  /** See vtkTetMesh::FindTet. */
  vtkIdType FindTet(const double p[3], vtkIdType hint = -1) const;

  /** See vtkTetMesh::NudgeOffBoundary. */
  vtkIdType NudgeOffBoundary(const double p[3], double margin, double moved[3]) const;

  /** Whether tet t holds p, with barycentric coordinates down to -tolerance. */
  bool TetContains(vtkIdType t, const double p[3], double tolerance) const;

private:
  const vtkTetMesh& Mesh;
};

#endif
