/**
 * @class   vtkTetMeshBuffers
 * @brief   A vtkTetMesh and its scalars on the GPU, in compact buffer textures.
 *
 * What each mapper reads (it asks for a layout):
 *  - tetPoints (RGBA32F): per point its coordinates in a normalized frame,
 *    (p - center) / scale, so float keeps its precision for meshes far from
 *    the origin or at extreme scales (1e30, 1e-30), and its scalar (0 for
 *    cell scalars): a vertex is one fetch;
 *  - tetScalars (R32F): per tet, for cell scalars only.  NaN and Inf
 *    scalars become a sentinel above 1e38 that the shaders treat as
 *    transparent;
 *  - WALK layout (ray casting): per tet the XOR of its four vertex ids and
 *    the neighbour across the face opposite each vertex, in ascending
 *    vertex-id order.  A ray that entered through a known face knows three
 *    vertices, so XOR gives the fourth.  The neighbour ids take the fewest
 *    bits that hold the tet count plus two (for -1 and -2), the XOR the
 *    fewest that hold a point id, and all five pack into one texel of
 *    tetNeighbors: 12 bytes per tet (RGB32I) where they fit in 96 bits (LOX
 *    post: 4 x 19 + 17), else 16 (RGBA32I) where they fit in 128 (the
 *    shaders get TET_TOPOLOGY_WORDS, TET_NEIGHBOR_BITS, TET_XOR_BITS), else
 *    tetXor (R32I) plus tetNeighbors (RGBA32I), 20 bytes;
 *  - VERTICES layout (cell projection): tetVertices, the positively oriented
 *    vertex ids of each tet: four ids of TET_VERTEX_BITS bits in 12 bytes
 *    (RGB32I) where they fit, else plain ids (RGBA32I);
 *  - BOUNDARY layout: tetBoundary (RGBA32I) per boundary face, (tet, a, b, c)
 *    with a b c counter-clockwise seen from outside.
 * Geometry and topology are uploaded when the mesh changes, the scalars
 * alone when only they change (new point scalars then reach the points
 * buffer by a GPU pass, vtkTetScalarMerge).
 */

#ifndef vtkTetMeshBuffers_h
#define vtkTetMeshBuffers_h

#include "vtkObject.h"
#include "vtkRenderingTetVolumeModule.h" // For export macro
#include "vtkSmartPointer.h"             // For ivars

#include <string> // For std::string
#include <vector> // For std::vector

class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTetBufferTexture;
class vtkTetMesh;
class vtkTetScalarMerge;
class vtkWindow;

class VTKRENDERINGTETVOLUME_EXPORT vtkTetMeshBuffers : public vtkObject
{
public:
  static vtkTetMeshBuffers* New();
  vtkTypeMacro(vtkTetMeshBuffers, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Layouts
  {
    WALK = 1,
    VERTICES = 2,
    BOUNDARY = 4
  };

  /** Value that stands for a NaN or infinite scalar on the GPU. */
  static constexpr float MissingScalar = 3.0e38f;

  /**
   * Upload what changed.  scalars has one value per mesh point, or per tet
   * when cellScalars; scalarsTime says when it last changed.  Returns false
   * with GetLastError() when the GL cannot hold the mesh.
   */
  bool Update(vtkOpenGLRenderWindow* context, vtkTetMesh* mesh, int layout,
    const std::vector<float>& scalars, bool cellScalars, vtkMTimeType scalarsTime);

  const char* GetLastError() const { return this->LastError.c_str(); }

  /** Bind every buffer and set the samplers (cell scalars are a define). */
  void Activate(vtkShaderProgram* program);
  void Deactivate();

  void ReleaseGraphicsResources(vtkWindow* window);

  /** Bytes of mesh structures (points, scalars, topology) on the GPU. */
  vtkIdType GetGPUMemoryBytes() const;

  ///@{
  /** The normalized frame: p_normalized = (p - Center) / Scale. */
  const double* GetCenter() const { return this->Center; }
  double GetScale() const { return this->Scale; }
  ///@}

  /** Preprocessor lines the shaders reading these buffers need. */
  std::string GetShaderDefines() const;

  /** Number of boundary faces uploaded. */
  vtkIdType GetNumberOfBoundaryFaces() const { return this->NumberOfBoundaryFaces; }

  /** Bytes the last Update() uploaded (0 when nothing changed). */
  vtkIdType GetLastUploadBytes() const { return this->LastUploadBytes; }

  ///@{
  /**
   * Whether new point scalars are merged into the points buffer on the GPU
   * (default) rather than uploaded with the points: off only for tests of
   * that fallback, which is what happens where the GPU pass fails.
   */
  static void SetGPUScalarMerge(bool enabled);
  static bool GetGPUScalarMerge();
  ///@}

  ///@{
  /**
   * Which packed layouts meshes get, for tests that each gives the same
   * picture: 2 (the default) the 12-byte ones where they fit, 1 at most the
   * 16-byte packed topology, 0 none (20-byte topology, plain vertex ids).
   * Takes effect at the next geometry upload.
   */
  static void SetCompactLayouts(int level);
  static int GetCompactLayouts();
  ///@}

  /** How often each part was uploaded, for tests of what gets re-uploaded. */
  int GetGeometryUploads() const { return this->GeometryUploads; }
  int GetScalarUploads() const { return this->ScalarUploads; }

protected:
  vtkTetMeshBuffers();
  ~vtkTetMeshBuffers() override;

  // pointScalars: the values for the points' w, or null (cell scalars).
  bool UploadGeometry(vtkOpenGLRenderWindow* context, vtkTetMesh* mesh, int layout,
    const std::vector<float>* pointScalars);
  bool UploadPoints(
    vtkOpenGLRenderWindow* context, vtkTetMesh* mesh, const std::vector<float>* pointScalars);
  // The layouts' buffers: WALK (tetNeighbors, tetXor), VERTICES
  // (tetVertices), BOUNDARY (tetBoundary); rgb32: 3-word texels exist.
  bool UploadTopology(vtkOpenGLRenderWindow* context, vtkTetMesh* mesh, bool rgb32);
  bool UploadVertexIds(vtkOpenGLRenderWindow* context, vtkTetMesh* mesh, bool rgb32);
  bool UploadBoundaryFaces(vtkOpenGLRenderWindow* context, vtkTetMesh* mesh);
  bool Fail(const char* what, vtkTetBufferTexture* buffer); // LastError, false
  bool UploadScalars(vtkOpenGLRenderWindow* context, vtkTetMesh* mesh,
    const std::vector<float>& values, bool cellScalars, bool geometryUploaded);

  vtkSmartPointer<vtkTetBufferTexture> Points;
  vtkSmartPointer<vtkTetBufferTexture> Scalars;
  vtkSmartPointer<vtkTetBufferTexture> TetXor;
  vtkSmartPointer<vtkTetBufferTexture> Neighbors;
  vtkSmartPointer<vtkTetBufferTexture> Vertices;
  vtkSmartPointer<vtkTetBufferTexture> Boundary;
  vtkSmartPointer<vtkTetScalarMerge> ScalarMerge;

  vtkTetMesh* LastMesh = nullptr;
  vtkMTimeType LastMeshTime = 0;
  int LastLayout = 0;
  vtkMTimeType LastScalarsTime = 0;
  bool CellScalars = false;
  int TopologyWords = 0; // 3 or 4 packed words per tet; 0: tetXor and plain neighbours
  int NeighborBits = 0;
  int XorBits = 0;
  int VertexBits = 0; // packed tetVertices; 0: plain ids
  vtkIdType NumberOfBoundaryFaces = 0;
  double Center[3] = { 0, 0, 0 };
  double Scale = 1.0;
  vtkIdType LastUploadBytes = 0;
  int GeometryUploads = 0;
  int ScalarUploads = 0;
  std::string LastError;

private:
  vtkTetMeshBuffers(const vtkTetMeshBuffers&) = delete;
  void operator=(const vtkTetMeshBuffers&) = delete;
};

#endif
