// TetVolume: exact emission-absorption integral of a ray segment through a
// piecewise-linear transfer function, by partial pre-integration.  The C++
// twin is vtkTetPreIntegrationTable::IntegrateSegment (keep them in step).
//
// The TF arrives as intervals between its nodes (vtkTetTransferFunction::
// GetIntervals): interval j runs from node j - 1 to node j, the outer two
// reach out to -/+2e38.  A segment is integrated one piece per interval it
// crosses, in one loop whose common case (no node crossed) is a single
// iteration: on a software rasterizer every instruction of a loop body
// costs, taken or not, so the body is kept to one texel triple, one table
// lookup and one exp.
uniform samplerBuffer tetTFIntervals; // per interval: (lo, hi, tau, dtau/ds), (rgba), d(rgba)/ds
uniform int tetTFIntervalCount;       // 0 when the TF is empty
uniform sampler2D tetPsiTable;        // Psi(Df, Db) at gamma = D / (1 + D)
uniform float tetPsiScale;            // (N - 1) / gamma_max
uniform float tetPsiSize;             // N

const float tetMaxPieceDepth = 64.0;

// The interval holding s (its first one when s is on a node).
int tetFindInterval(float s)
{
  int lo = 0;
  int hi = tetTFIntervalCount - 1;
  while (lo < hi)
  {
    int mid = (lo + hi) / 2;
    if (texelFetch(tetTFIntervals, 3 * mid).y < s)
    {
      lo = mid + 1;
    }
    else
    {
      hi = mid;
    }
  }
  return max(lo, 0);
}

float tetLookupPsi(float d0, float d1)
{
  vec2 gamma = vec2(d0, d1) / (1.0 + vec2(d0, d1));
  vec2 x = clamp(gamma * tetPsiScale, 0.0, tetPsiSize - 1.0);
  return textureLod(tetPsiTable, (x + 0.5) * (1.0 / tetPsiSize), 0.0).r;
}

// Composite the segment whose scalar runs linearly from sf to sb over world
// length len onto acc (premultiplied, front to back).  interval: any
// interval index on entry (the nearer to sf's, the fewer iterations), the
// one holding sb on return, so a ray passes it from segment to segment.
void tetIntegrateSegment(float sf, float sb, float len, inout vec4 acc, inout int interval)
{
  if (!(len > 0.0) || tetTFIntervalCount <= 0)
  {
    return;
  }
  bool up = sb >= sf;
  float invDs = sb != sf ? 1.0 / (sb - sf) : 0.0;
  float u = sf;  // start of the current piece
  float r = 0.0; // its segment parameter
  int j = clamp(interval, 0, tetTFIntervalCount - 1);
  for (int guard = 0; guard < 2 * tetTFIntervalCount + 4; ++guard)
  {
    // Values at the interval's low end and their slopes in s.
    vec4 a = texelFetch(tetTFIntervals, 3 * j);
    vec4 c = texelFetch(tetTFIntervals, 3 * j + 1);
    vec4 dc = texelFetch(tetTFIntervals, 3 * j + 2);
    if (u < a.x || u > a.y)
    {
      j += u < a.x ? -1 : 1; // not there yet: seek
      continue;
    }
    float v = up ? min(sb, a.y) : max(sb, a.x);
    bool last = v == sb;
    float r1 = last ? 1.0 : (v - sf) * invDs;
    float l = len * (r1 - r);
    float xu = u - a.x;
    float xv = v - a.x;
    float du = max(a.z + xu * a.w, 0.0) * l;
    float dv = max(a.z + xv * a.w, 0.0) * l;
    // A piece too thick for the table: its first part only (nearly opaque,
    // so the ray ends right after it).
    float dmax = max(du, dv);
    bool split = dmax > tetMaxPieceDepth;
    float f = split ? tetMaxPieceDepth / dmax : 1.0;
    v = split ? mix(u, v, f) : v;
    r1 = split ? mix(r, r1, f) : r1;
    xv = split ? v - a.x : xv;
    du *= f;
    dv = split ? max(a.z + xv * a.w, 0.0) * l * f : dv;
    last = last && !split;
    vec3 cu = c.rgb + xu * dc.rgb;
    vec3 cv = c.rgb + xv * dc.rgb;
    float t = exp(-0.5 * (du + dv));
    vec3 e = cu - cv * t + (cv - cu) * tetLookupPsi(du, dv);
    float remaining = 1.0 - acc.a;
    acc += vec4(remaining * e, remaining * (1.0 - t));
    if (last || 1.0 - acc.a < 1.0e-6)
    {
      break;
    }
    j += split ? 0 : (up ? 1 : -1);
    u = v;
    r = r1;
  }
  interval = j;
}

// The colour and opacity maximum intensity projection shows for scalar s.
vec4 tetMaximumIntensityColor(float s)
{
  int j = tetFindInterval(s);
  vec4 a = texelFetch(tetTFIntervals, 3 * j);
  vec4 c = texelFetch(tetTFIntervals, 3 * j + 1) +
    (clamp(s, a.x, a.y) - a.x) * texelFetch(tetTFIntervals, 3 * j + 2);
  return tetTFIntervalCount > 0 ? vec4(c.rgb * c.a, c.a) : vec4(0.0);
}
