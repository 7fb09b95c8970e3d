//VTK::System::Dec
// TetVolume cell projection: the segment of the pixel's ray inside the tet
// that this fragment belongs to (the vertex shader draws it grown; the side
// tests here decide whether the ray meets it), integrated exactly, premultiplied
// (blended back to front with ONE, ONE_MINUS_SRC_ALPHA); for maximum
// intensity (TET_MAXIMUM_INTENSITY), the largest scalar on it (blended with
// MAX).
//TET::Common
//TET::SideTests
//TET::PreIntegration
//TET::Clip
//TET::Shading
uniform mat3 tetLengthMatrix; // normalized mesh frame -> world, linear part / scale
uniform float tetLengthScale; // that scale
flat in ivec4 tetIds; // the vertex ids, positively oriented
flat in vec3 tetP0;   // their positions
flat in vec3 tetP1;
flat in vec3 tetP2;
flat in vec3 tetP3;
flat in vec4 tetS;    // the scalars at the four vertices
flat in int tetInterval; // the TF interval of the smallest
//VTK::Output::Dec

// A vertex as the side tests see it (tetVertex(), from the flat position).
TetVertex tetProjectedVertex(int id, vec3 p, float s)
{
  TetVertex v;
  v.id = id;
  vec3 r = p - rayO;
  v.q = vec2(dot(r, rayE1), dot(r, rayE2));
  v.s = s;
  v.t = dot(r, rayD) * rayInvDD;
  return v;
}

void main()
{
  vec3 origin;
  vec3 direction;
  vec2 rayW;
  tetPixelRay(gl_FragCoord.xy, origin, direction, rayW);
  tetSetRay(origin, direction);
  TetVertex v0 = tetProjectedVertex(tetIds.x, tetP0, tetS.x);
  TetVertex v1 = tetProjectedVertex(tetIds.y, tetP1, tetS.y);
  TetVertex v2 = tetProjectedVertex(tetIds.z, tetP2, tetS.z);
  TetVertex v3 = tetProjectedVertex(tetIds.w, tetP3, tetS.w);
  // The walk's side tests (never 0, the same for every tet around an edge):
  // the line crosses a face iff its three sides agree, and the tets on the
  // two sides of a face agree on that, so every tet the ray crosses counts
  // once.  Per outward face (opposite vertex 0, 1, 2, 3), the sides of its
  // edges as barycentric weights of the four vertices (0 for the vertex off
  // it): all negative where the line enters, all positive where it leaves.
  float s01 = tetSide(v0, v1);
  float s02 = tetSide(v0, v2);
  float s03 = tetSide(v0, v3);
  float s12 = tetSide(v1, v2);
  float s13 = tetSide(v1, v3);
  float s23 = tetSide(v2, v3);
  vec4 w[4] = vec4[4](vec4(0.0, s23, -s13, s12), vec4(-s23, 0.0, s03, -s02),
    vec4(s13, -s03, 0.0, s01), vec4(-s12, s02, -s01, 0.0));
  int entry = -1;
  int exit = -1;
  float bestExit = -3.0e38;
  for (int f = 0; f < 4; ++f)
  {
    vec4 on = w[f];
    vec3 sides = f == 0 ? on.yzw : (f == 1 ? on.xzw : (f == 2 ? on.xyw : on.xyz));
    float hi = max(max(sides.x, sides.y), sides.z);
    float lo = min(min(sides.x, sides.y), sides.z);
    entry = hi < 0.0 ? f : entry;
    // Where rounding leaves no face with all sides positive, the nearest.
    bool better = hi >= 0.0 && lo > bestExit;
    exit = better ? f : exit;
    bestExit = better ? lo : bestExit;
  }
  if (entry < 0 || exit < 0)
  {
    discard; // the ray misses the tet
  }
  vec4 wIn = max(-w[entry], 0.0);
  vec4 wOut = max(w[exit], 0.0);
  wIn *= 1.0 / max(dot(wIn, vec4(1.0)), 1.0e-37);
  wOut *= 1.0 / max(dot(wOut, vec4(1.0)), 1.0e-37);
  vec4 tv = vec4(v0.t, v1.t, v2.t, v3.t);
  float tIn = dot(wIn, tv);
  float tOut = dot(wOut, tv);
  // Clip to the near plane (t = 0) and to the opaque geometry (or far plane),
  // and to the clipping planes.
  float tEnd = tetOpaqueT(gl_FragCoord.xy, rayW);
#ifdef TET_CLIP_PLANES
  vec2 kept = tetClipInterval(origin, direction);
  float t0 = max(tIn, max(kept.x, 0.0));
  float t1 = min(tOut, min(tEnd, kept.y));
#else
  float t0 = max(tIn, 0.0);
  float t1 = min(tOut, tEnd);
#endif
  if (!(t1 > t0))
  {
    discard;
  }
  float sIn = dot(wIn, tetS);
  float sOut = dot(wOut, tetS);
  float span = tOut - tIn;
  float f0 = span > 0.0 ? (t0 - tIn) / span : 0.0;
  float f1 = span > 0.0 ? (t1 - tIn) / span : 1.0;
  float smin = min(min(tetS.x, tetS.y), min(tetS.z, tetS.w));
  float smax = max(max(tetS.x, tetS.y), max(tetS.z, tetS.w));
  float s0 = clamp(mix(sIn, sOut, f0), smin, smax);
  float s1 = clamp(mix(sIn, sOut, f1), smin, smax);
#ifdef TET_MAXIMUM_INTENSITY
  gl_FragData[0] = vec4(max(s0, s1));
#else
  vec4 acc = vec4(0.0);
  int interval = tetInterval; // the integral seeks on from there
  tetIntegrateSegment(s0, s1, (t1 - t0) * (length(tetLengthMatrix * rayD) * tetLengthScale), acc,
    interval);
#ifdef TET_SHADE
  float spread;
  vec3 g = tetGradient(v0, v1, v2, v3, spread);
  vec3 A;
  vec3 B;
  tetShadeFactors(g, spread, -normalize(tetLengthMatrix * rayD), A, B);
  acc = tetShadeSegment(acc, A, B);
#endif
  if (acc.a <= 0.0 && dot(acc.rgb, vec3(1.0)) <= 0.0)
  {
    discard;
  }
  gl_FragData[0] = acc;
#endif
}
