//VTK::System::Dec
// TetVolume cell projection: 4 vertices per tet, one per corner, drawn
// indexed as the tet's 4 faces, so the vertex cache shades each corner once
// (not once per face) and the rasterizer culls the faces seen from behind.
// Vertex k is corner k % 4 of the tet in slot k / 4 of the back-to-front
// order.  A tet that no face is seen of from outside holds the eye (or has
// it on its boundary): it swaps two corners, which turns every face round,
// so its back faces are drawn instead.  The fragment shader gets the tet as
// flat values: a vertex, the gradients of three barycentric coordinates,
// the four scalars and the TF interval of the smallest.
//TET::Common
//TET::PreIntegration
uniform isamplerBuffer tetOrder;    // tet ids, back to front
uniform isamplerBuffer tetVertices; // positively oriented vertex ids per tet
uniform mat4 tetMVP;                // normalized mesh frame -> clip
uniform vec4 tetEye;                // eye (w = 1) or direction to the viewer (w = 0)
flat out vec3 tetP0;
flat out vec3 tetG1;
flat out vec3 tetG2;
flat out vec3 tetG3;
flat out vec4 tetS;
flat out int tetInterval;

void main()
{
  int slot = gl_VertexID / 4;
  int corner = gl_VertexID - 4 * slot;
  int tet = texelFetch(tetOrder, slot).r;
  ivec4 v = texelFetch(tetVertices, tet);
  vec3 p0 = tetPoint(v.x);
  vec3 p1 = tetPoint(v.y);
  vec3 p2 = tetPoint(v.z);
  vec3 p3 = tetPoint(v.w);
#ifdef TET_CELL_SCALARS
  vec4 s = vec4(tetScalar(tet));
#else
  vec4 s = vec4(tetScalar(v.x), tetScalar(v.y), tetScalar(v.z), tetScalar(v.w));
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
  // Rounding tolerance: the eye on a face's plane counts as inside it.
  float scale = length(toEye) * (length(g1) + length(g2) + length(g3));
  bool eyeInside = all(greaterThanEqual(inward, vec4(-1.0e-5 * scale)));

  bool missing = !(max(max(s.x, s.y), max(s.z, s.w)) < tetMissingScalar);
  if (missing || !(det > 0.0))
  {
    gl_Position = vec4(2.0, 2.0, 0.0, 1.0); // all four corners alike: no area
    tetP0 = vec3(0.0);
    tetG1 = tetG2 = tetG3 = vec3(0.0);
    tetS = vec4(0.0);
    tetInterval = 0;
    return;
  }
  tetP0 = p0;
  tetG1 = g1;
  tetG2 = g2;
  tetG3 = g3;
  tetS = s;
#ifdef TET_MAXIMUM_INTENSITY
  tetInterval = 0;
#else
  tetInterval = tetFindInterval(min(min(s.x, s.y), min(s.z, s.w)));
#endif
  int k = eyeInside && corner >= 2 ? 5 - corner : corner;
  vec3 p = k == 0 ? p0 : (k == 1 ? p1 : (k == 2 ? p2 : p3));
  gl_Position = tetMVP * vec4(p, 1.0);
}
