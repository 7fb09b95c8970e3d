// TetVolume clipping planes (vtkAbstractMapper's, at most 6), compiled in
// only where planes are set (TET_CLIP_PLANES, their number): the kept part
// of a ray is where every plane's value is >= 0, an interval of t, so each
// tet's segment is cut to it exactly.
#ifdef TET_CLIP_PLANES
// (normal, offset) in the normalized mesh frame, unit normals pointing into
// the kept half-space (vtkTetVolumeMapper::SetClippingUniforms).
uniform vec4 tetClipPlanes[TET_CLIP_PLANES];

// The kept interval [lo, hi] of the ray O + t D (empty where lo >= hi).
vec2 tetClipInterval(vec3 o, vec3 d)
{
  float lo = -3.0e38;
  float hi = 3.0e38;
  for (int i = 0; i < TET_CLIP_PLANES; ++i)
  {
    vec4 p = tetClipPlanes[i];
    float a = dot(p.xyz, o) + p.w; // kept where a + t b >= 0
    float b = dot(p.xyz, d);
    float t = -a / b; // +-Inf or NaN for b = 0, never selected then
    lo = b > 0.0 ? max(lo, t) : lo;
    hi = b < 0.0 ? min(hi, t) : hi;
    hi = b == 0.0 && a < 0.0 ? -3.0e38 : hi; // parallel and outside: nothing kept
  }
  return vec2(lo, hi);
}

// Whether the tet with these corners lies wholly on the clipped-away side of
// one plane: none of its segments is kept, so it need not be drawn.
bool tetClippedAway(vec3 p0, vec3 p1, vec3 p2, vec3 p3)
{
  bool away = false;
  for (int i = 0; i < TET_CLIP_PLANES; ++i)
  {
    vec4 p = tetClipPlanes[i];
    vec4 v = vec4(dot(p.xyz, p0), dot(p.xyz, p1), dot(p.xyz, p2), dot(p.xyz, p3)) + p.w;
    away = away || all(lessThan(v, vec4(0.0)));
  }
  return away;
}
#endif
