// Shared helpers of the TetVolume C++ tests: the real datasets, their
// transfer functions, standard cameras, rendering with a mapper or with the
// exact CPU reference, and image error measures.
#ifndef TetVolumeTestUtilities_h
#define TetVolumeTestUtilities_h

#include "vtkSmartPointer.h"

#include <functional>
#include <string>
#include <vector>

class vtkActor;
class vtkCamera;
class vtkDataSet;
class vtkImageData;
class vtkMatrix4x4;
class vtkProp;
class vtkRenderer;
class vtkRenderWindow;
class vtkUnstructuredGrid;
class vtkUnstructuredGridVolumeMapper;
class vtkTetVolumeMapper;
class vtkVolumeProperty;

namespace tetvolume_test
{
/** The data folder from a test's "-D dir" argument (or the build's default). */
std::string DataDirectory(int argc, char* argv[]);

/**
 * A real dataset by name: "lox" (LOX post, velocity magnitude), "bluntfin"
 * (density), "spx", "post" (small/post.vtk), "tetra" (small/tetraMesh.vtk).
 * PLOT3D sets are split into tets.  Its active point scalars are set.
 */
vtkSmartPointer<vtkDataSet> LoadDataset(const std::string& dataDir, const std::string& name);

/**
 * The fixed transfer function of each dataset: a colour map plus a
 * multi-peak opacity whose interior nodes are not colour nodes.  With
 * opacityNodesOnColor, every opacity node is also a colour node (the case
 * VTK 9.1's partial pre-integration gets right).
 */
vtkSmartPointer<vtkVolumeProperty> MakeProperty(
  vtkDataSet* data, bool opacityNodesOnColor = false, double unitScale = 1.0);

enum CameraKind
{
  OBLIQUE = 0,  // perspective, from outside
  PARALLEL = 1, // parallel projection, oblique
  CLOSE_UP = 2  // perspective, near plane cutting the mesh
};
/** Set up a camera on a dataset's bounds. */
void SetCamera(vtkCamera* camera, vtkDataSet* data, int kind, double aspect = 1.0);

/** Render with a mapper on black; RGB unsigned char image w x h. */
vtkSmartPointer<vtkImageData> RenderWithMapper(vtkUnstructuredGridVolumeMapper* mapper,
  vtkDataSet* data, vtkVolumeProperty* property, int cameraKind, int w, int h,
  vtkRenderWindow* window = nullptr);

/** The exact CPU reference image of the same scene, RGB on black. */
vtkSmartPointer<vtkImageData> RenderReference(vtkDataSet* data, vtkVolumeProperty* property,
  int cameraKind, int w, int h, int convention = 0, int blendMode = 0);

/**
 * Render with a mapper on black with a given camera and volume matrix (may
 * be null), and an opaque prop in the scene if one is given.
 */
vtkSmartPointer<vtkImageData> RenderWithCamera(vtkUnstructuredGridVolumeMapper* mapper,
  vtkDataSet* data, vtkVolumeProperty* property, int size, vtkCamera* camera,
  vtkMatrix4x4* matrix, vtkProp* opaque = nullptr);

/** The exact CPU reference of RenderWithCamera's scene. */
vtkSmartPointer<vtkImageData> RenderReferenceWithCamera(vtkDataSet* data,
  vtkVolumeProperty* property, int size, vtkCamera* camera, vtkMatrix4x4* matrix);

/** A scene rendered by a mapper and by the exact reference. */
struct RenderedScene
{
  std::string Name;
  vtkSmartPointer<vtkImageData> Rendered;
  vtkSmartPointer<vtkImageData> Reference;
};

/**
 * Volumes under a model transform, size x size, each with a new mapper from
 * newMapper: LOX post rotated and scaled non-uniformly (oblique camera), and
 * mirrored ones, which turn the faces' winding on screen and the eye's side
 * of their planes round: post.vtk with the eye inside its large tets
 * (close-up), SPX in parallel projection, also with the near plane through it.
 */
std::vector<RenderedScene> RenderTransformedVolumes(const std::string& dataDir, int size,
  const std::function<vtkSmartPointer<vtkUnstructuredGridVolumeMapper>()>& newMapper);

struct ImageError
{
  double PSNR = 0.0;     // dB over RGB, 255 peak
  double MaxError = 0.0; // largest |difference| of any channel, 0..255
  double RMSE = 0.0;
};
/** Compare two RGB unsigned char images of the same size. */
ImageError CompareImages(vtkImageData* a, vtkImageData* b);

/**
 * The eight-viewport window both mappers' regression tests render (640x320):
 * 0 convex LOX post, 1 non-convex SPX, 2 a TetGen torus (a hole), 3 the
 * camera inside Blunt Fin, 4 an opaque sphere cutting LOX post, 5 maximum
 * intensity on SPX, 6 cell scalars on post.vtk, 7 LOX post in parallel
 * projection.  Rendered once on return.
 */
struct Gallery
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Renderers[8];
  vtkSmartPointer<vtkTetVolumeMapper> Mappers[8];
  vtkSmartPointer<vtkDataSet> Lox;
};
Gallery RenderGallery(
  const std::string& dataDir, const std::function<vtkSmartPointer<vtkTetVolumeMapper>()>& make);

/**
 * The gallery drawn again in each of vtkTetMeshBuffers' less compact layouts
 * (SetCompactLayouts 1, then 0), every mapper's buffers uploaded anew: the
 * same picture to the bit, and LOX post's mapper (viewport 0) holding
 * extraBytesPerTet[0], then [1], bytes per tet more.  Back to the compact
 * layouts on return.  Returns the number of failures.
 */
int CheckCompactLayouts(Gallery& g, const int extraBytesPerTet[2]);

/**
 * The bad-input cases both mappers handle alike (TetVolumeBadInputCases.cxx):
 * each renders the correct picture or reports exactly one clear error, with
 * a fresh mapper from `make` per case.  Returns the number of failures.
 */
int CheckBadInput(
  const std::string& dataDir, const std::function<vtkSmartPointer<vtkTetVolumeMapper>()>& make);

/**
 * A 7 x 6 x 5 point image (hexahedral cells, spacing 0.3, 0.35, 0.4) with
 * the point scalar "s" = sin(2x) + yz: non-tetrahedral cells to split.
 */
vtkSmartPointer<vtkImageData> MakeHexahedralBlock();

/** An opaque sphere (48 x 24 facets) as an actor, for opaque-geometry scenes. */
vtkSmartPointer<vtkActor> MakeSphereActor(const double center[3], double radius);

/**
 * A mapper's life in a scene (TetVolumeLifecycleCases.cxx): two windows,
 * resizing, removing and re-adding, releasing, a mapper moved between
 * windows, the camera inside, multisampled windows with opaque geometry;
 * each step against the exact reference, with mappers from `make`.  `more`
 * (may be empty) runs the mapper's own steps on window A's mapper midway;
 * its second argument renders window A and checks it.  Returns the number
 * of failures.
 */
int CheckLifecycle(const std::string& dataDir,
  const std::function<vtkSmartPointer<vtkTetVolumeMapper>()>& make,
  const std::function<int(vtkTetVolumeMapper*, const std::function<int(const char*)>&)>& more =
    nullptr);

/**
 * A 48-tet mesh whose visibility graph has cycles for an eye at the origin
 * (a pinwheel of annulus sectors coned to two apexes).
 */
vtkSmartPointer<vtkUnstructuredGrid> MakeCyclicMesh();

/** Errors and warnings a mapper reported, the last one's text. */
struct Counter
{
  int Errors = 0;
  int Warnings = 0;
  std::string Last;
};

/**
 * Render three frames (same view) of data with the TF and camera of tfData
 * at 96x96, counting the mapper's errors and warnings; a GL error left
 * pending counts as 100 errors.  The last frame goes to out if given.
 */
Counter RenderFrames(vtkUnstructuredGridVolumeMapper* mapper, vtkDataSet* data,
  vtkDataSet* tfData, vtkImageData* out = nullptr, int frames = 3);

/** 0 if exactly one error mentioning the text was reported, else 1 (and why). */
int ExpectOneError(const char* what, const Counter& c, const char* mentions);

/**
 * 0 if the image matches the exact reference of data (TF of tfData, oblique
 * camera, 96x96) within 50 dB and 16/255, and the reference shows something.
 */
int ExpectCorrect(const char* what, vtkDataSet* data, vtkDataSet* tfData, vtkImageData* image);

/** A deep copy as an unstructured grid. */
vtkSmartPointer<vtkUnstructuredGrid> Copy(vtkDataSet* data);

/** Write an image as PNG (for looking at failures). */
void WritePNG(vtkImageData* image, const std::string& path);

/** The -T folder (temporary output) from the arguments, or ".". */
std::string TempDirectory(int argc, char* argv[]);

/** The -V baseline file from the arguments, or "". */
std::string BaselinePath(int argc, char* argv[]);

/** The window's current image, RGB unsigned char. */
vtkSmartPointer<vtkImageData> GrabWindow(vtkRenderWindow* window);

/**
 * Compare a window's image with the test's reviewed baseline (-V): passes if
 * PSNR >= minPSNR and no channel is off by more than maxError.  The image
 * goes to the -T folder on failure, and when the baseline is missing (which
 * fails: a baseline must be looked at and committed by a person).
 */
bool MatchesBaseline(vtkRenderWindow* window, int argc, char* argv[], double minPSNR = 40.0,
  double maxError = 64.0);
}

#endif
