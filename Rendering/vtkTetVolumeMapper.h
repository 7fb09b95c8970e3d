/**
 * @class   vtkTetVolumeMapper
 * @brief   What both TetVolume mappers share: input, mesh, scalars,
 *          transfer function, GPU buffers and statistics.
 *
 * A vtkUnstructuredGridVolumeMapper that also takes any vtkDataSet on its
 * input (non-tetrahedral cells are split, see vtkTetMesh).  Render() brings
 * the shared state up to date, only where something changed (mesh by the
 * input's MTime, scalars by the array's, transfer function by the
 * property's), reports bad input once rather than every frame, and hands
 * over to the subclass's RenderVolume().
 *
 * Preparing a new mesh reports progress (ProgressEvent, GetProgress()).
 *
 * Interactive frames, as VTK's volume mappers do them: with
 * AutoAdjustSampleDistances on (the default), each frame's rays run at an
 * image sample distance chosen from the last frame's time and the volume's
 * allocated render time (the render window's desired update rate, which
 * VTK's interactor raises while the user drags and drops again for the
 * still render), between MinimumImageSampleDistance and
 * MaximumImageSampleDistance; with it off, at ImageSampleDistance.  Above 1
 * the rays run in a coarser image that is upsampled over the scene (see
 * vtkTetReducedImage); at 1 or less the frame is the full one, the same
 * picture to the bit as with the feature off (there is no supersampling).
 *
 * Scalars are chosen as VTK's mappers choose them (SetScalarMode,
 * SelectScalarArray); for multi-component arrays, the magnitude or one
 * component (SetVectorMode).  Cell scalars are constant per tet.  NaN and
 * infinite scalars are transparent.
 */

#ifndef vtkTetVolumeMapper_h
#define vtkTetVolumeMapper_h

#include "vtkRenderingTetVolumeModule.h" // For export macro
#include "vtkSmartPointer.h"             // For ivars
#include "vtkUnstructuredGridVolumeMapper.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string
#include <vector> // For std::vector

class vtkDataArray;
class vtkDataSet;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTetLighting;
class vtkTetMesh;
class vtkTetMeshBuffers;
class vtkTetOpaqueDepth;
class vtkTetPreIntegrationTable;
class vtkTetReducedImage;
class vtkTextureObject;
class vtkTetTransferFunction;

class VTKRENDERINGTETVOLUME_EXPORT vtkTetVolumeMapper : public vtkUnstructuredGridVolumeMapper
{
public:
  vtkTypeMacro(vtkTetVolumeMapper, vtkUnstructuredGridVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Any vtkDataSet is accepted; see vtkTetMesh for what happens to it. */
  void SetInputData(vtkDataSet* input) override;
  void SetInputData(vtkUnstructuredGridBase* input) override;
  ///@}

  enum VectorModes
  {
    MAGNITUDE = 0,
    COMPONENT = 1
  };

  ///@{
  /**
   * For multi-component scalars: the magnitude (default) or the component
   * VectorComponent.
   */
  vtkSetClampMacro(VectorMode, int, MAGNITUDE, COMPONENT);
  vtkGetMacro(VectorMode, int);
  void SetVectorModeToMagnitude() { this->SetVectorMode(MAGNITUDE); }
  void SetVectorModeToComponent() { this->SetVectorMode(COMPONENT); }
  vtkSetClampMacro(VectorComponent, int, 0, VTK_INT_MAX);
  vtkGetMacro(VectorComponent, int);
  ///@}

  enum OpacityConventions
  {
    UNSTRUCTURED_GRID_OPACITY = 0,
    GPU_RAY_CAST_OPACITY = 1
  };

  ///@{
  /**
   * How the TF opacity becomes an attenuation coefficient.
   * UnstructuredGrid (default): attenuation = opacity / unit distance, as in
   * vtkProjectedTetrahedraMapper and VTK's CPU unstructured mappers.
   * GPURayCast: the opacity accumulates over one unit distance, as in
   * vtkGPUVolumeRayCastMapper: attenuation = -ln(1 - opacity) / unit.
   */
  vtkSetClampMacro(OpacityConvention, int, UNSTRUCTURED_GRID_OPACITY, GPU_RAY_CAST_OPACITY);
  vtkGetMacro(OpacityConvention, int);
  void SetOpacityConventionToUnstructuredGrid()
  {
    this->SetOpacityConvention(UNSTRUCTURED_GRID_OPACITY);
  }
  void SetOpacityConventionToGPURayCast() { this->SetOpacityConvention(GPU_RAY_CAST_OPACITY); }
  ///@}

  ///@{
  /** Merge points with identical coordinates before finding neighbours. */
  vtkSetMacro(MergeDuplicatePoints, bool);
  vtkGetMacro(MergeDuplicatePoints, bool);
  vtkBooleanMacro(MergeDuplicatePoints, bool);
  ///@}

  ///@{
  /**
   * Sampling distance in the image plane, in pixels: 1 casts a ray per
   * pixel, 2 one per 2 x 2 pixels (the picture upsampled).  With
   * AutoAdjustSampleDistances on, the mapper sets it every frame.  Default
   * 1, clamped to [0.1, 100] as in VTK; below 1 it draws the full frame.
   */
  vtkSetClampMacro(ImageSampleDistance, float, 0.1f, 100.0f);
  vtkGetMacro(ImageSampleDistance, float);
  ///@}

  ///@{
  /**
   * The range AutoAdjustSampleDistances keeps the image sample distance in.
   * Defaults 1 and 10, clamped to [0.1, 100].
   */
  vtkSetClampMacro(MinimumImageSampleDistance, float, 0.1f, 100.0f);
  vtkGetMacro(MinimumImageSampleDistance, float);
  vtkSetClampMacro(MaximumImageSampleDistance, float, 0.1f, 100.0f);
  vtkGetMacro(MaximumImageSampleDistance, float);
  ///@}

  ///@{
  /**
   * Whether the image sample distance follows the volume's allocated render
   * time: scaled by the square root of the last frame's time over it (a
   * frame's cost grows with its pixels), changed only by more than 10%,
   * within [MinimumImageSampleDistance, MaximumImageSampleDistance].  A
   * still render's allocated time (VTK's default desired update rate of
   * 0.0001 frames per second) gives the minimum.  On by default.
   */
  vtkSetClampMacro(AutoAdjustSampleDistances, vtkTypeBool, 0, 1);
  vtkGetMacro(AutoAdjustSampleDistances, vtkTypeBool);
  vtkBooleanMacro(AutoAdjustSampleDistances, vtkTypeBool);
  ///@}

  /**
   * The image sample distance the last frame's rays ran at: 1 for a full
   * frame, else the viewport's width over the coarse image's.
   */
  vtkGetMacro(LastImageSampleDistance, double);

  /** Bytes of mesh structures this mapper holds on the GPU (for all windows). */
  vtkIdType GetGPUMemoryBytes();

  /** GPU bytes of mesh structures per tet (0 before the first render). */
  double GetGPUBytesPerTet();

  ///@{
  /** What the last frame did. */
  vtkGetMacro(LastTetsVisited, vtkIdType);
  vtkGetMacro(LastPasses, int);
  vtkGetMacro(LastFrameMilliseconds, double);
  vtkGetMacro(LastBytesUploaded, vtkIdType);
  /** Of LastFrameMilliseconds: mesh preparation, scalars and uploads. */
  vtkGetMacro(LastPrepareMilliseconds, double);
  ///@}

  ///@{
  /**
   * Whether to count the tets each frame visits (a small read-back of one
   * float per pixel).  On by default.
   */
  vtkSetMacro(CollectStatistics, bool);
  vtkGetMacro(CollectStatistics, bool);
  vtkBooleanMacro(CollectStatistics, bool);
  ///@}

  /** The last error about the input, empty if it renders. */
  const char* GetLastInputError() const { return this->LastInputError.c_str(); }

  /** The prepared mesh (valid after a render). */
  vtkTetMesh* GetMesh() const;

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkTetVolumeMapper();
  ~vtkTetVolumeMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  /** Draw the volume; the shared state is up to date when this is called. */
  virtual void RenderVolume(vtkRenderer* ren, vtkVolume* vol, vtkOpenGLRenderWindow* context) = 0;

  /** The buffer layout the subclass needs (vtkTetMeshBuffers::Layouts). */
  virtual int GetBufferLayout() const = 0;

  /** Bring mesh, scalars and transfer function up to date; false if nothing to draw. */
  bool PrepareInput(vtkVolume* vol);
  bool ExtractScalars(vtkDataSet* grid);

  /**
   * A shader's source composed for this mapper: the shader variant's
   * defines and `defines` reach every shader of the mapper (see
   * vtkTetGLUtilities::ComposeShader for the shared GLSL).
   */
  std::string ComposeShader(const char* source, const std::string& defines = "") const;

  /**
   * What the composed shaders depend on besides their source, as defines:
   * the buffers' (layouts, cell scalars) and TET_MAXIMUM_INTENSITY for that
   * blend mode.  Programs need rebuilding only when this changes.
   */
  std::string GetShaderVariant() const;

  /**
   * The clipping planes the shaders take (at most 6; Render() says once when
   * there are more).
   */
  int GetNumberOfClipPlanesUsed() const;

  /**
   * tetClipPlanes for tetClipInterval() (vtkTetClip.glsl): this frame's
   * planes in the buffers' normalized mesh frame (Render() computes them),
   * unit normals into the kept side.  Nothing without planes.
   */
  void SetClippingUniforms(vtkShaderProgram* program) const;
  /** ClipPlanes from the clipping planes (world) and `vol`'s matrix. */
  void ComputeClipPlanes(vtkVolume* vol);
  /** This frame's lighting (vtkTetLighting), up to date in RenderVolume(). */
  const vtkTetLighting& GetLighting() const { return *this->Lighting; }

  /** Say an input problem once (until the input changes), not every frame. */
  void ReportInputError(const std::string& message);

  /**
   * Say a problem of RenderVolume() (an error, or a warning) once, not every
   * frame, until a frame renders without one.
   */
  void ReportRenderProblem(const std::string& message, bool warning = false);

  /**
   * Forget the last problem unless this frame reported one: RenderVolume()
   * calls it at the end of a whole frame (one that returns early, e.g. for
   * an empty viewport, says nothing either way).
   */
  void ForgetRenderProblems();

  /** The renderer's tile and the size this frame's rays run at. */
  struct FrameViewport
  {
    int Width = 0; // the tile's
    int Height = 0;
    int OriginX = 0;
    int OriginY = 0;
    int RayWidth = 0; // the rays' image: the tile's, or less
    int RayHeight = 0;
    bool IsReduced() const
    {
      return this->RayWidth != this->Width || this->RayHeight != this->Height;
    }
    double GetAspect() const { return static_cast<double>(this->Width) / this->Height; }
  };
  FrameViewport GetFrameViewport(vtkRenderer* ren) const;

  /** This frame's image sample distance (see AutoAdjustSampleDistances). */
  void ChooseImageSampleDistance(vtkVolume* vol);

  /**
   * The opaque depth this frame's rays stop at: `depth` captures the tile's
   * (from the bound read framebuffer); a reduced frame gets it reduced.
   */
  vtkTextureObject* CaptureOpaqueDepth(
    vtkOpenGLRenderWindow* context, const FrameViewport& vp, vtkTetOpaqueDepth* depth);

  /**
   * Around the mapper's composite pass, with the mapper's framebuffers
   * bound as the scene had them: a full frame composites into the tile, a
   * reduced one into a coarse image that EndComposite() upsamples into it.
   */
  void BeginComposite(vtkOpenGLRenderWindow* context, const FrameViewport& vp);
  void EndComposite(vtkOpenGLRenderWindow* context, const FrameViewport& vp);

  vtkSmartPointer<vtkTetMesh> Mesh;
  vtkSmartPointer<vtkTetTransferFunction> TransferFunction;
  vtkSmartPointer<vtkTetPreIntegrationTable> Table;
  vtkSmartPointer<vtkTetMeshBuffers> Buffers;
  std::unique_ptr<vtkTetLighting> Lighting;

  int VectorMode = MAGNITUDE;
  int VectorComponent = 0;
  int OpacityConvention = UNSTRUCTURED_GRID_OPACITY;
  bool MergeDuplicatePoints = false;
  bool CollectStatistics = true;
  float ImageSampleDistance = 1.0f;
  float MinimumImageSampleDistance = 1.0f;
  float MaximumImageSampleDistance = 10.0f;
  vtkTypeBool AutoAdjustSampleDistances = 1;
  double LastImageSampleDistance = 1.0;
  double FrameSampleDistance = 1.0; // this frame's, for GetFrameViewport
  double LastDrawSeconds = 0.0;     // RenderVolume()'s time, at ImageSampleDistance
  vtkSmartPointer<vtkTetReducedImage> ReducedImage;

  // Scalars as uploaded, with what they were made from.
  std::vector<float> ScalarValues;
  bool CellScalars = false;
  double ScalarRange[2] = { 0, 0 };
  vtkDataArray* LastScalarArray = nullptr;
  vtkMTimeType LastScalarArrayTime = 0;
  std::string LastScalarSelection;
  vtkTimeStamp ScalarsUploadTime;

  vtkDataSet* LastInput = nullptr;
  vtkMTimeType LastGeometryTime = 0;
  vtkMTimeType LastDataTime = 0;
  bool LastMerge = false;
  bool MeshValid = false;
  std::string LastInputError;
  std::string LastRenderProblem;
  bool RenderProblemReported = false; // in this frame

  float ClipPlanes[6][4] = {}; // this frame's, for SetClippingUniforms()

  vtkIdType LastTetsVisited = 0;
  int LastPasses = 0;
  double LastFrameMilliseconds = 0.0;
  double LastPrepareMilliseconds = 0.0;
  vtkIdType LastBytesUploaded = 0;

private:
  vtkTetVolumeMapper(const vtkTetVolumeMapper&) = delete;
  void operator=(const vtkTetVolumeMapper&) = delete;
};

#endif
