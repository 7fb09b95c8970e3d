#include "vtkTetVolumeReference.h"

#include "vtkAbstractMapper.h" // For VTK_SCALAR_MODE_*
#include "vtkCamera.h"
#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkTetGLM.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

vtkStandardNewMacro(vtkTetVolumeReference);

namespace
{
// Convention 1 clamps the opacity at 1 - 1e-6 so that -ln(1 - a) stays
// finite; the clamped transparency 1e-6 is kept exactly (1 - 1e-6 is not a
// double).
constexpr double TransparencyMin = 1e-6;
constexpr double OpacityClampMax = 1.0 - TransparencyMin;
// Largest optical depth of one quadrature interval: keeps exp() smooth
// enough there for the Gauss rules to be near machine precision.
constexpr double MaxIntervalDepth = 0.5;
// Beyond this optical depth the rest of a ray weighs below exp(-45) ~ 3e-20.
constexpr double NegligibleDepth = 45.0;
constexpr double RelativeTolerance = 1e-12;
constexpr double AbsoluteTolerance = 1e-16;
constexpr int MaxLevel = 30;
// With MatchMapperRounding, shorter segments (in the ray parameter, 0 to 1
// from the near to the far plane) are point contacts to rounding.
constexpr double PointContactLength = 1e-12;

//------------------------------------------------------------------------------
// Gauss-Legendre rule on [0, 1], nodes found by Newton's method so that no
// table of constants can be mistyped.
template <int N>
struct GaussLegendre
{
  std::array<double, N> X;
  std::array<double, N> W;

  GaussLegendre()
  {
    for (int i = 0; i < N; ++i)
    {
      double z = std::cos(vtkMath::Pi() * (i + 0.75) / (N + 0.5));
      double dp = 1.0;
      for (int iter = 0; iter < 100; ++iter)
      {
        double p = 0.0;
        Legendre(z, p, dp);
        const double dz = p / dp;
        z -= dz;
        if (std::abs(dz) < 1e-15)
        {
          break;
        }
      }
      double p = 0.0;
      Legendre(z, p, dp);
      this->X[i] = 0.5 * (1.0 - z);
      this->W[i] = 1.0 / ((1.0 - z * z) * dp * dp);
    }
  }

  static void Legendre(double z, double& p, double& dp)
  {
    double p0 = 1.0;
    double p1 = 0.0;
    for (int j = 1; j <= N; ++j)
    {
      const double p2 = p1;
      p1 = p0;
      p0 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p2) / j;
    }
    p = p0;
    dp = N * (z * p0 - p1) / (z * z - 1.0);
  }
};

// Built on first use, so that no static initialisation order matters.
const GaussLegendre<8>& Gauss8()
{
  static const GaussLegendre<8> rule;
  return rule;
}

const GaussLegendre<16>& Gauss16()
{
  static const GaussLegendre<16> rule;
  return rule;
}

//------------------------------------------------------------------------------
// -ln(1 - a) given both a and w = 1 - a: from a where a is small, from w
// where a is close to 1, so that neither loses digits.
double NegLog1m(double a, double w)
{
  return a < 0.5 ? -std::log1p(-a) : -std::log(w);
}

// Mean of -ln(1 - a) for a going linearly from a0 to a1 (w = 1 - a > 0 at
// both ends), accurate for tiny opacities, for opacities close to 1 and for
// a0 close to a1.
double MeanNegLog1m(double a0, double w0, double a1, double w1)
{
  const double am = 0.5 * (a0 + a1);
  const double wm = 0.5 * (w0 + w1);
  const double h = 0.5 * std::abs(a1 - a0);
  const double rho = h / wm;
  if (rho <= 0.5)
  {
    // Mean of -ln(1 + r) over r in [-rho, rho] is sum rho^2k / (2k (2k + 1)).
    double sum = NegLog1m(am, wm);
    const double r2 = rho * rho;
    double term = r2;
    for (int k = 1; k <= 60 && term > 0.0; ++k)
    {
      const double add = term / (2.0 * k * (2.0 * k + 1.0));
      sum += add;
      if (add <= 1e-18 * std::abs(sum))
      {
        break;
      }
      term *= r2;
    }
    return sum;
  }
  // Far apart: the closed form has no cancellation.
  if (a0 > a1)
  {
    std::swap(a0, a1);
    std::swap(w0, w1);
  }
  return 1.0 + (w0 * NegLog1m(a0, w0) - w1 * NegLog1m(a1, w1)) / (w0 - w1);
}

double MaxAbs(const glm::dvec3& v)
{
  return std::max(std::abs(v.x), std::max(std::abs(v.y), std::abs(v.z)));
}

//------------------------------------------------------------------------------
// The transfer functions of component 0, cut at every node (and midpoint
// kink) into pieces on which they are linear wherever VTK interpolates
// linearly.
class TransferModel
{
public:
  bool Build(vtkVolumeProperty* property, int convention);
  void Integrate(double sf, double sb, double length, double rgba[4]) const;

  glm::dvec3 VtkColor(double s) const
  {
    if (this->Gray)
    {
      const double g = this->Gray->GetSize() > 0 ? this->Gray->GetValue(s) : 0.0;
      return glm::dvec3(g);
    }
    if (!this->Color || this->Color->GetSize() == 0)
    {
      return glm::dvec3(0.0);
    }
    double rgb[3];
    this->Color->GetColor(s, rgb);
    return glm::dvec3(rgb[0], rgb[1], rgb[2]);
  }

  double VtkOpacity(double s) const
  {
    return (this->Opacity && this->Opacity->GetSize() > 0) ? this->Opacity->GetValue(s) : 0.0;
  }

  double Effective(double a) const
  {
    a = std::max(a, 0.0);
    return this->Convention == 1 ? std::min(a, OpacityClampMax) : a;
  }

  // 1 - a for an effective opacity, exact (Sterbenz) where it matters.
  static double Transparency(double aEffective)
  {
    return aEffective >= OpacityClampMax ? TransparencyMin : 1.0 - aEffective;
  }

  double TauOf(double aEffective) const
  {
    return (this->Convention == 1 ? NegLog1m(aEffective, Transparency(aEffective)) : aEffective) *
      this->InvUnit;
  }

  // One piece of a segment, parametrised by the distance x in [0, Len].
  struct Piece
  {
    const TransferModel* Model;
    double Len;
    bool ColorLinear;
    bool OpacityLinear;
    glm::dvec3 C0, C1; // colour at both ends (when linear)
    double A0, A1;     // effective opacity at both ends (when linear)
    double W0, W1;     // 1 - A0, 1 - A1
    double S0, S1;     // scalar at both ends

    double Scalar(double x) const { return this->S0 + (this->S1 - this->S0) * (x / this->Len); }
    double Alpha(double x) const { return this->A0 + (this->A1 - this->A0) * (x / this->Len); }
    double Omega(double x) const { return this->W0 + (this->W1 - this->W0) * (x / this->Len); }

    glm::dvec3 Color(double x) const
    {
      if (this->ColorLinear)
      {
        return this->C0 + (this->C1 - this->C0) * (x / this->Len);
      }
      return this->Model->VtkColor(this->Scalar(x));
    }

    double Tau(double x) const
    {
      if (this->OpacityLinear)
      {
        const double a = this->Alpha(x);
        return (this->Model->Convention == 1 ? NegLog1m(a, this->Omega(x)) : a) *
          this->Model->InvUnit;
      }
      return this->Model->TauOf(this->Model->Effective(this->Model->VtkOpacity(this->Scalar(x))));
    }

    double Depth(double x0, double x1) const
    {
      if (x1 <= x0)
      {
        return 0.0;
      }
      if (!this->OpacityLinear)
      {
        return this->AdaptiveDepth(x0, x1, 0);
      }
      const double a0 = this->Alpha(x0);
      const double a1 = this->Alpha(x1);
      if (this->Model->Convention == 1)
      {
        return (x1 - x0) * MeanNegLog1m(a0, this->Omega(x0), a1, this->Omega(x1)) *
          this->Model->InvUnit;
      }
      // tau is linear: the trapezoid rule is exact.
      return 0.5 * (x1 - x0) * (a0 + a1) * this->Model->InvUnit;
    }

    // 16-point estimate of the depth of [x0, x1]; smooth: whether the
    // 8-point one agrees, i.e. tau is resolved there.
    double TauRule(double x0, double x1, bool* smooth) const
    {
      const GaussLegendre<8>& gauss8 = Gauss8();
      const GaussLegendre<16>& gauss16 = Gauss16();
      double g16 = 0.0;
      for (int k = 0; k < 16; ++k)
      {
        g16 += gauss16.W[k] * this->Tau(x0 + (x1 - x0) * gauss16.X[k]);
      }
      g16 *= x1 - x0;
      if (smooth)
      {
        double g8 = 0.0;
        for (int k = 0; k < 8; ++k)
        {
          g8 += gauss8.W[k] * this->Tau(x0 + (x1 - x0) * gauss8.X[k]);
        }
        g8 *= x1 - x0;
        // Depth errors below 1e-17 cannot show in exp(-depth).
        *smooth = std::abs(g16 - g8) <= 1e-13 * std::abs(g16) + 1e-17;
      }
      return g16;
    }

    double AdaptiveDepth(double x0, double x1, int level) const
    {
      bool smooth = false;
      const double g16 = this->TauRule(x0, x1, &smooth);
      if (smooth || level >= MaxLevel)
      {
        return g16;
      }
      const double xm = 0.5 * (x0 + x1);
      return this->AdaptiveDepth(x0, xm, level + 1) + this->AdaptiveDepth(xm, x1, level + 1);
    }

    // Depth within an interval where tau is known to be resolved.
    double ResolvedDepth(double x0, double x1) const
    {
      return this->OpacityLinear ? this->Depth(x0, x1) : this->TauRule(x0, x1, nullptr);
    }
  };

private:
  // One function's nodes, for finding how VTK interpolates between them.
  struct Nodes
  {
    std::vector<double> X;
    std::vector<double> Sharpness;

    // Whether the function is linear (or a step) on a piece starting at lo;
    // midpoint kinks and steps are breaks already.
    bool LinearFrom(double lo) const
    {
      const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(this->X.size());
      // The last node at or before lo governs the piece.
      const std::ptrdiff_t i =
        std::upper_bound(this->X.begin(), this->X.end(), lo) - this->X.begin() - 1;
      if (i < 0 || i + 1 >= n)
      {
        return true; // outside the nodes: constant
      }
      return this->Sharpness[i] < 0.01 || this->Sharpness[i] > 0.99;
    }
  };

  // A piece between two breaks, fitted on first use.
  struct PieceFit
  {
    bool Ready = false;
    bool ColorLinear = false;
    bool OpacityLinear = false;
    double S0 = 0.0, S1 = 1.0; // where the samples were taken
    glm::dvec3 C0{ 0.0 }, C1{ 0.0 };
    double A0 = 0.0, A1 = 0.0;
    // Where a linear opacity crosses 0 or the convention-1 clamp: kinks.
    int NumKinks = 0;
    double Kinks[2] = { 0.0, 0.0 };
  };

  static double Lerp(double s0, double s1, double v0, double v1, double s)
  {
    return s1 != s0 ? v0 + (v1 - v0) * ((s - s0) / (s1 - s0)) : v0;
  }
  glm::dvec3 FitColor(const PieceFit& f, double s) const
  {
    return glm::dvec3(Lerp(f.S0, f.S1, f.C0.x, f.C1.x, s), Lerp(f.S0, f.S1, f.C0.y, f.C1.y, s),
      Lerp(f.S0, f.S1, f.C0.z, f.C1.z, s));
  }
  double FitOpacity(const PieceFit& f, double s) const { return Lerp(f.S0, f.S1, f.A0, f.A1, s); }

  void AddNodes(vtkPiecewiseFunction* f, Nodes& nodes);
  void AddNodes(vtkColorTransferFunction* f, Nodes& nodes);
  const PieceFit& Fit(std::size_t k) const;
  void IntegrateRange(const PieceFit& f, double sa, double sz, double xa, double xz,
    double& depth, glm::dvec3& color) const;
  void IntegratePiece(const Piece& p, double& depth, glm::dvec3& color) const;
  glm::dvec3 Emission(const Piece& p, double lo, double hi, double depthLo, double depthIn,
    int level) const;

  vtkColorTransferFunction* Color = nullptr;
  vtkPiecewiseFunction* Gray = nullptr;
  vtkPiecewiseFunction* Opacity = nullptr;
  int Convention = 0;
  double InvUnit = 1.0;
  Nodes ColorNodes;
  Nodes OpacityNodes;
  bool ColorSpaceLinear = true;   // RGB (or gray), linear scale, not discretized
  bool OpacityScaleLinear = true; // not log scale
  std::vector<double> Breaks;     // sorted, unique, finite
  mutable std::vector<PieceFit> Fits; // Breaks.size() + 1 pieces
};

//------------------------------------------------------------------------------
bool TransferModel::Build(vtkVolumeProperty* property, int convention)
{
  if (!property)
  {
    return false;
  }
  this->Convention = convention;
  if (property->GetColorChannels(0) == 1)
  {
    this->Gray = property->GetGrayTransferFunction(0);
  }
  else
  {
    this->Color = property->GetRGBTransferFunction(0);
  }
  this->Opacity = property->GetScalarOpacity(0);
  const double unit = property->GetScalarOpacityUnitDistance(0);
  this->InvUnit = (unit > 0.0 && std::isfinite(unit)) ? 1.0 / unit : 1.0;

  this->Breaks.clear();
  if (this->Gray)
  {
    this->AddNodes(this->Gray, this->ColorNodes);
    this->ColorSpaceLinear = !this->Gray->GetUseLogScale();
  }
  else if (this->Color)
  {
    this->AddNodes(this->Color, this->ColorNodes);
    auto* discretizable = vtkDiscretizableColorTransferFunction::SafeDownCast(this->Color);
    this->ColorSpaceLinear = this->Color->GetColorSpace() == VTK_CTF_RGB &&
      this->Color->GetScale() == VTK_CTF_LINEAR &&
      !(discretizable && discretizable->GetDiscretize());
  }
  if (this->Opacity)
  {
    this->AddNodes(this->Opacity, this->OpacityNodes);
    this->OpacityScaleLinear = !this->Opacity->GetUseLogScale();
  }
  std::vector<double>& b = this->Breaks;
  b.erase(std::remove_if(b.begin(), b.end(), [](double x) { return !std::isfinite(x); }), b.end());
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  this->Fits.assign(b.size() + 1, PieceFit());
  return true;
}

//------------------------------------------------------------------------------
// Every node is a break, and so is the midpoint of an interval where it is a
// kink (midpoint other than 0.5) or a step (sharpness > 0.99).
void TransferModel::AddNodes(vtkPiecewiseFunction* f, Nodes& nodes)
{
  const int n = f->GetSize();
  for (int i = 0; i < n; ++i)
  {
    double v[4], w[4];
    f->GetNodeValue(i, v);
    nodes.X.push_back(v[0]);
    nodes.Sharpness.push_back(v[3]);
    this->Breaks.push_back(v[0]);
    if (i + 1 < n && (v[2] != 0.5 || v[3] > 0.99))
    {
      f->GetNodeValue(i + 1, w);
      this->Breaks.push_back(v[0] + v[2] * (w[0] - v[0]));
    }
  }
}

void TransferModel::AddNodes(vtkColorTransferFunction* f, Nodes& nodes)
{
  const int n = f->GetSize();
  for (int i = 0; i < n; ++i)
  {
    double v[6], w[6];
    f->GetNodeValue(i, v);
    nodes.X.push_back(v[0]);
    nodes.Sharpness.push_back(v[5]);
    this->Breaks.push_back(v[0]);
    if (i + 1 < n && (v[4] != 0.5 || v[5] > 0.99))
    {
      f->GetNodeValue(i + 1, w);
      this->Breaks.push_back(v[0] + v[4] * (w[0] - v[0]));
    }
  }
}

//------------------------------------------------------------------------------
// Piece k lies between Breaks[k - 1] and Breaks[k].  It is sampled at two
// interior points (never at a node, where a step or a duplicate node would
// give the other side's value), and the linear fit is checked at a third.
const TransferModel::PieceFit& TransferModel::Fit(std::size_t k) const
{
  PieceFit& f = this->Fits[k];
  if (f.Ready)
  {
    return f;
  }
  f.Ready = true;
  const std::vector<double>& b = this->Breaks;
  const bool hasLo = k > 0;
  const bool hasHi = k < b.size();
  double check = 0.6;
  if (hasLo && hasHi)
  {
    const double w = b[k] - b[k - 1];
    f.S0 = b[k - 1] + 0.25 * w;
    f.S1 = b[k - 1] + 0.75 * w;
    check = b[k - 1] + 0.6 * w;
  }
  else if (hasLo)
  {
    const double w = 1.0 + std::abs(b[k - 1]);
    f.S0 = b[k - 1] + 0.25 * w;
    f.S1 = b[k - 1] + 0.5 * w;
    check = b[k - 1] + 0.4 * w;
  }
  else if (hasHi)
  {
    const double w = 1.0 + std::abs(b[k]);
    f.S0 = b[k] - 0.5 * w;
    f.S1 = b[k] - 0.25 * w;
    check = b[k] - 0.4 * w;
  }
  f.C0 = this->VtkColor(f.S0);
  f.C1 = this->VtkColor(f.S1);
  f.A0 = this->VtkOpacity(f.S0);
  f.A1 = this->VtkOpacity(f.S1);
  // The first piece lies below every node.
  const double lo = hasLo ? b[k - 1] : -std::numeric_limits<double>::max();
  f.ColorLinear = this->ColorSpaceLinear && this->ColorNodes.LinearFrom(lo);
  f.OpacityLinear = this->OpacityScaleLinear && this->OpacityNodes.LinearFrom(lo);
  if (f.ColorLinear)
  {
    const double tol = 1e-12 * (1.0 + std::max(MaxAbs(f.C0), MaxAbs(f.C1)));
    f.ColorLinear = MaxAbs(this->VtkColor(check) - this->FitColor(f, check)) <= tol;
  }
  if (f.OpacityLinear)
  {
    const double tol = 1e-12 * (1.0 + std::max(std::abs(f.A0), std::abs(f.A1)));
    f.OpacityLinear = std::abs(this->VtkOpacity(check) - this->FitOpacity(f, check)) <= tol;
  }
  if (f.OpacityLinear && hasLo && hasHi)
  {
    const double aLo = this->FitOpacity(f, b[k - 1]);
    const double aHi = this->FitOpacity(f, b[k]);
    for (double threshold : { 0.0, OpacityClampMax })
    {
      if ((threshold == 0.0 || this->Convention == 1) &&
        (aLo - threshold) * (aHi - threshold) < 0.0)
      {
        const double s = b[k - 1] + (threshold - aLo) / (aHi - aLo) * (b[k] - b[k - 1]);
        if (s > b[k - 1] && s < b[k])
        {
          f.Kinks[f.NumKinks++] = s;
        }
      }
    }
  }
  return f;
}

//------------------------------------------------------------------------------
void TransferModel::Integrate(double sf, double sb, double length, double rgba[4]) const
{
  rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0;
  if (!(length > 0.0) || !std::isfinite(length) || !std::isfinite(sf) || !std::isfinite(sb))
  {
    return;
  }
  if (sf == sb)
  {
    // Constant scalar: C = c (1 - exp(-tau L)) exactly.
    const double opacity =
      -std::expm1(-this->TauOf(this->Effective(this->VtkOpacity(sf))) * length);
    const glm::dvec3 c = this->VtkColor(sf) * opacity;
    rgba[0] = c.x;
    rgba[1] = c.y;
    rgba[2] = c.z;
    rgba[3] = opacity;
    return;
  }

  double depth = 0.0;
  glm::dvec3 color(0.0);
  const double ds = sb - sf;
  auto range = [&](double sa, double sz, double xa, double xz) {
    if (!(xz > xa) || depth > NegligibleDepth)
    {
      return;
    }
    const std::size_t k = static_cast<std::size_t>(
      std::upper_bound(this->Breaks.begin(), this->Breaks.end(), 0.5 * (sa + sz)) -
      this->Breaks.begin());
    const PieceFit& f = this->Fit(k);
    // Split at the opacity's kinks, in the order the ray meets them.
    double kinks[2];
    int nk = 0;
    for (int i = 0; i < f.NumKinks; ++i)
    {
      if (f.Kinks[i] > std::min(sa, sz) && f.Kinks[i] < std::max(sa, sz))
      {
        kinks[nk++] = f.Kinks[i];
      }
    }
    if (nk == 2 && (kinks[0] - kinks[1]) * (sz - sa) > 0.0)
    {
      std::swap(kinks[0], kinks[1]);
    }
    double s0 = sa;
    double x0 = xa;
    for (int i = 0; i < nk; ++i)
    {
      const double x = xa + (xz - xa) * ((kinks[i] - sa) / (sz - sa));
      this->IntegrateRange(f, s0, kinks[i], x0, x, depth, color);
      s0 = kinks[i];
      x0 = x;
    }
    this->IntegrateRange(f, s0, sz, x0, xz, depth, color);
  };

  double sPrev = sf;
  double xPrev = 0.0;
  if (ds > 0.0)
  {
    for (auto it = std::upper_bound(this->Breaks.begin(), this->Breaks.end(), sf);
         it != this->Breaks.end() && *it < sb && depth <= NegligibleDepth; ++it)
    {
      const double x = length * ((*it - sf) / ds);
      range(sPrev, *it, xPrev, x);
      sPrev = *it;
      xPrev = x;
    }
  }
  else
  {
    auto it = std::lower_bound(this->Breaks.begin(), this->Breaks.end(), sf);
    while (it != this->Breaks.begin() && depth <= NegligibleDepth)
    {
      --it;
      if (*it <= sb)
      {
        break;
      }
      const double x = length * ((*it - sf) / ds);
      range(sPrev, *it, xPrev, x);
      sPrev = *it;
      xPrev = x;
    }
  }
  range(sPrev, sb, xPrev, length);

  rgba[0] = color.x;
  rgba[1] = color.y;
  rgba[2] = color.z;
  rgba[3] = -std::expm1(-depth);
}

//------------------------------------------------------------------------------
// The part of a segment from scalar sa at distance xa to sz at xz, inside one
// piece and on one side of its kinks.
void TransferModel::IntegrateRange(const PieceFit& f, double sa, double sz, double xa, double xz,
  double& depth, glm::dvec3& color) const
{
  if (!(xz > xa) || depth > NegligibleDepth)
  {
    return;
  }
  Piece p;
  p.Model = this;
  p.Len = xz - xa;
  p.ColorLinear = f.ColorLinear;
  p.OpacityLinear = f.OpacityLinear;
  p.S0 = sa;
  p.S1 = sz;
  p.C0 = this->FitColor(f, sa);
  p.C1 = this->FitColor(f, sz);
  p.A0 = this->Effective(this->FitOpacity(f, sa));
  p.A1 = this->Effective(this->FitOpacity(f, sz));
  p.W0 = Transparency(p.A0);
  p.W1 = Transparency(p.A1);
  this->IntegratePiece(p, depth, color);
}

//------------------------------------------------------------------------------
// Adds the piece's premultiplied colour, attenuated by the depth in front of
// it, and its optical depth.
void TransferModel::IntegratePiece(const Piece& p, double& depth, glm::dvec3& color) const
{
  const double total = p.Depth(0.0, p.Len);
  const double peak = std::max(p.Tau(0.0), p.Tau(p.Len)) * p.Len;
  const double estimate = std::max(total, peak);
  if (!(estimate >= 0.0))
  {
    return; // NaN from the transfer function: transparent
  }
  // Intervals of depth <= MaxIntervalDepth (exactly so where tau is linear).
  const double count = std::min(std::max(std::ceil(estimate / MaxIntervalDepth), 1.0), 1e9);
  const auto n = static_cast<std::int64_t>(count);
  const double h = p.Len / count;
  for (std::int64_t i = 0; i < n && depth <= NegligibleDepth; ++i)
  {
    const double lo = static_cast<double>(i) * h;
    const double hi = i + 1 == n ? p.Len : static_cast<double>(i + 1) * h;
    const double sub = p.Depth(lo, hi);
    color += this->Emission(p, lo, hi, depth, sub, 0);
    depth += sub;
  }
}

//------------------------------------------------------------------------------
// int_lo^hi c tau exp(-depth) dx, with depthLo the depth at lo and depthIn
// the depth of [lo, hi]: 8- and 16-point Gauss-Legendre, halving until they
// agree.
glm::dvec3 TransferModel::Emission(
  const Piece& p, double lo, double hi, double depthLo, double depthIn, int level) const
{
  if (depthLo > NegligibleDepth)
  {
    return glm::dvec3(0.0);
  }
  const double w = hi - lo;
  bool accept = depthIn <= MaxIntervalDepth || level >= MaxLevel;
  if (accept && !p.OpacityLinear && level < MaxLevel)
  {
    // Non-linear functions: the depths inside come from one Gauss rule, so
    // tau must be resolved on the whole interval.
    bool smooth = false;
    p.TauRule(lo, hi, &smooth);
    accept = smooth;
  }
  if (accept)
  {
    const GaussLegendre<8>& gauss8 = Gauss8();
    const GaussLegendre<16>& gauss16 = Gauss16();
    glm::dvec3 g8(0.0);
    glm::dvec3 g16(0.0);
    auto integrand = [&](double x) {
      return p.Color(x) * (p.Tau(x) * std::exp(-(depthLo + p.ResolvedDepth(lo, x))));
    };
    for (int k = 0; k < 8; ++k)
    {
      g8 += gauss8.W[k] * integrand(lo + w * gauss8.X[k]);
    }
    for (int k = 0; k < 16; ++k)
    {
      g16 += gauss16.W[k] * integrand(lo + w * gauss16.X[k]);
    }
    g8 *= w;
    g16 *= w;
    if (level >= MaxLevel ||
      MaxAbs(g16 - g8) <= RelativeTolerance * MaxAbs(g16) + AbsoluteTolerance)
    {
      return g16;
    }
  }
  const double mid = lo + 0.5 * w;
  const double left = p.Depth(lo, mid);
  const double right = p.Depth(mid, hi);
  return this->Emission(p, lo, mid, depthLo, left, level + 1) +
    this->Emission(p, mid, hi, depthLo + left, right, level + 1);
}

//------------------------------------------------------------------------------
bool LexLess(const glm::dvec3& a, const glm::dvec3& b)
{
  if (a.x != b.x)
  {
    return a.x < b.x;
  }
  if (a.y != b.y)
  {
    return a.y < b.y;
  }
  return a.z < b.z;
}

// For a ray lying in a face's plane: whether it is inside once moved by
// eps tie1 + eps^2 tie2, then eps^3 (1, eps, eps^2), eps -> 0+ (simulation
// of simplicity).  One shift for all faces keeps the decisions those of a
// real line, so a ray along a face or an edge is counted in exactly one of
// the tets around it.  With MatchMapperRounding, tie1 and tie2 are the
// walk's rayE1 and rayE2 (vtkTetSideTests.glsl), along which its exact ties
// move the ray's origin; else they are 0.
bool PerturbedInside(
  const glm::dvec3& inwardNormal, const glm::dvec3& tie1, const glm::dvec3& tie2)
{
  for (const glm::dvec3* tie : { &tie1, &tie2 })
  {
    const double side = glm::dot(inwardNormal, *tie);
    if (side != 0.0)
    {
      return side > 0.0;
    }
  }
  if (inwardNormal.x != 0.0)
  {
    return inwardNormal.x > 0.0;
  }
  if (inwardNormal.y != 0.0)
  {
    return inwardNormal.y > 0.0;
  }
  return inwardNormal.z > 0.0;
}

struct Segment
{
  double TIn, TOut, SIn, SOut;
  // Shading: the segment's colour c(s) becomes c(s) A + B.
  glm::dvec3 A{ 1.0 };
  glm::dvec3 B{ 0.0 };
  bool operator<(const Segment& o) const
  {
    if (this->TIn != o.TIn)
    {
      return this->TIn < o.TIn;
    }
    if (this->TOut != o.TOut)
    {
      return this->TOut < o.TOut;
    }
    if (this->SIn != o.SIn)
    {
      return this->SIn < o.SIn;
    }
    return this->SOut < o.SOut;
  }
};

//------------------------------------------------------------------------------
// Blinn-Phong lighting with a tet's constant gradient as the normal (see the
// class documentation): the factors A and B of its segments.
struct ShadeModel
{
  struct Light
  {
    glm::dvec3 ToLight;
    glm::dvec3 Diffuse;  // Diffuse * intensity * colour
    glm::dvec3 Specular; // Specular * intensity * colour
  };
  bool On = false;
  bool TwoSided = true;
  double Ambient = 0.0;
  double Power = 1.0;
  double FlatBelow = 0.0; // a tet whose scalars differ by at most this is unlit
  std::vector<Light> Lights;

  void Build(vtkVolumeProperty* property, vtkLightCollection* lights, vtkCamera* camera,
    bool twoSided, double scalarScale)
  {
    this->TwoSided = twoSided;
    this->Ambient = property->GetAmbient(0);
    this->Power = property->GetSpecularPower(0);
    this->FlatBelow = 1e-4 * scalarScale;
    const double kd = property->GetDiffuse(0);
    const double ks = property->GetSpecular(0);
    this->Lights.clear();
    auto add = [&](const glm::dvec3& position, const glm::dvec3& focal, double intensity,
                 const glm::dvec3& diffuse, const glm::dvec3& specular) {
      const glm::dvec3 d = position - focal;
      if (glm::dot(d, d) > 0.0 && intensity != 0.0)
      {
        this->Lights.push_back(
          { glm::normalize(d), kd * intensity * diffuse, ks * intensity * specular });
      }
    };
    if (lights)
    {
      vtkCollectionSimpleIterator it;
      lights->InitTraversal(it);
      while (vtkLight* light = lights->GetNextLight(it))
      {
        if (!light->GetSwitch())
        {
          continue;
        }
        double p[3], f[3], dc[3], sc[3];
        light->GetTransformedPosition(p);
        light->GetTransformedFocalPoint(f);
        light->GetDiffuseColor(dc);
        light->GetSpecularColor(sc);
        add(glm::dvec3(p[0], p[1], p[2]), glm::dvec3(f[0], f[1], f[2]), light->GetIntensity(),
          glm::dvec3(dc[0], dc[1], dc[2]), glm::dvec3(sc[0], sc[1], sc[2]));
      }
    }
    if (this->Lights.empty() && !(lights && lights->GetNumberOfItems() > 0))
    {
      double p[3], f[3];
      camera->GetPosition(p);
      camera->GetFocalPoint(f);
      add(glm::dvec3(p[0], p[1], p[2]), glm::dvec3(f[0], f[1], f[2]), 1.0, glm::dvec3(1.0),
        glm::dvec3(1.0));
    }
    this->On = true;
  }

  // toEye: unit, from the segment toward the eye along the ray.
  void Factors(const glm::dvec3& gradient, double spread, const glm::dvec3& toEye, glm::dvec3& a,
    glm::dvec3& b) const
  {
    a = glm::dvec3(1.0);
    b = glm::dvec3(0.0);
    const double g = glm::length(gradient);
    if (!(spread > this->FlatBelow) || !(g > 0.0) || !std::isfinite(g))
    {
      return;
    }
    glm::dvec3 n = -gradient / g;
    if (this->TwoSided && glm::dot(n, toEye) < 0.0)
    {
      n = -n;
    }
    a = glm::dvec3(this->Ambient);
    for (const Light& l : this->Lights)
    {
      a += l.Diffuse * std::max(glm::dot(n, l.ToLight), 0.0);
      const glm::dvec3 h = l.ToLight + toEye;
      const double hl = glm::length(h);
      const double nh = hl > 0.0 ? std::max(glm::dot(n, h) / hl, 0.0) : 0.0;
      b += l.Specular * (nh > 0.0 ? std::pow(nh, this->Power) : 0.0);
    }
  }
};

// The scalar gradient of a tet (world points p, scalars s), and the spread
// of its scalars.
glm::dvec3 TetGradient(const glm::dvec3 p[4], const double s[4], double& spread)
{
  const glm::dvec3 e1 = p[1] - p[0];
  const glm::dvec3 e2 = p[2] - p[0];
  const glm::dvec3 e3 = p[3] - p[0];
  const double d1 = s[1] - s[0];
  const double d2 = s[2] - s[0];
  const double d3 = s[3] - s[0];
  spread = std::max(std::max(std::abs(d1), std::abs(d2)),
    std::max(std::abs(d3), std::max(std::abs(s[2] - s[1]), std::max(std::abs(s[3] - s[1]),
                                                             std::abs(s[3] - s[2])))));
  const double det = glm::dot(e1, glm::cross(e2, e3));
  return (d1 * glm::cross(e2, e3) + d2 * glm::cross(e3, e1) + d3 * glm::cross(e1, e2)) / det;
}

struct PixelBox
{
  std::uint32_t Tet;
  int I0, I1, J0, J1;
};

// True when the unstructured grid has 3D cells other than tetrahedra.
bool HasNonTetVolumeCells(vtkUnstructuredGrid* grid)
{
  // Each cell's type (vtkUnstructuredGrid::GetCellTypes(vtkCellTypes*) is
  // deprecated in VTK 9.2, and its replacement is not in 9.1).
  std::array<bool, 256> seen{};
  const vtkIdType numCells = grid->GetNumberOfCells();
  for (vtkIdType i = 0; i < numCells; ++i)
  {
    const int type = grid->GetCellType(i);
    if (type == VTK_TETRA || type < 0 || type > 255 || seen[type])
    {
      continue;
    }
    seen[type] = true;
    vtkSmartPointer<vtkCell> cell =
      vtkSmartPointer<vtkCell>::Take(vtkGenericCell::InstantiateCell(type));
    if (cell && cell->GetCellDimension() == 3)
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
// Render's stages.

// The screen box of each tet's part between the near and far planes, and
// the tets of each pixel as lists: pixel p's are candidates[offsets[p]] to
// candidates[offsets[p + 1] - 1].
std::vector<std::uint32_t> BinTetsByPixel(const std::vector<std::array<vtkIdType, 4>>& tets,
  const std::vector<glm::dvec4>& clip, int width, int height, double slack,
  std::vector<std::int64_t>& offsets)
{
  // Screen box of each tet's part between the near and far planes (clip
  // z + w >= 0 and w - z >= 0, where w > 0): its vertices there and its edges'
  // crossings of the planes bound it, so points behind the eye never project.
  std::vector<PixelBox> boxes;
  boxes.reserve(tets.size());
  offsets.assign(static_cast<std::size_t>(width) * height + 1, 0);
  for (std::size_t t = 0; t < tets.size(); ++t)
  {
    glm::dvec4 h[4];
    double fn[4], ff[4];
    for (int k = 0; k < 4; ++k)
    {
      h[k] = clip[tets[t][k]];
      fn[k] = h[k].z + h[k].w;
      ff[k] = h[k].w - h[k].z;
    }
    glm::dvec4 candidates[16];
    int nc = 0;
    for (int k = 0; k < 4; ++k)
    {
      if (fn[k] >= 0.0 && ff[k] >= 0.0)
      {
        candidates[nc++] = h[k];
      }
    }
    for (int a = 0; a < 4; ++a)
    {
      for (int b = a + 1; b < 4; ++b)
      {
        for (const double* f : { fn, ff })
        {
          if ((f[a] < 0.0 && f[b] > 0.0) || (f[a] > 0.0 && f[b] < 0.0))
          {
            candidates[nc++] = h[a] + (h[b] - h[a]) * (f[a] / (f[a] - f[b]));
          }
        }
      }
    }
    if (nc == 0)
    {
      continue; // entirely in front of the near or behind the far plane
    }
    double xmin = std::numeric_limits<double>::infinity();
    double xmax = -xmin;
    double ymin = xmin;
    double ymax = -xmin;
    bool whole = false;
    for (int k = 0; k < nc; ++k)
    {
      if (!(candidates[k].w > 0.0))
      {
        whole = true; // not a usual projection: fall back to every pixel
        break;
      }
      const double x = candidates[k].x / candidates[k].w;
      const double y = candidates[k].y / candidates[k].w;
      xmin = std::min(xmin, x);
      xmax = std::max(xmax, x);
      ymin = std::min(ymin, y);
      ymax = std::max(ymax, y);
    }
    PixelBox box{ static_cast<std::uint32_t>(t), 0, width - 1, 0, height - 1 };
    if (!whole)
    {
      // Pixel i's centre is at x = 2 (i + 0.5) / W - 1.
      auto first = [slack](double ndc, int n) {
        const double p = std::max(-1.0, (ndc + 1.0) * 0.5 * n - 0.5 - slack);
        return static_cast<int>(std::ceil(std::min(p, static_cast<double>(n))));
      };
      auto last = [slack](double ndc, int n) {
        const double p = std::min(static_cast<double>(n), (ndc + 1.0) * 0.5 * n - 0.5 + slack);
        return static_cast<int>(std::floor(std::max(p, -1.0)));
      };
      box.I0 = std::max(first(xmin, width), 0);
      box.I1 = std::min(last(xmax, width), width - 1);
      box.J0 = std::max(first(ymin, height), 0);
      box.J1 = std::min(last(ymax, height), height - 1);
      if (box.I0 > box.I1 || box.J0 > box.J1)
      {
        continue;
      }
    }
    boxes.push_back(box);
    for (int j = box.J0; j <= box.J1; ++j)
    {
      for (int i = box.I0; i <= box.I1; ++i)
      {
        ++offsets[static_cast<std::size_t>(j) * width + i + 1];
      }
    }
  }
  for (std::size_t k = 1; k < offsets.size(); ++k)
  {
    offsets[k] += offsets[k - 1];
  }
  std::vector<std::uint32_t> candidates(static_cast<std::size_t>(offsets.back()));
  {
    std::vector<std::int64_t> fill(offsets.begin(), offsets.end() - 1);
    for (const PixelBox& box : boxes)
    {
      for (int j = box.J0; j <= box.J1; ++j)
      {
        for (int i = box.I0; i <= box.I1; ++i)
        {
          candidates[fill[static_cast<std::size_t>(j) * width + i]++] = box.Tet;
        }
      }
    }
  }
  return candidates;
}

// The GPU mappers' pixel rays (vtkTetFrame::SetRayUniforms, tetPixelRay and
// tetSetRay in the shaders): in their normalized mesh frame, from the ray's
// affine forms in NDC rounded to float, evaluated in float; with the walk's
// tie-break directions rayE1 and rayE2.
class MapperRays
{
public:
  MapperRays(const glm::dmat4& normToClip, int width, int height)
    : Viewport(static_cast<float>(width), static_cast<float>(height))
  {
    auto maxAbs = [](const glm::dmat4& m) {
      double v = 0.0;
      for (int i = 0; i < 4; ++i)
      {
        v = std::max(v, MaxAbs(glm::dvec3(m[i])));
        v = std::max(v, std::abs(m[i][3]));
      }
      return v > 0.0 && std::isfinite(v) ? v : 1.0;
    };
    glm::dmat4 mvp = normToClip / maxAbs(normToClip);
    glm::dmat4 inverse = glm::inverse(mvp);
    inverse /= maxAbs(inverse);
    auto point = [&](double x, double y, double z) {
      const glm::dvec4 p = inverse * glm::dvec4(x, y, z, 1.0);
      return glm::dvec3(p) / p.w;
    };
    const glm::dvec3 near0 = point(0, 0, -1), far0 = point(0, 0, 1);
    const glm::dvec3 nearX = point(1, 0, -1) - near0, nearY = point(0, 1, -1) - near0;
    const glm::dvec3 dirX = point(1, 0, 1) - far0 - nearX, dirY = point(0, 1, 1) - far0 - nearY;
    this->Near = glm::mat3(glm::dmat3(near0, nearX, nearY));
    this->Dir = glm::mat3(glm::dmat3(far0 - near0, dirX, dirY));
  }

  void Ray(int i, int j, glm::dvec3& origin, glm::dvec3& direction, glm::dvec3& tie1,
    glm::dvec3& tie2) const
  {
    const glm::vec2 ndc =
      glm::vec2(static_cast<float>(i) + 0.5f, static_cast<float>(j) + 0.5f) / this->Viewport *
        2.0f -
      1.0f;
    const glm::vec3 o = this->Near * glm::vec3(1.0f, ndc);
    const glm::vec3 d = this->Dir * glm::vec3(1.0f, ndc);
    const glm::vec3 n = d * (1.0f / std::sqrt(glm::dot(d, d)));
    const glm::vec3 helper = std::abs(n.x) < 0.6f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 e1 = glm::normalize(glm::cross(n, helper));
    origin = glm::dvec3(o);
    direction = glm::dvec3(d);
    tie1 = glm::dvec3(e1);
    tie2 = glm::dvec3(glm::cross(n, e1));
  }

private:
  glm::mat3 Near, Dir;
  glm::vec2 Viewport;
};

// The part of the ray origin + t direction, t in [0, 1], inside the tet with
// vertices p: false if none; else [tIn, tOut], and per face f the ray's
// (unnormalized) barycentric val[f] + t slope[f] over den[f].
bool ClipRayToTet(const glm::dvec3 p[4], const glm::dvec3& origin, const glm::dvec3& direction,
  const glm::dvec3& tie1, const glm::dvec3& tie2, double& tIn, double& tOut, double val[4],
  double slope[4], double den[4])
{
  tIn = 0.0;
  tOut = 1.0;
  bool inside = true;
  for (int f = 0; f < 4 && inside; ++f)
  {
    // The face's plane from its vertices in lexicographic order, so
    // both tets sharing it compute it bit for bit alike and split the
    // ray at the same parameter.
    int v[3], n = 0;
    for (int k = 0; k < 4; ++k)
    {
      if (k != f)
      {
        v[n++] = k;
      }
    }
    if (LexLess(p[v[1]], p[v[0]]))
    {
      std::swap(v[0], v[1]);
    }
    if (LexLess(p[v[2]], p[v[1]]))
    {
      std::swap(v[1], v[2]);
    }
    if (LexLess(p[v[1]], p[v[0]]))
    {
      std::swap(v[0], v[1]);
    }
    const glm::dvec3 normal = glm::cross(p[v[1]] - p[v[0]], p[v[2]] - p[v[0]]);
    double d = glm::dot(normal, p[f] - p[v[0]]);
    double a = glm::dot(normal, origin - p[v[0]]);
    double b = glm::dot(normal, direction);
    const bool flipped = d < 0.0;
    if (flipped)
    {
      d = -d;
      a = -a;
      b = -b;
    }
    // Inside where a + t b >= 0.
    if (b > 0.0)
    {
      tIn = std::max(tIn, -a / b);
    }
    else if (b < 0.0)
    {
      tOut = std::min(tOut, -a / b);
    }
    else if (a < 0.0 || (a == 0.0 && !PerturbedInside(flipped ? -normal : normal, tie1, tie2)))
    {
      inside = false;
    }
    val[f] = a;
    slope[f] = b;
    den[f] = d;
  }
  return inside && tIn < tOut;
}

// A pixel's colour from its ray's segments (sorted here): the largest
// scalar's colour for maximum intensity, else composited front to back.
void CompositeSegments(std::vector<Segment>& segments, bool mip, bool shade,
  const TransferModel& model, double rayLength, double rgba[4])
{
  for (int k = 0; k < 4; ++k)
  {
    rgba[k] = 0.0;
  }
  if (mip)
  {
    double smax = -std::numeric_limits<double>::infinity();
    bool found = false;
    for (const Segment& s : segments)
    {
      for (double value : { s.SIn, s.SOut })
      {
        if (std::isfinite(value) && (!found || value > smax))
        {
          smax = value;
          found = true;
        }
      }
    }
    if (found)
    {
      const double a = model.VtkOpacity(smax);
      const glm::dvec3 c = model.VtkColor(smax) * a;
      rgba[0] = c.x;
      rgba[1] = c.y;
      rgba[2] = c.z;
      rgba[3] = a;
    }
  }
  else
  {
    std::sort(segments.begin(), segments.end());
    for (const Segment& s : segments)
    {
      if (rgba[3] >= 1.0)
      {
        break;
      }
      double seg[4];
      model.Integrate(s.SIn, s.SOut, (s.TOut - s.TIn) * rayLength, seg);
      for (int k = 0; k < 3 && shade; ++k)
      {
        seg[k] = std::min(s.A[k] * seg[k] + s.B[k] * seg[3], seg[3]);
      }
      const double remaining = 1.0 - rgba[3];
      rgba[0] += remaining * seg[0];
      rgba[1] += remaining * seg[1];
      rgba[2] += remaining * seg[2];
      rgba[3] += remaining * seg[3];
    }
  }
}
} // anonymous namespace

//------------------------------------------------------------------------------
vtkTetVolumeReference::vtkTetVolumeReference()
  : ScalarMode(VTK_SCALAR_MODE_DEFAULT)
  , BlendMode(vtkVolumeMapper::COMPOSITE_BLEND)
  , Output(vtkSmartPointer<vtkImageData>::New())
{
}

vtkTetVolumeReference::~vtkTetVolumeReference()
{
  this->SetScalarArrayName(nullptr);
}

//------------------------------------------------------------------------------
void vtkTetVolumeReference::IntegrateSegment(vtkVolumeProperty* property, int convention,
  double sf, double sb, double length, double rgba[4])
{
  rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0;
  if (convention != 0 && convention != 1)
  {
    vtkGenericWarningMacro("IntegrateSegment: opacity convention must be 0 or 1.");
    return;
  }
  TransferModel model;
  if (model.Build(property, convention))
  {
    model.Integrate(sf, sb, length, rgba);
  }
}

//------------------------------------------------------------------------------
void vtkTetVolumeReference::SetInputData(vtkDataSet* input)
{
  if (this->Input != input)
  {
    this->Input = input;
    this->Modified();
  }
}

vtkDataSet* vtkTetVolumeReference::GetInput()
{
  return this->Input;
}

void vtkTetVolumeReference::SetProperty(vtkVolumeProperty* property)
{
  if (this->Property != property)
  {
    this->Property = property;
    this->Modified();
  }
}

vtkVolumeProperty* vtkTetVolumeReference::GetProperty()
{
  return this->Property;
}

void vtkTetVolumeReference::SetCamera(vtkCamera* camera)
{
  if (this->Camera != camera)
  {
    this->Camera = camera;
    this->Modified();
  }
}

vtkCamera* vtkTetVolumeReference::GetCamera()
{
  return this->Camera;
}

void vtkTetVolumeReference::SetVolumeMatrix(vtkMatrix4x4* matrix)
{
  if (this->VolumeMatrix != matrix)
  {
    this->VolumeMatrix = matrix;
    this->Modified();
  }
}

vtkMatrix4x4* vtkTetVolumeReference::GetVolumeMatrix()
{
  return this->VolumeMatrix;
}

//------------------------------------------------------------------------------
void vtkTetVolumeReference::SetClippingPlanes(vtkPlaneCollection* planes)
{
  if (this->ClippingPlanes != planes)
  {
    this->ClippingPlanes = planes;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPlaneCollection* vtkTetVolumeReference::GetClippingPlanes()
{
  return this->ClippingPlanes;
}

void vtkTetVolumeReference::SetLights(vtkLightCollection* lights)
{
  if (this->Lights != lights)
  {
    this->Lights = lights;
    this->Modified();
  }
}

vtkLightCollection* vtkTetVolumeReference::GetLights()
{
  return this->Lights;
}

vtkImageData* vtkTetVolumeReference::GetOutput()
{
  return this->Output;
}

//------------------------------------------------------------------------------
int vtkTetVolumeReference::Render()
{
  this->LastRenderSegments = 0;
  this->Output->Initialize();

  vtkDataSet* input = this->Input;
  if (!input)
  {
    vtkErrorMacro("No input.");
    return 0;
  }
  if (input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input has no points.");
    return 0;
  }
  if (!this->Property)
  {
    vtkErrorMacro("No volume property.");
    return 0;
  }
  if (!this->Camera)
  {
    vtkErrorMacro("No camera.");
    return 0;
  }
  const int width = this->Size[0];
  const int height = this->Size[1];
  if (width <= 0 || height <= 0)
  {
    vtkErrorMacro("Bad image size " << width << " x " << height << ".");
    return 0;
  }
  const bool mip = this->BlendMode == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
  if (!mip && this->BlendMode != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    vtkErrorMacro("Unsupported blend mode " << this->BlendMode << ".");
    return 0;
  }

  // Scalars: find them on the input, so that the error says what is missing.
  bool usePoints = true;
  const char* name =
    (this->ScalarArrayName && *this->ScalarArrayName) ? this->ScalarArrayName : nullptr;
  auto lookup = [name](vtkDataSetAttributes* attributes) -> vtkDataArray* {
    return name ? attributes->GetArray(name) : attributes->GetScalars();
  };
  vtkDataArray* scalars = nullptr;
  switch (this->ScalarMode)
  {
    case VTK_SCALAR_MODE_DEFAULT:
      scalars = lookup(input->GetPointData());
      if (!scalars)
      {
        scalars = lookup(input->GetCellData());
        usePoints = false;
      }
      break;
    case VTK_SCALAR_MODE_USE_POINT_DATA:
    case VTK_SCALAR_MODE_USE_POINT_FIELD_DATA:
      scalars = lookup(input->GetPointData());
      break;
    case VTK_SCALAR_MODE_USE_CELL_DATA:
    case VTK_SCALAR_MODE_USE_CELL_FIELD_DATA:
      scalars = lookup(input->GetCellData());
      usePoints = false;
      break;
    default:
      vtkErrorMacro("Unsupported scalar mode " << this->ScalarMode << ".");
      return 0;
  }
  if (!scalars || scalars->GetNumberOfComponents() < 1)
  {
    vtkErrorMacro("No scalars" << (name ? " named " : "") << (name ? name : "") << ".");
    return 0;
  }
  const int components = scalars->GetNumberOfComponents();
  if (components > 1 && this->VectorComponent >= components)
  {
    vtkErrorMacro("VectorComponent " << this->VectorComponent << " is out of range for "
                                     << components << " components.");
    return 0;
  }

  // Tetrahedra: split other 3D cells; the split keeps point and cell data.
  vtkSmartPointer<vtkUnstructuredGrid> grid = vtkUnstructuredGrid::SafeDownCast(input);
  if (!grid || HasNonTetVolumeCells(grid))
  {
    vtkNew<vtkDataSetTriangleFilter> split;
    split->SetInputData(input);
    split->TetrahedraOnlyOn();
    split->Update();
    grid = split->GetOutput();
    vtkDataSetAttributes* attributes = usePoints
      ? static_cast<vtkDataSetAttributes*>(grid->GetPointData())
      : static_cast<vtkDataSetAttributes*>(grid->GetCellData());
    scalars =
      scalars->GetName() ? attributes->GetArray(scalars->GetName()) : attributes->GetScalars();
    if (!scalars)
    {
      vtkErrorMacro("The scalars were lost splitting the cells into tetrahedra.");
      return 0;
    }
  }

  std::vector<double> values(static_cast<std::size_t>(scalars->GetNumberOfTuples()));
  {
    std::vector<double> tuple(static_cast<std::size_t>(components));
    for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
    {
      if (components == 1)
      {
        values[i] = scalars->GetComponent(i, 0);
      }
      else if (this->VectorComponent >= 0)
      {
        values[i] = scalars->GetComponent(i, this->VectorComponent);
      }
      else
      {
        scalars->GetTuple(i, tuple.data());
        double sum = 0.0;
        for (double v : tuple)
        {
          sum += v * v;
        }
        values[i] = std::sqrt(sum);
      }
    }
  }

  // Points in world coordinates, and in clip coordinates for the bounds.
  const glm::dmat4 volumeMatrix = vtkTetToGLM(this->VolumeMatrix);
  vtkMatrix4x4* projection =
    this->Camera->GetCompositeProjectionTransformMatrix(width / static_cast<double>(height), -1, 1);
  const glm::dmat4 worldToClip = vtkTetToGLM(projection);
  const glm::dmat4 clipToWorld = glm::inverse(worldToClip);
  const vtkIdType numPoints = grid->GetNumberOfPoints();
  std::vector<glm::dvec3> world(static_cast<std::size_t>(numPoints));
  std::vector<glm::dvec4> clip(static_cast<std::size_t>(numPoints));
  std::vector<glm::dvec3> data(static_cast<std::size_t>(numPoints));
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    double p[3];
    grid->GetPoint(i, p);
    data[i] = glm::dvec3(p[0], p[1], p[2]);
    glm::dvec4 h = volumeMatrix * glm::dvec4(p[0], p[1], p[2], 1.0);
    if (h.w != 1.0 && h.w != 0.0)
    {
      h /= h.w;
    }
    world[i] = glm::dvec3(h);
    clip[i] = worldToClip * glm::dvec4(world[i], 1.0);
  }

  // Non-degenerate tets.
  std::vector<std::array<vtkIdType, 4>> tets;
  std::vector<vtkIdType> tetCells;
  const vtkIdType numCells = grid->GetNumberOfCells();
  if (!usePoints && static_cast<vtkIdType>(values.size()) < numCells)
  {
    vtkErrorMacro("The cell scalars have fewer tuples than there are cells.");
    return 0;
  }
  if (usePoints && static_cast<vtkIdType>(values.size()) < numPoints)
  {
    vtkErrorMacro("The point scalars have fewer tuples than there are points.");
    return 0;
  }
  vtkIdType numInputTets = 0;
  glm::dvec3 lo(std::numeric_limits<double>::max());
  glm::dvec3 hi(-std::numeric_limits<double>::max());
  // Ghost cells belong to another piece or to none (as in vtkTetMesh).
  vtkUnsignedCharArray* ghosts = grid->GetCellGhostArray();
  const unsigned char ghostMask =
    vtkDataSetAttributes::DUPLICATECELL | vtkDataSetAttributes::HIDDENCELL;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA || (ghosts && (ghosts->GetValue(c) & ghostMask)))
    {
      continue;
    }
    vtkIdType npts = 0;
    const vtkIdType* ids = nullptr;
    grid->GetCellPoints(c, npts, ids);
    if (npts != 4)
    {
      continue;
    }
    ++numInputTets;
    {
      // The mappers' mesh bounds: the vertices of finite tets of non-zero volume.
      const glm::dvec3 q[4] = { data[ids[0]], data[ids[1]], data[ids[2]], data[ids[3]] };
      const double det = glm::dot(q[1] - q[0], glm::cross(q[2] - q[0], q[3] - q[0]));
      if (det != 0.0 && std::isfinite(det))
      {
        for (const glm::dvec3& v : q)
        {
          lo = glm::min(lo, v);
          hi = glm::max(hi, v);
        }
      }
    }
    const glm::dvec3 e1 = world[ids[1]] - world[ids[0]];
    const glm::dvec3 e2 = world[ids[2]] - world[ids[0]];
    const glm::dvec3 e3 = world[ids[3]] - world[ids[0]];
    const double volume6 = glm::dot(e1, glm::cross(e2, e3));
    double edge = std::max(glm::length(e1), std::max(glm::length(e2), glm::length(e3)));
    edge = std::max(edge, glm::length(world[ids[2]] - world[ids[1]]));
    edge = std::max(edge, glm::length(world[ids[3]] - world[ids[1]]));
    edge = std::max(edge, glm::length(world[ids[3]] - world[ids[2]]));
    // Skip flat (or non-finite) tets: they have no volume to integrate.
    if (!(std::abs(volume6) > 1e-12 * edge * edge * edge))
    {
      continue;
    }
    tets.push_back({ ids[0], ids[1], ids[2], ids[3] });
    tetCells.push_back(c);
  }
  if (numInputTets == 0)
  {
    vtkErrorMacro("The input has no tetrahedra (or 3D cells to split into them).");
    return 0;
  }
  if (tets.size() > std::numeric_limits<std::uint32_t>::max())
  {
    vtkErrorMacro("Too many tetrahedra.");
    return 0;
  }

  TransferModel model;
  model.Build(this->Property, this->OpacityConvention);

  // Shading: each tet's gradient and the spread of its scalars.
  ShadeModel shading;
  std::vector<glm::dvec4> gradients;
  if (this->Property->GetShade(0) && !mip && usePoints)
  {
    double scalarScale = 0.0;
    for (double v : values)
    {
      scalarScale = std::isfinite(v) ? std::max(scalarScale, std::abs(v)) : scalarScale;
    }
    shading.Build(this->Property, this->Lights, this->Camera, this->TwoSidedLighting, scalarScale);
    gradients.resize(tets.size());
    for (std::size_t t = 0; t < tets.size(); ++t)
    {
      const std::array<vtkIdType, 4>& ids = tets[t];
      const glm::dvec3 p[4] = { world[ids[0]], world[ids[1]], world[ids[2]], world[ids[3]] };
      const double sv[4] = { values[ids[0]], values[ids[1]], values[ids[2]], values[ids[3]] };
      double spread = 0.0;
      const glm::dvec3 g = TetGradient(p, sv, spread);
      gradients[t] = glm::dvec4(g, spread);
    }
  }

  // Each pixel's candidate tets: those whose screen box holds its centre.
  // With MatchMapperRounding, rays and tets in the mappers' normalized mesh
  // frame, (p - centre) / (half the largest extent) rounded to float
  // (vtkTetMeshBuffers), so that a ray within float rounding of a face's
  // plane falls on the side the mappers' ray does.
  std::unique_ptr<MapperRays> mapperRays;
  glm::dmat3 rayToWorld(1.0); // the linear part of the rays' frame -> world
  if (this->MatchMapperRounding && !tets.empty())
  {
    const glm::dvec3 center = 0.5 * (lo + hi);
    const double extent = MaxAbs(hi - lo);
    const double scale = extent > 0.0 && std::isfinite(extent) ? 0.5 * extent : 1.0;
    const glm::dmat4 normToData(
      scale, 0, 0, 0, 0, scale, 0, 0, 0, 0, scale, 0, center.x, center.y, center.z, 1);
    const glm::dmat4 normToClip = worldToClip * volumeMatrix * normToData;
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      const glm::dvec3 v = (data[i] - center) / scale;
      world[i] = std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)
        ? glm::dvec3(glm::vec3(v))
        : glm::dvec3(0.0);
      clip[i] = normToClip * glm::dvec4(world[i], 1.0);
    }
    rayToWorld = glm::dmat3(volumeMatrix * normToData);
    mapperRays.reset(new MapperRays(normToClip, width, height));
  }

  // Each pixel's candidate tets: those whose screen box holds its centre
  // (the mappers' float rays: within a thousandth of a pixel of it).
  std::vector<std::int64_t> offsets;
  const std::vector<std::uint32_t> candidates =
    BinTetsByPixel(tets, clip, width, height, mapperRays ? 1e-3 : 1e-7, offsets);

  this->Output->SetDimensions(width, height, 1);
  this->Output->SetOrigin(0.0, 0.0, 0.0);
  this->Output->SetSpacing(1.0, 1.0, 1.0);
  vtkNew<vtkFloatArray> rgbaArray;
  rgbaArray->SetName("RGBA");
  rgbaArray->SetNumberOfComponents(4);
  rgbaArray->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  float* out = rgbaArray->GetPointer(0);

  // Clipping planes (world): kept where dot(n, x) + d >= 0.
  std::vector<glm::dvec4> clipPlanes;
  if (this->ClippingPlanes)
  {
    for (int k = 0; k < this->ClippingPlanes->GetNumberOfItems(); ++k)
    {
      vtkPlane* plane = this->ClippingPlanes->GetItem(k);
      const glm::dvec3 n(plane->GetNormal()[0], plane->GetNormal()[1], plane->GetNormal()[2]);
      const glm::dvec3 o(plane->GetOrigin()[0], plane->GetOrigin()[1], plane->GetOrigin()[2]);
      clipPlanes.emplace_back(n, -glm::dot(n, o));
    }
  }

  std::vector<Segment> segments;
  vtkIdType segmentCount = 0;
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const std::size_t pixel = static_cast<std::size_t>(j) * width + i;
      glm::dvec3 origin, direction, tie1(0.0), tie2(0.0);
      if (mapperRays)
      {
        mapperRays->Ray(i, j, origin, direction, tie1, tie2);
      }
      else
      {
        const double x = 2.0 * (i + 0.5) / width - 1.0;
        const double y = 2.0 * (j + 0.5) / height - 1.0;
        const glm::dvec4 nearH = clipToWorld * glm::dvec4(x, y, -1.0, 1.0);
        const glm::dvec4 farH = clipToWorld * glm::dvec4(x, y, 1.0, 1.0);
        origin = glm::dvec3(nearH) / nearH.w;
        direction = glm::dvec3(farH) / farH.w - origin;
      }
      const double rayLength = glm::length(rayToWorld * direction);
      const glm::dvec3 toEye = -(rayToWorld * direction) / rayLength;

      segments.clear();
      // The kept part [keptIn, keptOut] of the ray: each plane's value is
      // linear along it, so each keeps a half-line of t.
      double keptIn = 0.0, keptOut = 1.0;
      for (const glm::dvec4& plane : clipPlanes)
      {
        const double a = glm::dot(glm::dvec3(plane), origin) + plane.w;
        const double b = glm::dot(glm::dvec3(plane), direction);
        if (b > 0.0)
        {
          keptIn = std::max(keptIn, -a / b);
        }
        else if (b < 0.0)
        {
          keptOut = std::min(keptOut, -a / b);
        }
        else if (a < 0.0)
        {
          keptOut = -1.0;
        }
      }
      const std::int64_t candidatesEnd = keptIn < keptOut ? offsets[pixel + 1] : offsets[pixel];
      for (std::int64_t c = offsets[pixel]; c < candidatesEnd; ++c)
      {
        const std::uint32_t t = candidates[c];
        const std::array<vtkIdType, 4>& ids = tets[t];
        const glm::dvec3 p[4] = { world[ids[0]], world[ids[1]], world[ids[2]], world[ids[3]] };
        double tIn, tOut, val[4], slope[4], den[4];
        if (!ClipRayToTet(p, origin, direction, tie1, tie2, tIn, tOut, val, slope, den))
        {
          continue;
        }
        // A ray that only touches a tet (through an edge or a vertex) gets a
        // segment of rounding length; maximum intensity would count its
        // scalar, where the mappers' walk, which decides such contacts by
        // its tie-break, never sees it.
        if (mapperRays && tOut - tIn <= PointContactLength)
        {
          continue;
        }
        tIn = std::max(tIn, keptIn);
        tOut = std::min(tOut, keptOut);
        if (!(tIn < tOut))
        {
          continue;
        }
        Segment s{ tIn, tOut, 0.0, 0.0 };
        if (usePoints)
        {
          for (int k = 0; k < 4; ++k)
          {
            const double value = values[ids[k]];
            s.SIn += value * ((val[k] + tIn * slope[k]) / den[k]);
            s.SOut += value * ((val[k] + tOut * slope[k]) / den[k]);
          }
        }
        else
        {
          s.SIn = s.SOut = values[tetCells[t]];
        }
        if (shading.On)
        {
          shading.Factors(glm::dvec3(gradients[t]), gradients[t].w, toEye, s.A, s.B);
        }
        segments.push_back(s);
      }
      segmentCount += static_cast<vtkIdType>(segments.size());

      double rgba[4];
      CompositeSegments(segments, mip, shading.On, model, rayLength, rgba);
      for (int k = 0; k < 4; ++k)
      {
        out[4 * pixel + k] = static_cast<float>(rgba[k]);
      }
    }
  }
  this->Output->GetPointData()->SetScalars(rgbaArray);
  this->LastRenderSegments = segmentCount;
  return 1;
}

//------------------------------------------------------------------------------
void vtkTetVolumeReference::CompositeOverBackground(
  vtkImageData* premultipliedRGBA, const double background[3], vtkImageData* rgbUnsignedChar)
{
  if (!premultipliedRGBA || !background || !rgbUnsignedChar)
  {
    vtkGenericWarningMacro("CompositeOverBackground: null argument.");
    return;
  }
  vtkSmartPointer<vtkDataArray> in = premultipliedRGBA->GetPointData()->GetScalars();
  if (!in || in->GetNumberOfComponents() != 4)
  {
    vtkGenericWarningMacro("CompositeOverBackground: the input needs 4-component scalars.");
    return;
  }
  if (rgbUnsignedChar != premultipliedRGBA)
  {
    rgbUnsignedChar->Initialize();
    rgbUnsignedChar->CopyStructure(premultipliedRGBA);
  }
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("RGB");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(in->GetNumberOfTuples());
  for (vtkIdType i = 0; i < in->GetNumberOfTuples(); ++i)
  {
    double v[4];
    in->GetTuple(i, v);
    for (int k = 0; k < 3; ++k)
    {
      double c = v[k] + (1.0 - v[3]) * background[k];
      c = std::isfinite(c) ? std::min(std::max(c, 0.0), 1.0) : 0.0;
      rgb->SetTypedComponent(i, k, static_cast<unsigned char>(std::lround(c * 255.0)));
    }
  }
  rgbUnsignedChar->GetPointData()->SetScalars(rgb);
}

//------------------------------------------------------------------------------
void vtkTetVolumeReference::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Input: " << this->Input.Get() << "\n";
  os << indent << "ScalarArrayName: " << (this->ScalarArrayName ? this->ScalarArrayName : "(none)")
     << "\n";
  os << indent << "ScalarMode: " << this->ScalarMode << "\n";
  os << indent << "VectorComponent: " << this->VectorComponent << "\n";
  os << indent << "Property: " << this->Property.Get() << "\n";
  os << indent << "Camera: " << this->Camera.Get() << "\n";
  os << indent << "VolumeMatrix: " << this->VolumeMatrix.Get() << "\n";
  os << indent << "ClippingPlanes: " << this->ClippingPlanes.Get() << "\n";
  os << indent << "Lights: " << this->Lights.Get() << "\n";
  os << indent << "TwoSidedLighting: " << this->TwoSidedLighting << "\n";
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "OpacityConvention: " << this->OpacityConvention << "\n";
  os << indent << "BlendMode: " << this->BlendMode << "\n";
  os << indent << "MatchMapperRounding: " << this->MatchMapperRounding << "\n";
  os << indent << "LastRenderSegments: " << this->LastRenderSegments << "\n";
}
