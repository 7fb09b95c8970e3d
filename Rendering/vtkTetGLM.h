// TetVolume: VTK matrices as GLM's, for the module's CPU vector math.
// Header only and free of GL (the fuzzing build compiles the mesh and the
// sort without it).  Private to the module.
#ifndef vtkTetGLM_h
#define vtkTetGLM_h

#include "vtkMatrix4x4.h"

#include <glm/glm.hpp>

/** A VTK (row-major) matrix as GLM's column-major one; identity for null. */
inline glm::dmat4 vtkTetToGLM(vtkMatrix4x4* m)
{
  glm::dmat4 r(1.0);
  if (m)
  {
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4; ++j)
      {
        r[j][i] = m->GetElement(i, j); // glm is column-major
      }
    }
  }
  return r;
}

#endif
