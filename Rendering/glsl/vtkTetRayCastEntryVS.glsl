//VTK::System::Dec
// TetVolume ray casting, entry pass: draws the boundary faces a ray can
// enter through, pulling their three vertices from the buffers (no vertex
// attributes).  Every pixel's ray passes through the eye (or runs along the
// view direction), so it can only enter through a face whose outer side
// holds the eye; faces clearly facing away become an empty triangle, and
// faces within rounding of edge-on are kept for the fragment shader's exact
// test.  Each kept triangle is grown in the window by 16 steps of the
// rasterizer's vertex snapping (GL_SUBPIXEL_BITS; 1/16 pixel on llvmpipe),
// so a pixel whose ray passes exactly through a shared edge or vertex is
// covered by every face there; the fragment shader's exact test keeps the
// one the ray really enters.  (One step was seen to be enough and a
// quarter of one not; a full pixel of growth doubled the fragments on
// meshes with small boundary faces.)
//TET::Common
uniform isamplerBuffer tetBoundary; // (tet, a, b, c) per boundary face
uniform mat4 tetEntryMVP;           // normalized mesh frame -> clip
uniform vec4 tetEntryEye;           // homogeneous eye (w = 0: toward the viewer)
uniform float tetGrowPixels;        // 16 rasterizer snapping steps
flat out int tetFace;

void main()
{
  int face = gl_VertexID / 3;
  int corner = gl_VertexID - 3 * face;
  ivec4 f = texelFetch(tetBoundary, face);
  vec3 pa = tetPoint(f.y);
  vec3 pb = tetPoint(f.z);
  vec3 pc = tetPoint(f.w);
  tetFace = face;
  vec3 outward = cross(pb - pa, pc - pa);
  vec3 toEye = tetEntryEye.xyz - tetEntryEye.w * pa;
  if (dot(outward, toEye) < -1.0e-4 * length(outward) * length(toEye))
  {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0); // no area: no fragments
    return;
  }
  vec4 c[3] = vec4[3](
    tetEntryMVP * vec4(pa, 1.0), tetEntryMVP * vec4(pb, 1.0), tetEntryMVP * vec4(pc, 1.0));
  gl_Position = c[corner];
  if (c[0].w <= 0.0 || c[1].w <= 0.0 || c[2].w <= 0.0)
  {
    return; // crosses the eye plane: clipping handles it, no growing
  }
  // Window positions of this corner and its two neighbours.
  vec2 halfSize = 0.5 * tetViewportSize;
  vec2 p = c[corner].xy / c[corner].w * halfSize;
  vec2 prev = c[(corner + 2) % 3].xy / c[(corner + 2) % 3].w * halfSize;
  vec2 next = c[(corner + 1) % 3].xy / c[(corner + 1) % 3].w * halfSize;
  vec2 e1 = p - prev;
  vec2 e2 = next - p;
  float area = e1.x * e2.y - e1.y * e2.x;
  if (abs(area) < 1e-12 || dot(e1, e1) == 0.0 || dot(e2, e2) == 0.0)
  {
    return; // degenerate on screen: nothing to grow
  }
  // Outward normals of the two edges at this corner, then the corner that
  // moves both edges out by tetGrowPixels.  At a needle-sharp corner that
  // point lies far out; its distance is bounded (32 pixels), which still
  // moves the edges near the tip out by a good part of the growth: a sliver
  // face is thinner than the rasterizer's precision there, and bounding the
  // move any tighter left such pixels without their entry face.
  float orientation = area > 0.0 ? 1.0 : -1.0;
  vec2 n1 = orientation * normalize(vec2(e1.y, -e1.x));
  vec2 n2 = orientation * normalize(vec2(e2.y, -e2.x));
  vec2 miter = tetGrowPixels * (n1 + n2) / max(1.0 + dot(n1, n2), 1.0e-6);
  float reach = length(miter);
  vec2 offset = reach > 32.0 ? miter * (32.0 / reach) : miter;
  gl_Position.xy += offset / halfSize * gl_Position.w;
}
