// TetVolume: the constants the C++ side and the shaders must agree on, and
// the layout of the ray caster's per-pixel state texel, written once.  This
// file is both a C++ header and GLSL (only #define lines and comments):
// vtkTetGLUtilities::ComposeShader pastes it into every shader, and the
// C++ side includes it.  Private to the module.
#ifndef vtkTetSharedConstants_h
#define vtkTetSharedConstants_h

// The ray caster's state texel (RGBA32F, one per pixel), by channel:
// written by the walk pass, read by the entry, walk and tile-mask passes,
// cleared and read back by vtkGPUTetraRayCastMapper.
#define TET_STATE_RESUME 0     // ray parameter t beyond which the next entry pass looks
#define TET_STATE_MAX_SCALAR 1 // maximum intensity: the largest scalar met so far
#define TET_STATE_STEPS 2      // tets visited so far (the frame's statistics)
#define TET_STATE_DONE 3       // 1 once the ray is finished, else 0

// "No scalar yet" for maximum intensity, and "anywhere" for a ray parameter;
// the composite pass reads a value above TET_NO_SCALAR_BELOW as a scalar.
#define TET_NO_SCALAR (-3.0e38)
#define TET_NO_SCALAR_BELOW (-1.0e38)

// A scalar sentinel above this stands for NaN or Inf (vtkTetMeshBuffers
// writes MissingScalar).
#define TET_MISSING_SCALAR_ABOVE 1.0e38

// How far before a ray's last exit, in t, its next entry may lie, so that a
// boundary face lying on the exit face (a seam of duplicated points) counts.
#define TET_PEEL_TOLERANCE 2e-5

// The entry pass's test of which boundary faces face the eye: the tolerance
// on dot(outward, toEye) is |b - a| |c - a| times
// TET_FACING_TOLERANCE_EDGES |toEye| + TET_FACING_TOLERANCE_EYE (|eye| +
// eye.w |a|), a bound on the rounding of the cross product and of toEye.
#define TET_FACING_TOLERANCE_EDGES 1.0e-4
#define TET_FACING_TOLERANCE_EYE 1.0e-5

// A window position is rounded by about TET_WINDOW_ROUNDING of its terms
// over w; the entry faces grow by TET_WINDOW_ROUNDING_GROWTH times that
// where it beats the rasterizer's snapping, and a corner moves by at most
// TET_MAXIMUM_CORNER_REACH pixels.
#define TET_WINDOW_ROUNDING 1.2e-7
#define TET_WINDOW_ROUNDING_GROWTH 32.0
#define TET_MAXIMUM_CORNER_REACH 32.0

#endif
