/**
 * @class   vtkTetVolumeReference
 * @brief   Exact CPU reference renderer for tetrahedral volumes.
 *
 * vtkTetVolumeReference renders a tetrahedral mesh with the
 * emission-absorption model of VTK's unstructured-grid mappers, evaluated in
 * double precision as exactly as the transfer function allows.  It is the
 * yardstick the GPU mappers' accuracy tests are judged against, so it shares
 * no code with them.
 *
 * Along a ray the scalar is linear inside each tet (point scalars) or
 * constant (cell scalars).  A segment on which the scalar goes linearly from
 * sf to sb over a world length L contributes the premultiplied colour
 * C = int_0^L c(s) tau(s) T(x) dx and the opacity 1 - T(L), with
 * T(x) = exp(-int_0^x tau).  The attenuation per world length is
 * tau = a(s) / u (OpacityConvention 0, VTK's unstructured-grid convention) or
 * tau = -ln(1 - min(a, 1 - 1e-6)) / u (OpacityConvention 1, as
 * vtkGPUVolumeRayCastMapper), with a the scalar opacity, c the colour of
 * component 0 of the vtkVolumeProperty and u its scalar opacity unit
 * distance.  The segment is split at every transfer-function node; the
 * optical depth is integrated in closed form and the emission by adaptive
 * Gauss-Legendre quadrature to about 1e-12.
 *
 * Render() needs no graphics context: for each tet, each pixel centre in
 * its screen bounding box is clipped exactly against the tet and the camera's
 * near and far planes, and each pixel composites its segments front to back
 * in order of entry.  This does not depend on the mesh's connectivity, so
 * non-convex meshes, holes and a camera inside the mesh need nothing special.
 *
 * Clipping planes (SetClippingPlanes) cut each ray's interval exactly.
 * Shading (vtkVolumeProperty::GetShade of component 0, composite blend,
 * point scalars) lights the emitted colour with the tet's constant scalar
 * gradient as the normal: c(s) becomes c(s) A + B along the whole segment,
 * with A = Ambient + sum Diffuse I_l D_l max(n.L_l, 0) and
 * B = sum Specular I_l S_l max(n.H_l, 0)^SpecularPower (Blinn-Phong; I_l,
 * D_l, S_l a light's intensity, diffuse and specular colours; L_l toward
 * it, H_l halfway between L_l and the eye along the ray; n = -grad s / |grad s|,
 * turned toward the eye with two-sided lighting), so the segment's
 * integral is A C + B (1 - T(L)), exactly; its colour is then clamped to
 * its opacity.  A tet whose four scalars differ by at most 1e-4 of the
 * largest scalar magnitude of the input is unlit (no trustworthy normal).
 * Lights are directional, along their transformed position to focal point.
 *
 * The output is premultiplied RGBA over transparent black, one float per
 * channel, row 0 at the bottom (as glReadPixels).  Gradient opacity and
 * multi-component transfer functions are not modelled.
 */

#ifndef vtkTetVolumeReference_h
#define vtkTetVolumeReference_h

#include "vtkObject.h"
#include "vtkRenderingTetVolumeModule.h" // For export macro
#include "vtkSmartPointer.h"             // For ivars

class vtkCamera;
class vtkDataSet;
class vtkImageData;
class vtkLightCollection;
class vtkMatrix4x4;
class vtkPlaneCollection;
class vtkVolumeProperty;

class VTKRENDERINGTETVOLUME_EXPORT vtkTetVolumeReference : public vtkObject
{
public:
  static vtkTetVolumeReference* New();
  vtkTypeMacro(vtkTetVolumeReference, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Premultiplied rgb and opacity of one segment of world length `length`
   * on which the scalar goes linearly from sf to sb, for component 0 of
   * `property` and the given opacity convention (0 or 1).  A segment with a
   * NaN or infinite scalar, or of zero length, is transparent.
   */
  static void IntegrateSegment(vtkVolumeProperty* property, int convention, double sf, double sb,
    double length, double rgba[4]);

  ///@{
  /**
   * The dataset to render.  Tetrahedra are used as they are; other 3D cells
   * are split with vtkDataSetTriangleFilter; 2D, 1D and 0D cells are ignored.
   */
  void SetInputData(vtkDataSet* input);
  vtkDataSet* GetInput();
  ///@}

  ///@{
  /**
   * The scalar array to render; nullptr (the default) means the active
   * scalars of the association ScalarMode selects.
   */
  vtkSetStringMacro(ScalarArrayName);
  vtkGetStringMacro(ScalarArrayName);
  ///@}

  ///@{
  /**
   * VTK_SCALAR_MODE_DEFAULT (point scalars if present, else cell scalars),
   * VTK_SCALAR_MODE_USE_POINT_DATA / USE_POINT_FIELD_DATA (point data) or
   * VTK_SCALAR_MODE_USE_CELL_DATA / USE_CELL_FIELD_DATA (cell data).
   */
  vtkSetMacro(ScalarMode, int);
  vtkGetMacro(ScalarMode, int);
  ///@}

  ///@{
  /**
   * The component of a multi-component array to render; -1 (the default)
   * means the magnitude.  Ignored for one-component arrays.
   */
  vtkSetMacro(VectorComponent, int);
  vtkGetMacro(VectorComponent, int);
  ///@}

  ///@{
  /**
   * The transfer functions (component 0 is used).
   */
  void SetProperty(vtkVolumeProperty* property);
  vtkVolumeProperty* GetProperty();
  ///@}

  ///@{
  /**
   * The camera, with its clipping range already set: only the part of each
   * ray between the near and the far plane is integrated.
   */
  void SetCamera(vtkCamera* camera);
  vtkCamera* GetCamera();
  ///@}

  ///@{
  /**
   * The data-to-world matrix (vtkVolume::GetMatrix()), read at each
   * Render(); nullptr, the default, is the identity.
   */
  void SetVolumeMatrix(vtkMatrix4x4* matrix);
  vtkMatrix4x4* GetVolumeMatrix();
  ///@}

  ///@{
  /**
   * Clipping planes in world coordinates, as vtkAbstractMapper's: only the
   * part of each ray on the side of every plane its normal points to (where
   * n . (x - origin) >= 0) is integrated.  nullptr (the default): none.
   * Read at each Render().
   */
  void SetClippingPlanes(vtkPlaneCollection* planes);
  vtkPlaneCollection* GetClippingPlanes();
  ///@}

  ///@{
  /**
   * The lights shading uses (see above), read at each Render() as they are
   * (render the renderer they come from once first, so that headlights and
   * camera lights follow its camera); nullptr or no switched-on light, the
   * default, means a white headlight of intensity 1, as a renderer creates.
   */
  void SetLights(vtkLightCollection* lights);
  vtkLightCollection* GetLights();
  ///@}

  ///@{
  /**
   * Whether the normal turns toward the eye (vtkRenderer::TwoSidedLighting,
   * on by default there and here).
   */
  vtkSetMacro(TwoSidedLighting, bool);
  vtkGetMacro(TwoSidedLighting, bool);
  vtkBooleanMacro(TwoSidedLighting, bool);
  ///@}

  ///@{
  /**
   * The image width and height in pixels (128 x 128 by default).
   */
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  ///@}

  ///@{
  /**
   * 0 (the default): tau = a / u.  1: tau = -ln(1 - a) / u.
   */
  vtkSetClampMacro(OpacityConvention, int, 0, 1);
  vtkGetMacro(OpacityConvention, int);
  ///@}

  ///@{
  /**
   * vtkVolumeMapper::COMPOSITE_BLEND (the default) or
   * vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND.  For the latter a pixel is
   * (c(smax) a(smax), a(smax)) with smax the largest scalar on its ray and a
   * the raw scalar opacity; pixels whose ray meets no tet stay 0.
   */
  vtkSetMacro(BlendMode, int);
  vtkGetMacro(BlendMode, int);
  ///@}

  ///@{
  /**
   * Off (the default): each pixel's ray is the exact one through its centre,
   * in double precision.  On: the ray and the vertices are those the GPU
   * mappers see, in their normalized mesh frame ((p - centre) / half the
   * largest extent of the tets' bounds, rounded to float), the ray from its
   * affine forms rounded to float and evaluated in float; and a ray lying
   * exactly in a face's plane is moved along the walk's tie-break directions
   * (vtkTetSideTests.glsl).  These rays are off the exact ones by float
   * rounding (about 1e-7 of the mesh's size), which no 8-bit pixel shows,
   * except where a ray runs within that distance of a plane of faces across
   * which the scalar jumps: there the reference's ray falls on the side the
   * mappers' ray does, as theirs is the picture being judged.  The
   * integration itself stays exact.
   */
  vtkSetMacro(MatchMapperRounding, bool);
  vtkGetMacro(MatchMapperRounding, bool);
  vtkBooleanMacro(MatchMapperRounding, bool);
  ///@}

  /**
   * Render the image.  Returns 1 on success, 0 (with an error, and an empty
   * output) when there is no input, no points, no scalars, no tetrahedra,
   * no property or no camera, or a setting is out of range.
   */
  int Render();

  /**
   * The last rendered image: Size[0] x Size[1] x 1 points, a 4-component
   * float array "RGBA" of premultiplied colour and opacity.
   */
  vtkImageData* GetOutput();

  /**
   * Composite a premultiplied RGBA image over an opaque background (rgb in
   * [0, 1]): out = C + (1 - A) * background, clamped and rounded to 0..255,
   * into a 3-component unsigned char image of the same structure.
   */
  static void CompositeOverBackground(
    vtkImageData* premultipliedRGBA, const double background[3], vtkImageData* rgbUnsignedChar);

  /**
   * The number of non-empty (pixel, tet) ray segments in the last Render().
   */
  vtkGetMacro(LastRenderSegments, vtkIdType);

protected:
  vtkTetVolumeReference();
  ~vtkTetVolumeReference() override;

  vtkSmartPointer<vtkDataSet> Input;
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkCamera> Camera;
  vtkSmartPointer<vtkMatrix4x4> VolumeMatrix;
  vtkSmartPointer<vtkPlaneCollection> ClippingPlanes;
  vtkSmartPointer<vtkLightCollection> Lights;
  bool TwoSidedLighting = true;
  char* ScalarArrayName = nullptr;
  int ScalarMode;
  int VectorComponent = -1;
  int Size[2] = { 128, 128 };
  int OpacityConvention = 0;
  int BlendMode;
  bool MatchMapperRounding = false;
  vtkIdType LastRenderSegments = 0;
  vtkSmartPointer<vtkImageData> Output;

private:
  vtkTetVolumeReference(const vtkTetVolumeReference&) = delete;
  void operator=(const vtkTetVolumeReference&) = delete;
};

#endif
