#include "vtkTetTransferFunction.h"

#include "vtkColorTransferFunction.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTetBufferTexture.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkTetTransferFunction);

namespace
{
// Above this the GPU table has no room; the mappers say so.
constexpr size_t MaximumNodes = 4096;
// Resampling density for functions that are not linear between their nodes.
constexpr int CurvedSamplesPerInterval = 32;
constexpr double MaximumOpacity = 1.0 - 1e-6;

double OpacityToAttenuation(double a, double unit, int convention)
{
  a = std::min(std::max(a, 0.0), 1.0);
  if (convention == vtkTetTransferFunction::GPU_RAY_CAST)
  {
    return -std::log(1.0 - std::min(a, MaximumOpacity)) / unit;
  }
  return a / unit;
}

bool IsLinearColor(vtkColorTransferFunction* f)
{
  if (f->GetColorSpace() != VTK_CTF_RGB)
  {
    return false;
  }
  double node[6];
  for (int i = 0; i < f->GetSize(); ++i)
  {
    f->GetNodeValue(i, node);
    if (node[4] != 0.5 || node[5] != 0.0)
    {
      return false;
    }
  }
  return true;
}

bool IsLinearOpacity(vtkPiecewiseFunction* f)
{
  double node[4];
  for (int i = 0; i < f->GetSize(); ++i)
  {
    f->GetNodeValue(i, node);
    if (node[2] != 0.5 || node[3] != 0.0)
    {
      return false;
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
vtkTetTransferFunction::vtkTetTransferFunction() = default;
vtkTetTransferFunction::~vtkTetTransferFunction() = default;

//------------------------------------------------------------------------------
bool vtkTetTransferFunction::Update(vtkVolumeProperty* property, int convention)
{
  if (!property)
  {
    this->LastError = "no volume property";
    return false;
  }
  if (property == this->LastProperty && property->GetMTime() == this->LastPropertyTime &&
    convention == this->LastConvention && this->LastError.empty())
  {
    return true;
  }
  this->LastError.clear();
  vtkColorTransferFunction* color = property->GetRGBTransferFunction(0);
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  if (!color || !opacity || opacity->GetSize() == 0)
  {
    this->LastError = "the volume property has no colour or scalar opacity function";
    return false;
  }
  const double unit = std::max(property->GetScalarOpacityUnitDistance(0), 1e-30);

  // Break points: every node of both functions.
  std::vector<double> s;
  double node[6];
  for (int i = 0; i < color->GetSize(); ++i)
  {
    color->GetNodeValue(i, node);
    s.push_back(node[0]);
  }
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    opacity->GetNodeValue(i, node);
    s.push_back(node[0]);
  }
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());

  if (s.size() > 1 && (!IsLinearColor(color) || !IsLinearOpacity(opacity)))
  {
    // Fewer samples per interval where the nodes would not fit otherwise:
    // ParaView's matplotlib presets have 256 nodes in Lab or Diverging space,
    // and between nodes that close the curve is nearly a line already.
    const size_t intervals = s.size() - 1;
    const int samples = static_cast<int>(std::min<size_t>(
      CurvedSamplesPerInterval, std::max<size_t>(1, (MaximumNodes - 1) / intervals)));
    std::vector<double> fine;
    for (size_t i = 0; i + 1 < s.size(); ++i)
    {
      for (int k = 0; k < samples; ++k)
      {
        fine.push_back(s[i] + (s[i + 1] - s[i]) * k / samples);
      }
    }
    fine.push_back(s.back());
    s.swap(fine);
  }

  auto attenuationAt = [&](double x) {
    return OpacityToAttenuation(opacity->GetValue(x), unit, convention);
  };
  if (convention == GPU_RAY_CAST && s.size() > 1)
  {
    // -ln(1 - a) is not linear in s: bisect each interval until the chord
    // is within 0.05 % of the curve at the midpoint.
    std::vector<double> refined{ s.front() };
    for (size_t i = 0; i + 1 < s.size(); ++i)
    {
      std::vector<std::pair<double, double>> stack{ { s[i], s[i + 1] } };
      std::vector<double> inner;
      while (!stack.empty())
      {
        auto [a, b] = stack.back();
        stack.pop_back();
        const double m = 0.5 * (a + b);
        const double chord = 0.5 * (attenuationAt(a) + attenuationAt(b));
        const double exact = attenuationAt(m);
        if (std::abs(chord - exact) > 5e-4 * std::max(exact, 1e-9 / unit) &&
          (b - a) > 1e-7 * (s.back() - s.front()) && refined.size() + inner.size() < MaximumNodes)
        {
          stack.push_back({ m, b });
          stack.push_back({ a, m });
        }
        else
        {
          inner.push_back(b);
        }
      }
      refined.insert(refined.end(), inner.begin(), inner.end());
    }
    s.swap(refined);
  }
  if (s.size() > MaximumNodes)
  {
    this->LastError = "the transfer function has more than 4096 nodes";
    return false;
  }

  const size_t n = s.size();
  this->Scalar = s;
  this->Color.resize(3 * n);
  this->Attenuation.resize(n);
  this->Opacity.resize(n);
  this->MaximumAttenuation = 0.0;
  for (size_t i = 0; i < n; ++i)
  {
    color->GetColor(s[i], &this->Color[3 * i]);
    this->Opacity[i] = std::min(std::max(opacity->GetValue(s[i]), 0.0), 1.0);
    this->Attenuation[i] = OpacityToAttenuation(this->Opacity[i], unit, convention);
    this->MaximumAttenuation = std::max(this->MaximumAttenuation, this->Attenuation[i]);
  }
  this->ZeroOpacityOutside = !opacity->GetClamping();
  this->ZeroColorOutside = !color->GetClamping();

  this->Intervals.assign(n > 0 ? 12 * (n + 1) : 0, 0.0);
  for (size_t j = 0; n > 0 && j <= n; ++j)
  {
    double* v = &this->Intervals[12 * j];
    const bool outside = j == 0 || j == n;
    const size_t i0 = j == 0 ? 0 : j - 1;
    const size_t i1 = j == n ? n - 1 : j;
    v[0] = j == 0 ? -IntervalBound : s[i0];
    v[1] = j == n ? IntervalBound : s[i1];
    const bool zeroOpacity = outside && this->ZeroOpacityOutside;
    const bool zeroColor = outside && this->ZeroColorOutside;
    // Nodes that one float cannot tell apart get no slope: the GPU only
    // ever evaluates such an interval at its low end.
    const double span = s[i1] - s[i0];
    const bool flat = outside || !(static_cast<float>(s[i0]) < static_cast<float>(s[i1]));
    auto slope = [span, flat](double lo, double hi) { return flat ? 0.0 : (hi - lo) / span; };
    v[2] = zeroOpacity ? 0.0 : this->Attenuation[i0];
    v[3] = zeroOpacity ? 0.0 : slope(this->Attenuation[i0], this->Attenuation[i1]);
    for (int c = 0; c < 3; ++c)
    {
      v[4 + c] = zeroColor ? 0.0 : this->Color[3 * i0 + c];
      v[8 + c] = zeroColor ? 0.0 : slope(this->Color[3 * i0 + c], this->Color[3 * i1 + c]);
    }
    v[7] = zeroOpacity ? 0.0 : this->Opacity[i0];
    v[11] = zeroOpacity ? 0.0 : slope(this->Opacity[i0], this->Opacity[i1]);
  }
  this->Packed.assign(this->Intervals.begin(), this->Intervals.end());

  this->LastProperty = property;
  this->LastPropertyTime = property->GetMTime();
  this->LastConvention = convention;
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
void vtkTetTransferFunction::Evaluate(
  double s, double rgb[3], double* attenuation, double* opacity) const
{
  const size_t n = this->Scalar.size();
  rgb[0] = rgb[1] = rgb[2] = 0.0;
  *attenuation = *opacity = 0.0;
  if (n == 0 || std::isnan(s))
  {
    return;
  }
  const bool below = s < this->Scalar.front();
  const bool above = s > this->Scalar.back();
  size_t i0 = 0, i1 = 0;
  double w = 0.0;
  if (above)
  {
    i0 = i1 = n - 1;
  }
  else if (!below)
  {
    i1 = std::upper_bound(this->Scalar.begin(), this->Scalar.end(), s) - this->Scalar.begin();
    i1 = std::min(i1, n - 1);
    i0 = i1 > 0 ? i1 - 1 : 0;
    const double span = this->Scalar[i1] - this->Scalar[i0];
    w = span > 0.0 ? (s - this->Scalar[i0]) / span : 0.0;
  }
  const bool outside = below || above;
  if (!(outside && this->ZeroColorOutside))
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = (1.0 - w) * this->Color[3 * i0 + c] + w * this->Color[3 * i1 + c];
    }
  }
  if (!(outside && this->ZeroOpacityOutside))
  {
    *attenuation = (1.0 - w) * this->Attenuation[i0] + w * this->Attenuation[i1];
    *opacity = (1.0 - w) * this->Opacity[i0] + w * this->Opacity[i1];
  }
}

//------------------------------------------------------------------------------
bool vtkTetTransferFunction::Upload(vtkOpenGLRenderWindow* context)
{
  if (!this->IntervalBuffer)
  {
    this->IntervalBuffer = vtkSmartPointer<vtkTetBufferTexture>::New();
  }
  if (this->IntervalBufferTime != this->GetMTime() || !this->IntervalBuffer->IsReady(context))
  {
    if (!this->IntervalBuffer->Upload(
          context, this->Packed.data(), this->Packed.size() / 4, vtkTetBufferTexture::RGBA32F))
    {
      vtkErrorMacro(
        "Could not upload the transfer function: " << this->IntervalBuffer->GetLastError());
      return false;
    }
    this->IntervalBufferTime = this->GetMTime();
    this->UploadedIntervals = this->GetNumberOfIntervals();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkTetTransferFunction::Activate(vtkShaderProgram* program)
{
  this->IntervalBuffer->Activate();
  program->SetUniformi("tetTFIntervals", this->IntervalBuffer->GetTextureUnit());
  program->SetUniformi("tetTFIntervalCount", this->UploadedIntervals);
}

//------------------------------------------------------------------------------
void vtkTetTransferFunction::Deactivate()
{
  if (this->IntervalBuffer)
  {
    this->IntervalBuffer->Deactivate();
  }
}

//------------------------------------------------------------------------------
void vtkTetTransferFunction::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->IntervalBuffer)
  {
    this->IntervalBuffer->ReleaseGraphicsResources(window);
  }
  this->IntervalBufferTime = 0;
}

//------------------------------------------------------------------------------
void vtkTetTransferFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Nodes: " << this->Scalar.size() << "\n";
  os << indent << "MaximumAttenuation: " << this->MaximumAttenuation << "\n";
}
