#include "vtkTetSegmentIntegral.h"

#include "vtkTetPreIntegrationTable.h"
#include "vtkTetTransferFunction.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

//------------------------------------------------------------------------------
void vtkTetSegmentIntegral::Integrate(
  vtkTetTransferFunction* tf, double sf, double sb, double length, double rgba[4])
{
  // Step for step what tetIntegrateSegment() does, in double precision.
  glm::dvec4 acc(0.0);
  const std::vector<double>& intervals = tf->GetIntervals();
  const int count = tf->GetNumberOfIntervals();
  if (count > 0 && length > 0.0 && std::isfinite(sf) && std::isfinite(sb))
  {
    const bool up = sb >= sf;
    const double invDs = sb != sf ? 1.0 / (sb - sf) : 0.0;
    double u = sf;
    double r = 0.0;
    // Where the shader starts depends on the ray; any start gives the same.
    int j = 0;
    for (int guard = 0; guard < 2 * count + 4; ++guard)
    {
      const double* a = &intervals[12 * static_cast<size_t>(j)];
      if (u < a[0] || u > a[1])
      {
        j += u < a[0] ? -1 : 1;
        continue;
      }
      double v = up ? std::min(sb, a[1]) : std::max(sb, a[0]);
      bool last = v == sb;
      double r1 = last ? 1.0 : (v - sf) * invDs;
      const double l = length * (r1 - r);
      const double xu = u - a[0];
      double xv = v - a[0];
      double du = std::max(a[2] + xu * a[3], 0.0) * l;
      double dv = std::max(a[2] + xv * a[3], 0.0) * l;
      const double dmax = std::max(du, dv);
      const bool split = dmax > vtkTetPreIntegrationTable::MaximumDepth;
      if (split)
      {
        const double f = vtkTetPreIntegrationTable::MaximumDepth / dmax;
        v = u + (v - u) * f;
        r1 = r + (r1 - r) * f;
        xv = v - a[0];
        du *= f;
        dv = std::max(a[2] + xv * a[3], 0.0) * l * f;
        last = false;
      }
      const glm::dvec3 c(a[4], a[5], a[6]);
      const glm::dvec3 dc(a[8], a[9], a[10]);
      const glm::dvec3 cu = c + xu * dc;
      const glm::dvec3 cv = c + xv * dc;
      const double t = std::exp(-0.5 * (du + dv));
      const glm::dvec3 e = cu - cv * t + (cv - cu) * vtkTetPreIntegrationTable::LookupPsi(du, dv);
      const double remaining = 1.0 - acc.a;
      acc += glm::dvec4(remaining * e, remaining * (1.0 - t));
      if (last || 1.0 - acc.a < 1e-6)
      {
        break;
      }
      j += split ? 0 : (up ? 1 : -1);
      u = v;
      r = r1;
    }
  }
  for (int c = 0; c < 4; ++c)
  {
    rgba[c] = acc[c];
  }
}
