#include "vtkTetPreIntegrationTable.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTetBufferTexture.h"
#include "vtkTetGLUtilities.h"
#include "vtkTetTransferFunction.h"
#include "vtkTextureObject.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkTetPreIntegrationTable);

namespace
{
constexpr int N = vtkTetPreIntegrationTable::TableSize;
const double GammaMax =
  vtkTetPreIntegrationTable::MaximumDepth / (1.0 + vtkTetPreIntegrationTable::MaximumDepth);

// 16-point Gauss-Legendre nodes and weights on [-1, 1] (positive half).
const double GLx[8] = { 0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
  0.6178762444026438, 0.7554044083550030, 0.8656312023878318, 0.9445750230732326,
  0.9894009349916499 };
const double GLw[8] = { 0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
  0.1495959888165767, 0.1246289712555339, 0.0951585116824928, 0.0622535239386479,
  0.0271524594117541 };

std::vector<float> BuildPsiTable()
{
  std::vector<float> table(static_cast<size_t>(N) * N);
  std::vector<double> depth(N);
  for (int i = 0; i < N; ++i)
  {
    const double gamma = GammaMax * i / (N - 1);
    depth[i] = gamma / (1.0 - gamma);
  }
  for (int j = 0; j < N; ++j)
  {
    for (int i = 0; i < N; ++i)
    {
      table[static_cast<size_t>(j) * N + i] =
        static_cast<float>(vtkTetPreIntegrationTable::Psi(depth[i], depth[j]));
    }
  }
  return table;
}

}

//------------------------------------------------------------------------------
vtkTetPreIntegrationTable::vtkTetPreIntegrationTable() = default;
vtkTetPreIntegrationTable::~vtkTetPreIntegrationTable() = default;

//------------------------------------------------------------------------------
double vtkTetPreIntegrationTable::Psi(double df, double db)
{
  // exp(-phi(u)) with phi(u) = df u + (db - df) u^2 / 2, increasing on [0, 1].
  // Sub-intervals of optical depth <= 16 keep 16-point Gauss-Legendre at
  // double precision.
  const int pieces = 1 + static_cast<int>(std::max(df, db) / 16.0);
  double sum = 0.0;
  for (int p = 0; p < pieces; ++p)
  {
    const double a = static_cast<double>(p) / pieces;
    const double h = 0.5 / pieces;
    const double mid = a + h;
    for (int k = 0; k < 8; ++k)
    {
      for (int sign = -1; sign <= 1; sign += 2)
      {
        const double u = mid + sign * h * GLx[k];
        sum += GLw[k] * h * std::exp(-(df * u + 0.5 * (db - df) * u * u));
      }
    }
  }
  return sum;
}

//------------------------------------------------------------------------------
const float* vtkTetPreIntegrationTable::GetPsiTable()
{
  static const std::vector<float> table = BuildPsiTable();
  return table.data();
}

//------------------------------------------------------------------------------
double vtkTetPreIntegrationTable::LookupPsi(double df, double db)
{
  // Exactly what GL_LINEAR does with texel centres at (i + 0.5) / N.
  const float* table = GetPsiTable();
  auto coordinate = [](double d, int& i0, double& w) {
    const double gamma = d / (1.0 + d);
    const double x = std::min(std::max(gamma / GammaMax * (N - 1), 0.0), N - 1.0);
    i0 = std::min(static_cast<int>(x), N - 2);
    w = x - i0;
  };
  int i, j;
  double wi, wj;
  coordinate(df, i, wi);
  coordinate(db, j, wj);
  const double v00 = table[static_cast<size_t>(j) * N + i];
  const double v10 = table[static_cast<size_t>(j) * N + i + 1];
  const double v01 = table[static_cast<size_t>(j + 1) * N + i];
  const double v11 = table[static_cast<size_t>(j + 1) * N + i + 1];
  return (1 - wj) * ((1 - wi) * v00 + wi * v10) + wj * ((1 - wi) * v01 + wi * v11);
}

//------------------------------------------------------------------------------
void vtkTetPreIntegrationTable::IntegrateSegment(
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
      const bool split = dmax > MaximumDepth;
      if (split)
      {
        const double f = MaximumDepth / dmax;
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
      const glm::dvec3 e = cu - cv * t + (cv - cu) * LookupPsi(du, dv);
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

//------------------------------------------------------------------------------
bool vtkTetPreIntegrationTable::Update(vtkOpenGLRenderWindow* context, vtkTetTransferFunction* tf)
{
  if (!this->PsiTexture || this->PsiTexture->GetContext() != context)
  {
    if (this->PsiTexture && this->PsiTexture->GetContext())
    {
      this->PsiTexture->ReleaseGraphicsResources(this->PsiTexture->GetContext());
      context->MakeCurrent();
    }
    this->PsiTexture = vtkTetGLUtilities::NewTexture(context, true);
    if (!this->PsiTexture->Create2DFromRaw(
          N, N, 1, VTK_FLOAT, const_cast<float*>(GetPsiTable())))
    {
      vtkErrorMacro("Could not create the pre-integration table texture.");
      this->PsiTexture = nullptr;
      return false;
    }
    this->IntervalsTime = 0;
  }
  if (!this->Intervals)
  {
    this->Intervals = vtkSmartPointer<vtkTetBufferTexture>::New();
  }
  if (this->IntervalsTime != tf->GetMTime() || !this->Intervals->IsReady(context))
  {
    const auto& packed = tf->GetPackedIntervals();
    if (!this->Intervals->Upload(
          context, packed.data(), packed.size() / 4, vtkTetBufferTexture::RGBA32F))
    {
      vtkErrorMacro("Could not upload the transfer function: " << this->Intervals->GetLastError());
      return false;
    }
    this->IntervalsTime = tf->GetMTime();
    this->NumberOfIntervals = tf->GetNumberOfIntervals();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkTetPreIntegrationTable::Activate(vtkShaderProgram* program)
{
  this->PsiTexture->Activate();
  this->Intervals->Activate();
  program->SetUniformi("tetPsiTable", this->PsiTexture->GetTextureUnit());
  program->SetUniformi("tetTFIntervals", this->Intervals->GetTextureUnit());
  program->SetUniformi("tetTFIntervalCount", this->NumberOfIntervals);
  program->SetUniformf("tetPsiScale", static_cast<float>((N - 1) / GammaMax));
  program->SetUniformf("tetPsiSize", static_cast<float>(N));
}

//------------------------------------------------------------------------------
void vtkTetPreIntegrationTable::Deactivate()
{
  if (this->PsiTexture)
  {
    this->PsiTexture->Deactivate();
  }
  if (this->Intervals)
  {
    this->Intervals->Deactivate();
  }
}

//------------------------------------------------------------------------------
void vtkTetPreIntegrationTable::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->PsiTexture &&
    (!this->PsiTexture->GetContext() || this->PsiTexture->GetContext() == window))
  {
    this->PsiTexture->ReleaseGraphicsResources(window);
    this->PsiTexture = nullptr;
  }
  if (this->Intervals)
  {
    this->Intervals->ReleaseGraphicsResources(window);
  }
  this->IntervalsTime = 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkTetPreIntegrationTable::GetGPUMemoryBytes() const
{
  vtkIdType bytes = this->PsiTexture ? static_cast<vtkIdType>(N) * N * 4 : 0;
  return bytes + (this->Intervals ? this->Intervals->GetBytes() : 0);
}

//------------------------------------------------------------------------------
void vtkTetPreIntegrationTable::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TableSize: " << N << "\n";
  os << indent << "NumberOfIntervals: " << this->NumberOfIntervals << "\n";
}
