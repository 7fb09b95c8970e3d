//VTK::System::Dec
// TetVolume ray casting, walk pass: each pixel whose ray has an entry face
// (or starts in the tet holding the eye) walks face-adjacent tets and
// composites each tet's exact segment integral front to back.
//
// Exit faces come from Plücker side tests of the ray against the edges
// through the tet's fourth vertex (Platis & Theoharis 2003), made watertight
// by tetSide().  The mapper compiles one variant per blend mode, scalar
// association and start (TET_MAXIMUM_INTENSITY, TET_CELL_SCALARS,
// TET_START_IN_EYE_TET): on a software rasterizer a branch on a uniform
// still costs both sides in every step.
//TET::Common
//TET::SideTests
//TET::PreIntegration
//TET::Clip
//TET::Shading
uniform isamplerBuffer tetNeighbors; // neighbour opposite each vertex, ascending ids;
                                     // -1 boundary, -2 boundary on the convex hull
#ifndef TET_TOPOLOGY_WORDS
uniform isamplerBuffer tetXor;       // XOR of the four vertex ids per tet
#endif
uniform isamplerBuffer tetBoundary;
uniform sampler2D tetEntry;          // (face + 1, t), read only where the entry pass wrote
uniform sampler2D tetAccum;          // premultiplied colour so far
uniform sampler2D tetState;          // TET_STATE_* channels
uniform int tetEyeTet;
uniform ivec2 tetEyeVertices01;      // the eye tet's vertices, positively oriented
uniform ivec2 tetEyeVertices23;
uniform int tetStartTet;             // >= 0: the eye is on the boundary to rounding, and each
uniform vec3 tetStartPoint;          // ray first walks from this point inside tetStartTet
                                     // to its own near-plane point (tetLocate)
uniform ivec2 tetStartVertices01;    // its vertices, positively oriented
uniform ivec2 tetStartVertices23;
uniform int tetOtherStartTet;        // >= 0: the eye is on a seam, and a ray whose walk
uniform vec3 tetOtherStartPoint;     // from tetStartPoint leaves the mesh walks from this
uniform ivec2 tetOtherStartVertices01; // point, on the seam's other side, instead
uniform ivec2 tetOtherStartVertices23;
uniform int tetMaxSteps;
uniform float tetOpacityThreshold;
uniform mat3 tetLengthMatrix;        // normalized mesh frame -> world, linear part / scale
uniform float tetLengthScale;        // that scale
uniform float tetPeelTolerance;      // in t, see where a ray leaves the mesh
in vec2 texCoord; // unused, but the quad's VAO binds it
//VTK::Output::Dec

// A tet's topology: the XOR of its vertex ids and its neighbours (-1: none).
void tetTopology(int tet, out int xorIds, out ivec4 neighbors)
{
#ifdef TET_TOPOLOGY_WORDS
  // Four neighbour ids of TET_NEIGHBOR_BITS bits, then the XOR; the top two
  // values of a neighbour id stand for -1 and -2 (vtkTetMeshBuffers).
  uvec4 w = uvec4(texelFetch(tetNeighbors, tet));
  const int nb = TET_NEIGHBOR_BITS;
  uvec4 n = uvec4(tetBitField(w, 0, nb), tetBitField(w, nb, nb), tetBitField(w, 2 * nb, nb),
    tetBitField(w, 3 * nb, nb));
  xorIds = int(tetBitField(w, 4 * nb, TET_XOR_BITS));
  neighbors =
    ivec4(n) - ivec4(greaterThanEqual(n, uvec4((1u << uint(nb)) - 2u))) * (1 << nb);
#else
  xorIds = texelFetch(tetXor, tet).r;
  neighbors = texelFetch(tetNeighbors, tet);
#endif
}

// One step of a walk: where a ray that entered tet through (a, b, c), with
// sides wa, wb, wc, leaves it, d being its fourth vertex: through (a, b, d),
// (b, c, d) or (c, a, d), the one the ray is inside of; if rounding leaves
// none, the nearest to it.  The exit face is the entry face with one vertex
// replaced by d, in the same cyclic order: (a, b, d), (d, b, c) or
// (a, d, c); wn: its sides opposite its vertices in that order; lx: the
// exit point's barycentrics on it.
struct TetStep
{
  TetVertex d;
  bool exitAB;
  bool exitBC;
  bool exitCA;
  vec3 wn;
  vec3 lx;
  float tOut; // the exit's ray parameter
  int next;   // the neighbour across the exit face (-1: boundary, -2: on the hull)
};

TetStep tetStep(int tet, TetVertex a, TetVertex b, TetVertex c, float wa, float wb, float wc)
{
  TetStep e;
  int xorIds;
  ivec4 nb;
  tetTopology(tet, xorIds, nb);
  e.d = tetVertex(xorIds ^ a.id ^ b.id ^ c.id, tet);
  float qa = tetSide(e.d, a);
  float qb = tetSide(e.d, b);
  float qc = tetSide(e.d, c);
  float sAB = min(qa, -qb);
  float sBC = min(qb, -qc);
  float sCA = min(qc, -qa);
  e.exitAB = sAB >= sBC && sAB >= sCA;
  e.exitBC = !e.exitAB && sBC >= sCA;
  e.exitCA = !e.exitAB && !e.exitBC;
  e.wn = e.exitAB ? vec3(-qb, qa, wc) : (e.exitBC ? vec3(wa, -qc, qb) : vec3(qc, wb, -qa));
  vec3 lx = max(e.wn, 0.0);
  float lxs = lx.x + lx.y + lx.z;
  e.lx = lxs > 0.0 ? lx * (1.0 / lxs) : vec3(1.0 / 3.0); // one division, not three
  e.tOut = dot(e.lx,
    vec3(e.exitBC ? e.d.t : a.t, e.exitCA ? e.d.t : b.t, e.exitAB ? e.d.t : c.t));
  // The neighbour slots hold them in ascending order of the vertex ids.
  int dropped = e.exitAB ? c.id : (e.exitBC ? a.id : b.id); // the vertex d replaces
  int rank = int(a.id < dropped) + int(b.id < dropped) + int(c.id < dropped) +
    int(e.d.id < dropped);
  e.next = rank == 0 ? nb.x : (rank == 1 ? nb.y : (rank == 2 ? nb.z : nb.w));
  return e;
}

// Where `move`, the walk goes on through step e's exit face.
void tetAdvance(bool move, TetStep e, inout int tet, inout TetVertex a, inout TetVertex b,
  inout TetVertex c, inout float wa, inout float wb, inout float wc)
{
  tet = move ? e.next : tet;
  a = move && e.exitBC ? e.d : a;
  b = move && e.exitCA ? e.d : b;
  c = move && e.exitAB ? e.d : c;
  wa = move ? e.wn.x : wa;
  wb = move ? e.wn.y : wb;
  wc = move ? e.wn.z : wc;
}

#ifdef TET_START_IN_EYE_TET
// Of the tet with positively oriented vertices `ids`, the face the current
// ray's line enters through (outward faces the line enters have all sides
// negative; the best one where rounding leaves none), as (a, b, c) with
// positive sides.
void tetEnterTet(ivec4 ids, int tet, out TetVertex a, out TetVertex b, out TetVertex c)
{
  TetVertex v[4] = TetVertex[4](
    tetVertex(ids.x, tet), tetVertex(ids.y, tet), tetVertex(ids.z, tet), tetVertex(ids.w, tet));
  ivec3 faces[4] = ivec3[4](ivec3(1, 2, 3), ivec3(0, 3, 2), ivec3(0, 1, 3), ivec3(0, 2, 1));
  float best = -3.0e38;
  ivec3 chosen = faces[0];
  for (int f = 0; f < 4; ++f)
  {
    ivec3 i = faces[f];
    float score =
      min(-tetSide(v[i.x], v[i.y]), min(-tetSide(v[i.y], v[i.z]), -tetSide(v[i.z], v[i.x])));
    if (score > best)
    {
      best = score;
      chosen = i;
    }
  }
  a = v[chosen.x]; // reversed: positive sides
  b = v[chosen.z];
  c = v[chosen.y];
}

// From tet (vertices ids) along the current ray, the tet that holds its
// point at t = 1, with its vertices positively oriented in ids; -1 where the
// ray leaves the mesh before, at t = leaveT.  No integral: this only finds
// where a ray from an eye on the boundary starts (tetStartTet).
int tetLocate(int tet, inout ivec4 ids, out float leaveT)
{
  leaveT = 0.0;
  TetVertex a;
  TetVertex b;
  TetVertex c;
  tetEnterTet(ids, tet, a, b, c);
  float wa = tetSide(b, c);
  float wb = tetSide(c, a);
  float wc = tetSide(a, b);
  for (int step = 0; step < tetMaxSteps; ++step)
  {
    TetStep e = tetStep(tet, a, b, c, wa, wb, wc);
    leaveT = e.tOut;
    if (leaveT >= 1.0)
    {
      vec3 pa = tetPoint(a.id);
      float det = dot(tetPoint(b.id) - pa, cross(tetPoint(c.id) - pa, tetPoint(e.d.id) - pa));
      ids = det > 0.0 ? ivec4(a.id, b.id, c.id, e.d.id) : ivec4(a.id, c.id, b.id, e.d.id);
      return tet;
    }
    if (e.next < 0)
    {
      return -1;
    }
    tetAdvance(true, e, tet, a, b, c, wa, wb, wc);
  }
  return -1;
}
#endif

void main()
{
  ivec2 px = ivec2(gl_FragCoord.xy);
  vec4 acc = texelFetch(tetAccum, px, 0);
  vec4 state = texelFetch(tetState, px, 0);
#ifdef TET_START_IN_EYE_TET
  bool hasEntry = texCoord.x >= -1.0;
#else
  vec4 entry = texelFetch(tetEntry, px, 0);
  bool hasEntry = entry.x > 0.5 && texCoord.x >= -1.0;
#endif
  if (state[TET_STATE_DONE] > 0.5 || !hasEntry)
  {
    gl_FragData[0] = acc;
    gl_FragData[1] = state;
    return;
  }
  vec3 origin;
  vec3 direction;
  vec2 rayW;
  tetPixelRay(gl_FragCoord.xy, origin, direction, rayW);
  tetSetRay(origin, direction);
  float tEnd = tetOpaqueT(gl_FragCoord.xy, rayW);
  // What is integrated: [tStart, tEnd], the near plane (t = 0) to the
  // opaque geometry, cut by the clipping planes.
#ifdef TET_CLIP_PLANES
  vec2 kept = tetClipInterval(origin, direction);
  float tStart = max(kept.x, 0.0);
  tEnd = min(tEnd, kept.y);
  if (!(tEnd > tStart))
  {
    gl_FragData[0] = acc; // nothing of this ray is kept
    state[TET_STATE_DONE] = 1.0;
    gl_FragData[1] = state;
    return;
  }
#else
  const float tStart = 0.0;
#endif
  float lengthScale = length(tetLengthMatrix * rayD) * tetLengthScale;
#ifdef TET_SHADE
  vec3 toEye = -normalize(tetLengthMatrix * rayD);
#endif

  // The face (a, b, c) the ray enters the current tet through, ordered so
  // that the ray's sides against a->b, b->c, c->a are all positive; wa, wb,
  // wc are those sides opposite a, b, c (the entry point's barycentrics).
  int tet;
  TetVertex a;
  TetVertex b;
  TetVertex c;
#ifdef TET_START_IN_EYE_TET
  // Among the eye tet's faces, the one the ray's line enters through.  An
  // eye on the boundary to rounding is no safe start: the ray first walks
  // from a point well inside the mesh to its near-plane point, and starts
  // from the tet holding that.  Where that walk leaves the mesh (through a
  // seam of duplicated points, say), it walks again from the mirrored
  // point on the seam's other side; where that fails too, the ray starts in
  // the eye tet as any, or, with the eye outside the mesh, at the next entry
  // pass, from where the walk left.
  tet = tetEyeTet;
  ivec4 ids = ivec4(tetEyeVertices01, tetEyeVertices23);
  if (tetStartTet >= 0)
  {
    // From tetStartPoint, then, for a ray that walk loses with the eye on
    // a seam, from tetOtherStartPoint: two rounds of one loop, not a second
    // call under a branch, which a software rasterizer runs (masked) for
    // every ray of an eye inside, where a loop ends once no ray needs it.
    ivec4 located = ivec4(tetStartVertices01, tetStartVertices23);
    float leaveT = 0.0;
    int found = -1;
    for (int attempt = 0; attempt < 2; ++attempt)
    {
      bool other = attempt > 0;
      vec3 start = other ? tetOtherStartPoint : tetStartPoint;
      ivec4 tried = other ? ivec4(tetOtherStartVertices01, tetOtherStartVertices23) : located;
      float left;
      tetSetRay(start, origin - start);
      found = tetLocate(other ? tetOtherStartTet : tetStartTet, tried, left);
      leaveT = other ? leaveT : left; // a resume (below) is from the first walk
      located = found >= 0 ? tried : located;
      if (found >= 0 || tetOtherStartTet < 0)
      {
        break;
      }
    }
    tetSetRay(origin, direction);
    if (found >= 0)
    {
      tet = found;
      ids = located;
    }
    else if (tet < 0)
    {
      vec3 left = mix(tetStartPoint, origin, leaveT);
      float resumeT = dot(left - origin, direction) / dot(direction, direction);
      gl_FragData[0] = acc;
      state[TET_STATE_RESUME] = resumeT - tetPeelTolerance;
      state[TET_STATE_DONE] = 0.0;
      gl_FragData[1] = state;
      return;
    }
  }
  tetEnterTet(ids, tet, a, b, c);
  float tEntryFace = -3.0e38;
#else
  ivec4 f = texelFetch(tetBoundary, int(entry.x + 0.5) - 1);
  tet = f.x;
  a = tetVertex(f.y, tet);
  b = tetVertex(f.w, tet); // reversed: outward faces the ray enters have negative sides
  c = tetVertex(f.z, tet);
  float tEntryFace = entry.y;
#endif
  float wa = tetSide(b, c);
  float wb = tetSide(c, a);
  float wc = tetSide(a, b);
  if (wa + wb + wc < 0.0)
  {
    // Numerically the other way round (a grazing ray): flip.
    TetVertex tmp = b;
    b = c;
    c = tmp;
    wa = -wa;
    float t = wb;
    wb = -wc;
    wc = -t;
  }
  vec3 l = max(vec3(wa, wb, wc), 0.0);
  float lsum = l.x + l.y + l.z;
  l = lsum > 0.0 ? l / lsum : vec3(1.0 / 3.0);
  float tIn = dot(l, vec3(a.t, b.t, c.t));
#ifdef TET_CELL_SCALARS
  float sIn = tetCellScalar(tet);
#else
  float sIn = dot(l, vec3(a.s, b.s, c.s));
#endif
#ifndef TET_MAXIMUM_INTENSITY
  int interval = tetFindInterval(sIn);
#endif

  float smax = state[TET_STATE_MAX_SCALAR];
  float steps = state[TET_STATE_STEPS];
  float resume = 2.0;
  bool done = false;
  // Steps in a row that did not move along the ray; past 32 it stays, and
  // the ray's side tests are relaxed from then on (tetRelaxed).
  int stuck = 0;
  // The loop body is straight-line code that breaks once, at its end: on a
  // software rasterizer every instruction runs under the lane mask anyway,
  // and updates written as selects cost less than masked branches.  What
  // the loop carries is kept small (the step count comes from the loop's
  // own counter, the relaxed flag from `stuck`): each carried value costs
  // in every step.
  int step = 0;
  for (; step < tetMaxSteps; ++step)
  {
    tetRelaxed = stuck > 32 ? 1.0 : 0.0;
    TetStep e = tetStep(tet, a, b, c, wa, wb, wc);
    float tOut = max(tIn, e.tOut);
#ifdef TET_CELL_SCALARS
    float sOut = sIn;
    bool missing = !(sIn < tetMissingScalar);
#else
    float sOut =
      dot(e.lx, vec3(e.exitBC ? e.d.s : a.s, e.exitCA ? e.d.s : b.s, e.exitAB ? e.d.s : c.s));
    bool missing = !(max(max(a.s, b.s), max(c.s, e.d.s)) < tetMissingScalar);
#endif

    // The part of this tet's segment between tStart and tEnd.
    float t0 = max(tIn, tStart);
    float t1 = min(tOut, tEnd);
    if (t1 > t0 && !missing)
    {
      float span = tOut - tIn;
      float inv = span > 0.0 ? 1.0 / span : 0.0;
      float s0c = mix(sIn, sOut, (t0 - tIn) * inv);
      float s1c = span > 0.0 ? mix(sIn, sOut, (t1 - tIn) * inv) : sOut;
#if defined(TET_MAXIMUM_INTENSITY)
      smax = max(smax, max(s0c, s1c));
#elif defined(TET_SHADE)
      vec4 lit = vec4(0.0);
      tetIntegrateSegment(s0c, s1c, (t1 - t0) * lengthScale, lit, interval);
      float spread;
      vec3 g = tetGradient(a, b, c, e.d, spread);
      vec3 A;
      vec3 B;
      tetShadeFactors(g, spread, toEye, A, B);
      acc += (1.0 - acc.a) * tetShadeSegment(lit, A, B);
#else
      tetIntegrateSegment(s0c, s1c, (t1 - t0) * lengthScale, acc, interval);
#endif
    }
#ifdef TET_MAXIMUM_INTENSITY
    bool finish = tOut >= tEnd;
#else
    bool finish = tOut >= tEnd || acc.a >= tetOpacityThreshold;
#endif
    int next = e.next;
    bool leave = !finish && next < 0;
    bool move = !finish && !leave;
    stuck = stuck > 32 ? stuck : (tOut > tIn ? 0 : stuck + 1);
    // Left the mesh: the next peel takes the nearest entry face beyond this
    // exit, less a tolerance so that a face lying exactly on the exit face
    // (a seam of duplicated points) counts, but always beyond this walk's
    // own entry face, so every peel moves on and the loop ends.  A ray that
    // leaves through a face on the convex hull never comes back: done.
    resume = leave && next != -2 ? max(tOut - tetPeelTolerance, tEntryFace) : resume;
    tetAdvance(move, e, tet, a, b, c, wa, wb, wc);
    tIn = move ? tOut : tIn;
#ifdef TET_CELL_SCALARS
    sIn = move ? tetCellScalar(tet) : sIn;
#else
    sIn = move ? sOut : sIn;
#endif
    if (!move)
    {
      done = finish;
      break;
    }
  }
  // A ray still walking after tetMaxSteps (a malformed mesh) ends here.
  gl_FragData[0] = acc;
  state[TET_STATE_RESUME] = resume;
  state[TET_STATE_MAX_SCALAR] = smax;
  state[TET_STATE_STEPS] = steps + float(min(step + 1, tetMaxSteps));
  state[TET_STATE_DONE] = (done || resume > 1.5) ? 1.0 : 0.0;
  gl_FragData[1] = state;
}
