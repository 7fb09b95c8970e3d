//VTK::System::Dec
// TetVolume cell projection: 4 vertices per tet, one per corner, drawn
// indexed as the tet's 4 faces, so the vertex cache shades each corner once
// (not once per face) and the rasterizer culls the faces seen from behind.
// Vertex k is corner k % 4 of the tet in slot k / 4 of the back-to-front
// order.  A tet that no face is seen of from outside holds the eye (or has
// it on its boundary): it swaps two corners, which turns every face round,
// so its back faces are drawn instead.
// Watertight: the tet is drawn grown about its incentre, its face planes
// moved out by tetGrowPixels at its farthest corner (16 steps of the
// rasterizer's snapping, as the ray caster's entry faces) and by far more
// than the rounding of its coordinates, so every pixel whose ray meets the
// tet gets one fragment of it (the front faces of any tet, or the back faces
// of one holding the eye, cover its outline once); the fragment shader then
// decides by the walk's exact side tests whether the ray really crosses it.
// The fragment shader gets the tet as flat values: its vertex ids and
// positions, the four scalars and the TF interval of the smallest.
//TET::Common
//TET::PreIntegration
//TET::Clip
uniform isamplerBuffer tetOrder;    // tet ids, back to front
uniform isamplerBuffer tetVertices; // positively oriented vertex ids per tet (packed:
                                    // TET_VERTEX_BITS each)
uniform mat4 tetMVP;                // normalized mesh frame -> clip
uniform vec4 tetEye;                // eye (w = 1) or direction to the viewer (w = 0)
uniform float tetGrowPixels;        // 16 rasterizer snapping steps, >= 1/16
flat out ivec4 tetIds;
flat out vec3 tetP0;
flat out vec3 tetP1;
flat out vec3 tetP2;
flat out vec3 tetP3;
flat out vec4 tetS;
flat out int tetInterval;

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
  // The growth: delta in the frame, a pixel at depth w spanning about
  // w / (pixels * |row|) of it; at least 1e-5 of the coordinates.
  vec4 w4 = vec4(
    (tetMVP * vec4(p0, 1.0)).w, (tetMVP * vec4(p1, 1.0)).w, (tetMVP * vec4(p2, 1.0)).w,
    (tetMVP * vec4(p3, 1.0)).w);
  float wMax = max(max(w4.x, w4.y), max(w4.z, w4.w));
  float pixels = 0.5 * max(tetViewportSize.x, tetViewportSize.y);
  float rowScale = min(length(vec3(tetMVP[0][0], tetMVP[1][0], tetMVP[2][0])),
    length(vec3(tetMVP[0][1], tetMVP[1][1], tetMVP[2][1])));
  float size = max(max(max(length(p0), length(p1)), max(length(p2), length(p3))), 1.0);
  float delta = max(1.0e-5 * size, tetGrowPixels * wMax / (pixels * max(rowScale, 1.0e-30)));
  delta = min(delta, 1.0e-2 * size);
  // |gradient i| is face i's area over 3 volumes: the incentre weighs the
  // vertices by them, and 1 / their sum is the inradius.
  vec4 gradientLengths = vec4(length(g1 + g2 + g3), length(g1), length(g2), length(g3));
  float weights = dot(gradientLengths, vec4(1.0));
  vec3 incentre = (gradientLengths.x * p0 + gradientLengths.y * p1 + gradientLengths.z * p2 +
                    gradientLengths.w * p3) / weights;
  // Rounding tolerance: the eye within a relative 1e-5 of a face's plane,
  // or inside the grown tet, is on it.
  vec4 tolerance = (1.0e-5 * length(toEye) + 2.0 * tetEye.w * delta) * gradientLengths;
  bool eyeInside = all(greaterThanEqual(inward, -tolerance));

  bool missing = !(max(max(s.x, s.y), max(s.z, s.w)) < tetMissingScalar);
#ifdef TET_CLIP_PLANES
  missing = missing || tetClippedAway(p0, p1, p2, p3); // nothing of it kept: not drawn either
#endif
  if (missing || !(det > 0.0))
  {
    gl_Position = vec4(2.0, 2.0, 0.0, 1.0); // all four corners alike: no area
    tetIds = ivec4(0);
    tetP0 = tetP1 = tetP2 = tetP3 = vec3(0.0);
    tetS = vec4(0.0);
    tetInterval = 0;
    return;
  }
  tetIds = v;
  tetP0 = p0;
  tetP1 = p1;
  tetP2 = p2;
  tetP3 = p3;
  tetS = s;
#ifdef TET_MAXIMUM_INTENSITY
  tetInterval = 0;
#else
  tetInterval = tetFindInterval(min(min(s.x, s.y), min(s.z, s.w)));
#endif
  int k = eyeInside && corner >= 2 ? 5 - corner : corner;
  vec3 p = k == 0 ? p0 : (k == 1 ? p1 : (k == 2 ? p2 : p3));
  // Scaling about the incentre by 1 + delta / inradius moves every face
  // plane out by delta; a sliver's corners would go far, so each moves at
  // most 32 delta (the grown tet still holds the tet).
  vec3 away = p - incentre;
  float reach = length(away);
  p += away * min(delta * weights, 32.0 * delta / max(reach, 1.0e-30));
  gl_Position = tetMVP * vec4(p, 1.0);
}
