#include "vtkTetPreIntegrationTable.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTetGLUtilities.h"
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
bool vtkTetPreIntegrationTable::Update(vtkOpenGLRenderWindow* context)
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
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkTetPreIntegrationTable::Activate(vtkShaderProgram* program)
{
  this->PsiTexture->Activate();
  program->SetUniformi("tetPsiTable", this->PsiTexture->GetTextureUnit());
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
}

//------------------------------------------------------------------------------
vtkIdType vtkTetPreIntegrationTable::GetGPUMemoryBytes() const
{
  return this->PsiTexture ? static_cast<vtkIdType>(N) * N * 4 : 0;
}

//------------------------------------------------------------------------------
void vtkTetPreIntegrationTable::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TableSize: " << N << "\n";
}
