//VTK::System::Dec
// TetVolume cell projection: 12 vertices per tet, no vertex attributes.
// Vertex k of the draw is corner k % 3 of face (k / 3) % 4 of the tet in
// slot k / 12 of the back-to-front order.  Faces the eye does not see from
// outside collapse to a point; a tet that has no such face holds the eye
// (or has it on its boundary) and shows its back faces instead.  Faces
// whose plane passes through the eye are never drawn.  The fragment shader
// gets the tet as flat values: a vertex, the gradients of three barycentric
// coordinates and the four scalars.
//TET::Common
uniform isamplerBuffer tetOrder;    // tet ids, back to front
uniform isamplerBuffer tetVertices; // positively oriented vertex ids per tet
uniform mat4 tetMVP;                // normalized mesh frame -> clip
uniform vec4 tetEye;                // eye (w = 1) or direction to the viewer (w = 0)
flat out vec3 tetP0;
flat out vec3 tetG1;
flat out vec3 tetG2;
flat out vec3 tetG3;
flat out vec4 tetS;

// The corners of faces 0..3 (vtkTetMesh::FaceVertexIndex).
const int tetFaceCorner[12] = int[12](1, 2, 3, 0, 3, 2, 0, 1, 3, 0, 2, 1);

// How far the eye is outside the plane of face (a, b, c), counter-clockwise
// seen from outside (vtkTetMesh::FaceVertexIndex), in units of the rounding
// tolerance: > 1 seen from outside, < -1 from inside, between: the eye is
// on the plane and the face projects to (nearly) a line, where rounding can
// give it any area; such faces are never drawn.
float tetFaceSide(vec3 a, vec3 b, vec3 c)
{
  vec3 n = cross(b - a, c - a);
  vec3 e = tetEye.xyz - tetEye.w * a;
  float tolerance = 1.0e-5 * length(n) * length(e);
  return dot(n, e) / max(tolerance, 1.0e-30);
}

void main()
{
  int slot = gl_VertexID / 12;
  int k = gl_VertexID - 12 * slot;
  int face = k / 3;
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

  vec4 sides = vec4(tetFaceSide(p1, p2, p3), tetFaceSide(p0, p3, p2), tetFaceSide(p0, p1, p3),
    tetFaceSide(p0, p2, p1));
  // A tet no face of which is seen from outside holds the eye (or has it
  // on its boundary): its back faces cover what it shows instead.
  bool eyeInside = all(lessThanEqual(sides, vec4(1.0)));
  float side = sides[face];
  bool draw = eyeInside ? side < -1.0 : side > 1.0;

  // Barycentric gradients: the rows of the inverse edge matrix.
  vec3 e1 = p1 - p0;
  vec3 e2 = p2 - p0;
  vec3 e3 = p3 - p0;
  vec3 c1 = cross(e2, e3);
  float det = dot(e1, c1);
  bool missing = !(max(max(s.x, s.y), max(s.z, s.w)) < tetMissingScalar);
  if (!draw || missing || !(det > 0.0))
  {
    gl_Position = vec4(2.0, 2.0, 0.0, 1.0); // all three corners alike: no area
    tetP0 = vec3(0.0);
    tetG1 = tetG2 = tetG3 = vec3(0.0);
    tetS = vec4(0.0);
    return;
  }
  tetP0 = p0;
  tetG1 = c1 / det;
  tetG2 = cross(e3, e1) / det;
  tetG3 = cross(e1, e2) / det;
  tetS = s;
  vec3 p[4] = vec3[4](p0, p1, p2, p3);
  vec3 corner = p[tetFaceCorner[k]];
  gl_Position = tetMVP * vec4(corner, 1.0);
}
