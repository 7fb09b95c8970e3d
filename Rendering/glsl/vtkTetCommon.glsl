// TetVolume: mesh access and pixel rays, shared by every TetVolume shader.
// Positions are in the normalized mesh frame of vtkTetMeshBuffers.
uniform samplerBuffer tetPoints;  // x y z per point (RGB32F, or one float per texel)
uniform samplerBuffer tetScalars; // per point, or per tet with TET_CELL_SCALARS
uniform mat4 tetInvMVP;           // clip space -> normalized mesh frame
uniform vec2 tetViewportSize;
uniform sampler2D tetOpaqueDepth; // window depth of the opaque geometry

// NaN and Inf scalars arrive as a sentinel above this.
const float tetMissingScalar = 1.0e38;

vec3 tetPoint(int v)
{
#ifdef TET_POINTS_RGB32F
  return texelFetch(tetPoints, v).xyz;
#else
  int i = 3 * v;
  return vec3(texelFetch(tetPoints, i).r, texelFetch(tetPoints, i + 1).r,
    texelFetch(tetPoints, i + 2).r);
#endif
}

float tetScalar(int i)
{
  return texelFetch(tetScalars, i).r;
}

// The pixel's ray: O on the near plane (t = 0), O + D on the far plane
// (t = 1).  The same for perspective and parallel projections.  rayW: the
// homogeneous w of the near and far points, for tetOpaqueT().
void tetPixelRay(vec2 fragCoord, out vec3 rayO, out vec3 rayD, out vec2 rayW)
{
  vec2 ndc = fragCoord / tetViewportSize * 2.0 - 1.0;
  vec4 mid = tetInvMVP * vec4(ndc, 0.0, 1.0);
  vec4 near = mid - tetInvMVP[2];
  vec4 far = mid + tetInvMVP[2];
  rayO = near.xyz / near.w;
  rayD = far.xyz / far.w - rayO;
  rayW = vec2(near.w, far.w);
}

// Ray parameter of the opaque geometry at this pixel (1 when there is none).
// Window depth z is the homogeneous blend (1 - z) near + z far of the ray's
// ends, which lies at t = z wFar / ((1 - z) wNear + z wFar).
float tetOpaqueT(vec2 fragCoord, vec2 rayW)
{
  float z = texelFetch(tetOpaqueDepth, ivec2(fragCoord), 0).r;
  if (z >= 1.0)
  {
    return 1.0;
  }
  return clamp(z * rayW.y / ((1.0 - z) * rayW.x + z * rayW.y), 0.0, 1.0);
}

// Plücker side tests of the pixel's ray against mesh edges (tetSetRay()
// first), shared by the entry and walk passes.
vec3 rayO;
vec3 rayD;
vec3 rayM;        // moment: cross(rayO, rayD)
float rayInvDD;   // 1 / dot(rayD, rayD)
vec3 rayTie1;     // the tie-break directions of tetSide, crossed with the ray
vec3 rayTie2;
vec3 rayTie3;
float rayTie3O;   // the origin against rayTie3
vec2 rayNorms;    // |rayD|_1, |rayM|_1: the scale of a side's rounding error
// 1 once a ray got stuck circling an edge: rounding-level sides then count
// as 0 too (see tetSide).
float tetRelaxed = 0.0;

// Fixed generic directions: a ray exactly through an edge takes the sign a
// ray moved by an infinitesimal amount would, its origin along tetTieU1,
// then tetTieU2, then its direction along tetTieU3 (simulation of
// simplicity).  Every tet around the edge sees the same sign, and the signs
// of all edges belong to one real (moved) line, so a ray along an edge or
// through a vertex still crosses each tet once, in order.
const vec3 tetTieU1 = vec3(0.5773503, 0.3812141, 0.7218734);
const vec3 tetTieU2 = vec3(-0.2236068, 0.8944272, 0.3872983);
const vec3 tetTieU3 = vec3(0.6324555, -0.3162278, 0.7071068);

float tetNorm1(vec3 v)
{
  return abs(v.x) + abs(v.y) + abs(v.z);
}

void tetSetRay(vec3 origin, vec3 direction)
{
  rayO = origin;
  rayD = direction;
  rayM = cross(rayO, rayD);
  rayInvDD = 1.0 / dot(rayD, rayD);
  rayTie1 = cross(tetTieU1, rayD);
  rayTie2 = cross(tetTieU2, rayD);
  rayTie3 = cross(rayD, tetTieU3);
  rayTie3O = dot(rayO, rayTie3);
  rayNorms = vec2(tetNorm1(rayD), tetNorm1(rayM));
}

// A vertex with everything a side test needs from it, computed once per
// vertex rather than once per edge: the side of the ray against edge
// u -> v is dot(v.p, u.w) + v.m - u.m.
struct TetVertex
{
  int id;
  vec3 p;
  vec3 w;  // cross(rayD, p)
  float m; // dot(p, rayM)
  float s; // scalar
  float t; // ray parameter of p's projection on the ray
  vec3 k;  // p against rayTie1..3 (the tie-break's per-vertex terms)
  float n; // |p|_1
};

// The vertex `id` of `tet`; its scalar is the tet's own for cell scalars.
TetVertex tetVertex(int id, int tet)
{
  TetVertex v;
  v.id = id;
  v.p = tetPoint(id);
  v.w = cross(rayD, v.p);
  v.m = dot(v.p, rayM);
#ifdef TET_CELL_SCALARS
  v.s = tetScalar(tet);
#else
  v.s = tetScalar(id);
#endif
  v.t = dot(v.p - rayO, rayD) * rayInvDD;
  v.k = vec3(dot(v.p, rayTie1), dot(v.p, rayTie2), dot(v.p, rayTie3));
  v.n = tetNorm1(v.p);
  return v;
}

// Side of the ray against edge u -> v, never 0.  Each edge is evaluated in
// one canonical direction (lower id first), so the tets around an edge
// agree bit for bit; an exact 0 takes the perturbed sign.  Rounding can
// still hand the tets around an edge that a ray runs along signs no line
// has, and the walk circles the edge without moving on; a ray that does
// (tetRelaxed) counts values within float rounding of 0 (a bound on the
// error of its terms) as 0 too.  Not from the start: on real meshes a small
// but true sign must win.
float tetSide(TetVertex u, TetVertex v)
{
  bool forward = u.id < v.id;
  float s = forward ? dot(v.p, u.w) + v.m - u.m : -(dot(u.p, v.w) + u.m - v.m);
  bool zero = s == 0.0 ||
    (tetRelaxed > 0.0 &&
      abs(s) <= 4.0e-7 * (rayNorms.x * u.n * v.n + rayNorms.y * (u.n + v.n)));
  // The perturbed sign, oriented u -> v.  Each term is exactly
  // antisymmetric in u and v (differences of per-vertex terms, or one times
  // a symmetric sum), so both directions of an edge get opposite signs.
  // First two: moving the origin along tetTieU1, then tetTieU2.  Both are 0
  // only for an edge parallel to the ray; the third, moving the direction
  // along tetTieU3, is then (for such an edge) the sign of
  // dot(v - u, D) dot(cross(u - O, D), tetTieU3).
  float tie = v.k.x - u.k.x;
  tie = tie != 0.0 ? tie : v.k.y - u.k.y;
  tie = tie != 0.0 ? tie : (v.t - u.t) * (u.k.z + v.k.z - 2.0 * rayTie3O);
  // A ray on the edge's own line: a fixed sign for the canonical direction.
  tie = tie != 0.0 ? tie : (forward ? 1.0 : -1.0);
  return zero ? (tie < 0.0 ? -1.0e-30 : 1.0e-30) : s;
}
