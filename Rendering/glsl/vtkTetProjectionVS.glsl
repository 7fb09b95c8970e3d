//VTK::System::Dec
// TetVolume cell projection: 4 vertices per tet, one per corner, drawn
// indexed as the tet's 4 faces, so the vertex cache shades each corner once
// (not once per face) and the rasterizer culls the faces seen from behind.
// Vertex k is corner k % 4 of the tet in slot k / 4 of the back-to-front
// order.  A tet that no face is seen of from outside holds the eye (or has
// it on its boundary): it swaps two corners, which turns every face round,
// so its back faces are drawn instead.  Faces whose plane passes through the
// eye (to a relative 1e-5) project to a line, which the rasterizer's
// snapping can widen into a sliver of either winding over a pixel the tet's
// other faces already cover: the fragment shader drops them (tetEdgeOn).
// The fragment shader gets the tet as flat values: a vertex, the gradients
// of three barycentric coordinates, the four scalars, the TF interval of the
// smallest, and which of its triangles are such faces.
//TET::Common
//TET::PreIntegration
uniform isamplerBuffer tetOrder;    // tet ids, back to front
uniform isamplerBuffer tetVertices; // positively oriented vertex ids per tet (packed:
                                    // TET_VERTEX_BITS each)
uniform mat4 tetMVP;                // normalized mesh frame -> clip
uniform vec4 tetEye;                // eye (w = 1) or direction to the viewer (w = 0)
flat out vec3 tetP0;
flat out vec3 tetG1;
flat out vec3 tetG2;
flat out vec3 tetG3;
flat out vec4 tetS;
flat out int tetInterval;
flat out int tetEdgeOn; // bit f: triangle f of the tet (gl_PrimitiveID % 4) seen edge-on
flat out vec4 tetGradientLengths; // |gradient| of each barycentric coordinate

void main()
{
  int slot = gl_VertexID / 4;
  int corner = gl_VertexID - 4 * slot;
  int tet = texelFetch(tetOrder, slot).r;
#ifdef TET_VERTEX_BITS
  uvec4 w = uvec4(texelFetch(tetVertices, tet));
  const int vb = TET_VERTEX_BITS;
  ivec4 v = ivec4(tetBitField(w, 0, vb), tetBitField(w, vb, vb), tetBitField(w, 2 * vb, vb),
    tetBitField(w, 3 * vb, vb));
#else
  ivec4 v = texelFetch(tetVertices, tet);
#endif
  // A point and its scalar are one texel.
  vec4 q0 = texelFetch(tetPoints, v.x);
  vec4 q1 = texelFetch(tetPoints, v.y);
  vec4 q2 = texelFetch(tetPoints, v.z);
  vec4 q3 = texelFetch(tetPoints, v.w);
  vec3 p0 = q0.xyz;
  vec3 p1 = q1.xyz;
  vec3 p2 = q2.xyz;
  vec3 p3 = q3.xyz;
#ifdef TET_CELL_SCALARS
  vec4 s = vec4(tetCellScalar(tet));
#else
  vec4 s = vec4(q0.w, q1.w, q2.w, q3.w);
#endif

  // Barycentric gradients: the rows of the inverse edge matrix.  They are
  // also the inward face normals over the heights, so the eye's barycentric
  // coordinates tell which faces it sees from outside (negative ones).
  vec3 e1 = p1 - p0;
  vec3 e2 = p2 - p0;
  vec3 e3 = p3 - p0;
  vec3 c1 = cross(e2, e3);
  float det = dot(e1, c1);
  vec3 g1 = c1 / det;
  vec3 g2 = cross(e3, e1) / det;
  vec3 g3 = cross(e1, e2) / det;
  vec3 toEye = tetEye.xyz - tetEye.w * p0;
  vec4 inward = vec4(0.0, dot(g1, toEye), dot(g2, toEye), dot(g3, toEye));
  inward.x = tetEye.w - inward.y - inward.z - inward.w;
  // Rounding tolerance: the eye within a relative 1e-5 of a face's plane is
  // on it (inside it, and the face seen edge-on).
  vec4 gradientLengths = vec4(length(g1 + g2 + g3), length(g1), length(g2), length(g3));
  vec4 tolerance = 1.0e-5 * length(toEye) * gradientLengths;
  bool eyeInside = all(greaterThanEqual(inward, -tolerance));
  bvec4 edgeOn = lessThanEqual(abs(inward), tolerance);

  bool missing = !(max(max(s.x, s.y), max(s.z, s.w)) < tetMissingScalar);
  if (missing || !(det > 0.0))
  {
    gl_Position = vec4(2.0, 2.0, 0.0, 1.0); // all four corners alike: no area
    tetP0 = vec3(0.0);
    tetG1 = tetG2 = tetG3 = vec3(0.0);
    tetS = vec4(0.0);
    tetInterval = 0;
    tetEdgeOn = 0;
    tetGradientLengths = vec4(0.0);
    return;
  }
  tetP0 = p0;
  tetG1 = g1;
  tetG2 = g2;
  tetG3 = g3;
  tetS = s;
  tetGradientLengths = gradientLengths;
#ifdef TET_MAXIMUM_INTENSITY
  tetInterval = 0;
#else
  tetInterval = tetFindInterval(min(min(s.x, s.y), min(s.z, s.w)));
#endif
  // Triangle f is the face opposite vertex f, but for the eye's tet, whose
  // corners 2 and 3 swap, triangles 2 and 3 are the faces opposite 3 and 2.
  edgeOn = eyeInside ? edgeOn.xywz : edgeOn;
  tetEdgeOn = (edgeOn.x ? 1 : 0) | (edgeOn.y ? 2 : 0) | (edgeOn.z ? 4 : 0) | (edgeOn.w ? 8 : 0);
  int k = eyeInside && corner >= 2 ? 5 - corner : corner;
  vec3 p = k == 0 ? p0 : (k == 1 ? p1 : (k == 2 ? p2 : p3));
  gl_Position = tetMVP * vec4(p, 1.0);
}
