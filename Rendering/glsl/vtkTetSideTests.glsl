// TetVolume: Plücker side tests of the pixel's ray against mesh edges, for
// the ray caster's entry and walk passes and the cell projection's fragments
// (after //TET::Common): tetSetRay()
// first, then tetSide() of two vertices (tetVertex()).  Vertices are
// projected once onto the plane through the ray's origin perpendicular to
// it, in an orthonormal frame (rayE1, rayE2, D/|D|); the Plücker side of
// the ray against edge u -> v is then |D| times the 2D cross product of the
// two projections.  A vertex thus carries 4 floats besides its id, not 12:
// a software rasterizer keeps the walk loop's variables in memory under the
// lane mask, so each carried float costs in every step.
vec3 rayO;
vec3 rayD;
float rayInvDD;  // 1 / dot(rayD, rayD)
vec3 rayE1;      // the projection frame
vec3 rayE2;
float rayScale;  // |O|_1 + 3: the scale of a projection's rounding error
// 1 once a ray got stuck circling an edge: rounding-level sides then count
// as 0 too (see tetSide).
float tetRelaxed = 0.0;

// A fixed generic direction in the projection plane for the last tie-break
// (see tetSide).
const vec2 tetTieU3 = vec2(0.6, 0.8);

void tetSetRay(vec3 origin, vec3 direction)
{
  rayO = origin;
  rayD = direction;
  rayInvDD = 1.0 / dot(rayD, rayD);
  vec3 n = rayD * inversesqrt(dot(rayD, rayD));
  vec3 helper = abs(n.x) < 0.6 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  rayE1 = normalize(cross(n, helper));
  rayE2 = cross(n, rayE1);
  rayScale = abs(rayO.x) + abs(rayO.y) + abs(rayO.z) + 3.0; // points: |p|_1 <= 3
}

// A vertex as the side tests see it.
struct TetVertex
{
  int id;
  vec2 q;  // projection onto the plane through O perpendicular to D
  float s; // scalar
  float t; // ray parameter of the vertex's projection on the ray
};

// The vertex `id` of `tet`; its scalar is the tet's own for cell scalars.
TetVertex tetVertex(int id, int tet)
{
  TetVertex v;
  v.id = id;
  vec4 p = texelFetch(tetPoints, id); // the point and its scalar: one fetch
  vec3 r = p.xyz - rayO;
  v.q = vec2(dot(r, rayE1), dot(r, rayE2));
#ifdef TET_CELL_SCALARS
  v.s = tetCellScalar(tet);
#else
  v.s = p.w;
#endif
  v.t = dot(r, rayD) * rayInvDD;
  return v;
}

// Side of the ray against edge u -> v, never 0.  Each edge is evaluated in
// one canonical direction (lower id first), so the tets around an edge
// agree bit for bit; an exact 0 takes the sign of a ray moved by an
// infinitesimal amount (simulation of simplicity): its origin along rayE1,
// then rayE2, then its direction tilted along tetTieU3.  Every tet around
// the edge sees the same sign, and the signs of all edges belong to one
// real (moved) line, so a ray along an edge or through a vertex still
// crosses each tet once, in order.  Rounding can still hand the tets around
// an edge that a ray runs along signs no line has, and the walk circles the
// edge without moving on; a ray that does (tetRelaxed) counts values within
// float rounding of 0 (a bound on the error of its terms) as 0 too.  Not
// from the start: on real meshes a small but true sign must win.
float tetSide(TetVertex u, TetVertex v)
{
  bool forward = u.id < v.id;
  vec2 lo = forward ? u.q : v.q;
  vec2 hi = forward ? v.q : u.q;
  float c = lo.x * hi.y - lo.y * hi.x;
  float s = forward ? c : -c;
  // The bound from the canonical pair too, so both directions agree.
  vec2 al = abs(lo);
  vec2 ah = abs(hi);
  bool zero = s == 0.0 ||
    (tetRelaxed > 0.0 &&
      abs(s) <= 4.0e-7 * (al.x * ah.y + al.y * ah.x + rayScale * (al.x + al.y + ah.x + ah.y)));
  // The perturbed sign, oriented u -> v; each term is exactly antisymmetric
  // in u and v.  Moving the origin by d changes the cross product by
  // cross(d, u - v): along rayE1 that is u.y - v.y, along rayE2 v.x - u.x.
  // Both are 0 only when u and v project to one point P; tilting the
  // direction then moves each projection by its depth, which gives
  // (v.t - u.t) cross(U3, P).
  float tie = u.q.y - v.q.y;
  tie = tie != 0.0 ? tie : v.q.x - u.q.x;
  tie = tie != 0.0 ? tie : (v.t - u.t) * (tetTieU3.x * u.q.y - tetTieU3.y * u.q.x);
  // A ray on the edge's own line: a fixed sign for the canonical direction.
  tie = tie != 0.0 ? tie : (forward ? 1.0 : -1.0);
  return zero ? (tie < 0.0 ? -1.0e-30 : 1.0e-30) : s;
}
