//VTK::System::Dec
// TetVolume ray casting, entry pass: draws the boundary faces a ray can
// enter through, pulling their three vertices from the buffers (no vertex
// attributes).  Every pixel's ray passes through the eye (or runs along the
// view direction), so it can only enter through a face whose outer side
// holds the eye; faces clearly facing away become an empty triangle, and
// faces within rounding of edge-on are kept for the fragment shader's exact
// test.  Each kept triangle is grown in the window by 16 steps of the
// rasterizer's vertex snapping (GL_SUBPIXEL_BITS; 1/16 pixel on llvmpipe,
// at least that anywhere), or by a bound on the rounding of its window
// positions where that is larger (near the eye), so a pixel whose ray
// passes exactly through a shared edge or vertex is covered by every face
// there; the fragment shader's exact test keeps the one the ray really
// enters.  A face crossing the eye plane, or with a corner so near it that
// that bound passes a pixel, grows in its own plane instead.  (One
// snapping step was seen to be enough and a quarter of one not; a full
// pixel everywhere doubled the fragments on meshes with small boundary
// faces.)
//TET::Common
uniform isamplerBuffer tetBoundary; // (tet, a, b, c) per boundary face
uniform mat4 tetEntryMVP;           // normalized mesh frame -> clip
uniform mat4 tetEntryAbsMVP;        // its entries' absolute values
uniform vec4 tetEntryEye;           // homogeneous eye (w = 0: toward the viewer)
uniform float tetGrowPixels;        // 16 rasterizer snapping steps, >= 1/16
flat out int tetFace;
#ifdef TET_ENTRY_FACE_LIST
uniform isamplerBuffer tetEntryFaceList; // the faces to draw (vtkTetRayCastEntryMask)
#endif

void main()
{
  int slot = gl_VertexID / 3;
  int corner = gl_VertexID - 3 * slot;
#ifdef TET_ENTRY_FACE_LIST
  int face = texelFetch(tetEntryFaceList, slot).r;
#else
  int face = slot;
#endif
  ivec4 f = texelFetch(tetBoundary, face);
  vec3 pa = tetPoint(f.y);
  vec3 pb = tetPoint(f.z);
  vec3 pc = tetPoint(f.w);
  tetFace = face;
  vec3 outward = cross(pb - pa, pc - pa);
  vec3 toEye = tetEntryEye.xyz - tetEntryEye.w * pa;
  // The tolerance bounds the rounding of the cross product (relative to
  // its edges, so slivers keep theirs) and of toEye (absolute).
  float tolerance = length(pb - pa) * length(pc - pa) *
    (TET_FACING_TOLERANCE_EDGES * length(toEye) +
      TET_FACING_TOLERANCE_EYE * (length(tetEntryEye.xyz) + tetEntryEye.w * length(pa)));
  if (dot(outward, toEye) < -tolerance)
  {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0); // no area: no fragments
    return;
  }
  vec3 p[3] = vec3[3](pa, pb, pc);
  vec4 c[3] = vec4[3](
    tetEntryMVP * vec4(pa, 1.0), tetEntryMVP * vec4(pb, 1.0), tetEntryMVP * vec4(pc, 1.0));
  gl_Position = c[corner];
  vec2 halfSize = 0.5 * tetViewportSize;
  float pixels = max(halfSize.x, halfSize.y);
  // Each corner's window position is rounded by about 1.2e-7 of its terms
  // over w (a lot near the eye), and the fragment shader's ray as much
  // again: the growth covers 32 times that where it beats tetGrowPixels.
  float rounding[3];
  float wMax = 0.0;
  bool nearEye = false;
  for (int k = 0; k < 3; ++k)
  {
    vec4 terms = tetEntryAbsMVP * vec4(abs(p[k]), 1.0);
    vec2 ndc = c[k].xy / c[k].w;
    rounding[k] = TET_WINDOW_ROUNDING_GROWTH * TET_WINDOW_ROUNDING *
      (max(terms.x, terms.y) + max(abs(ndc.x), abs(ndc.y)) * terms.w) / c[k].w * pixels;
    wMax = max(wMax, c[k].w);
    nearEye = nearEye || !(c[k].w > 0.0) || rounding[k] > 1.0;
  }
  if (nearEye)
  {
    // Crossing the eye plane, or so close to it that window positions mean
    // little: grow in the face's own plane instead, by far more than the
    // rounding of its coordinates and by tetGrowPixels at its farthest
    // corner, so that the clipper (which cuts a shared edge for each face on
    // its own) leaves no gap between two such faces.
    bool degenerate = !(dot(pb - pa, pb - pa) > 0.0 && dot(pc - pb, pc - pb) > 0.0 &&
      dot(pa - pc, pa - pc) > 0.0 && dot(outward, outward) > 0.0);
    if (degenerate)
    {
      return; // no plane to grow in
    }
    vec3 here = p[corner];
    vec3 toPrev = normalize(here - p[(corner + 2) % 3]);
    vec3 toNext = normalize(p[(corner + 1) % 3] - here);
    vec3 unitNormal = normalize(outward);
    vec3 n1 = cross(toPrev, unitNormal); // in-plane, away from the face
    vec3 n2 = cross(toNext, unitNormal);
    vec3 miter = (n1 + n2) / max(1.0 + dot(n1, n2), 1.0e-6);
    float reach = length(miter);
    miter *= reach > 32.0 ? 32.0 / reach : 1.0;
    // A pixel at depth w spans about w / (pixels * |row|) of the frame.
    float rowScale = min(length(vec3(tetEntryMVP[0][0], tetEntryMVP[1][0], tetEntryMVP[2][0])),
      length(vec3(tetEntryMVP[0][1], tetEntryMVP[1][1], tetEntryMVP[2][1])));
    float size = max(max(length(pa), length(pb)), max(length(pc), 1.0));
    float delta = max(1.0e-5 * size, tetGrowPixels * wMax / (pixels * max(rowScale, 1.0e-30)));
    gl_Position = tetEntryMVP * vec4(here + min(delta, 1.0e-2 * size) * miter, 1.0);
    return;
  }
  // Window positions of this corner and its two neighbours.
  vec2 q = c[corner].xy / c[corner].w * halfSize;
  vec2 prev = c[(corner + 2) % 3].xy / c[(corner + 2) % 3].w * halfSize;
  vec2 next = c[(corner + 1) % 3].xy / c[(corner + 1) % 3].w * halfSize;
  vec2 e1 = q - prev;
  vec2 e2 = next - q;
  float area = e1.x * e2.y - e1.y * e2.x;
  if (abs(area) < 1e-12 || dot(e1, e1) == 0.0 || dot(e2, e2) == 0.0)
  {
    return; // degenerate on screen: nothing to grow
  }
  // Outward normals of the two edges at this corner, then the corner that
  // moves both edges out by `grow`.  At a needle-sharp corner that point
  // lies far out; its distance is bounded (32 pixels), which still moves
  // the edges near the tip out by a good part of the growth: a sliver face
  // is thinner than the rasterizer's precision there, and bounding the move
  // any tighter left such pixels without their entry face.
  float orientation = area > 0.0 ? 1.0 : -1.0;
  vec2 n1 = orientation * normalize(vec2(e1.y, -e1.x));
  vec2 n2 = orientation * normalize(vec2(e2.y, -e2.x));
  float grow = max(tetGrowPixels, rounding[corner]);
  vec2 miter = grow * (n1 + n2) / max(1.0 + dot(n1, n2), 1.0e-6);
  float reach = length(miter);
  vec2 offset =
    reach > TET_MAXIMUM_CORNER_REACH ? miter * (TET_MAXIMUM_CORNER_REACH / reach) : miter;
  gl_Position.xy += offset / halfSize * gl_Position.w;
}
