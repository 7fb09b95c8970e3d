//VTK::System::Dec
// TetVolume ray casting, entry pass: for each pixel, the nearest boundary
// face through which its ray enters the mesh beyond the point where the
// previous walk left it (depth peeling over the boundary faces).
//TET::Common
//TET::SideTests
uniform isamplerBuffer tetBoundary;
uniform sampler2D tetState;      // TET_STATE_* channels
uniform float tetDepthOrigin;    // gl_FragDepth = (t - origin) * scale
uniform float tetDepthScale;
flat in int tetFace;
//VTK::Output::Dec

void main()
{
  vec4 state = texelFetch(tetState, ivec2(gl_FragCoord.xy), 0);
  if (state[TET_STATE_DONE] > 0.5)
  {
    discard; // this ray is finished (opaque, or ended at geometry)
  }
  vec3 rayOrigin;
  vec3 rayDirection;
  vec2 rayW;
  tetPixelRay(gl_FragCoord.xy, rayOrigin, rayDirection, rayW);
  tetSetRay(rayOrigin, rayDirection);
  ivec4 f = texelFetch(tetBoundary, tetFace);
  TetVertex a = tetVertex(f.y, f.x);
  TetVertex b = tetVertex(f.z, f.x);
  TetVertex c = tetVertex(f.w, f.x);
  // The exact (perturbed) test, the walk's own: the ray enters through this
  // outward face iff its sides against the face's edges are all negative.
  // Failing that, with rounding-level sides as 0 (see tetSide): for a ray
  // exactly through a boundary vertex rounding may leave it no face at all,
  // since the sides of the edges around a vertex are rounded independently.
  // Only there: at least two of the sides must be rounding-level (the ray
  // passes a vertex), so a ray that misses a silhouette edge by a rounding
  // error stays out.  Such a relaxed entry only stands in for a missing
  // exact one: it gets the far half of the depth range, where any exact
  // entry beats it (two entries for one ray would count its first tets
  // twice).
  bool strict = tetSide(a, b) < 0.0 && tetSide(b, c) < 0.0 && tetSide(c, a) < 0.0;
  tetRelaxed = 1.0;
  vec3 sides = vec3(tetSide(a, b), tetSide(b, c), tetSide(c, a));
  bvec3 rounding = lessThanEqual(abs(sides), vec3(1.0e-30));
  bool nearVertex = (int(rounding.x) + int(rounding.y) + int(rounding.z)) >= 2;
  bool relaxed = all(lessThan(sides, vec3(0.0))) && nearVertex;
  if (!strict && !relaxed)
  {
    discard; // misses the face, or leaves through it
  }
  vec3 pa = tetPoint(f.y);
  vec3 n = cross(tetPoint(f.z) - pa, tetPoint(f.w) - pa); // outward
  float t = dot(n, pa - rayO) / dot(n, rayD);
  if (!(t > state[TET_STATE_RESUME]) || t >= tetOpaqueT(gl_FragCoord.xy, rayW))
  {
    discard;
  }
  float depth = clamp((t - tetDepthOrigin) * tetDepthScale, 0.0, 1.0);
  // Below 1 always: the walk runs where the depth is below the cleared 1.
  gl_FragDepth = strict ? 0.5 * depth : min(0.5 + 0.5 * depth, 0.99999994);
  gl_FragData[0] = vec4(float(tetFace) + 1.0, t, 0.0, 1.0);
}
