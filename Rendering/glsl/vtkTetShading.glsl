// TetVolume: lit ray segments (TET_SHADE; after //TET::SideTests).  Inside a
// tet the scalar is linear, so its gradient, the normal, is constant: the
// Blinn-Phong light turns the emitted colour c(s) into c(s) A + B on the
// whole segment, and the segment's exact integral (colour C, opacity a)
// into A C + B a, clamped to a.  The C++ twin is ShadeModel in
// vtkTetVolumeReference.cxx (keep them in step); vtkTetLighting sets the
// uniforms.  TET_LIGHTS >= 1 (unused slots are black); TET_TWO_SIDED turns
// the normal toward the eye.
#ifdef TET_SHADE
uniform mat3 tetNormalMatrix;  // normalized mesh frame gradient -> world direction
uniform float tetAmbient;
uniform float tetSpecularPower;
uniform float tetFlatBelow;    // a tet whose scalars differ by at most this is unlit
uniform vec3 tetLightDirection[TET_LIGHTS]; // world, unit, toward the light
uniform vec3 tetLightDiffuse[TET_LIGHTS];   // Diffuse * intensity * colour
uniform vec3 tetLightSpecular[TET_LIGHTS];  // Specular * intensity * colour

// The scalar gradient of tet (a, b, c, d) in the normalized mesh frame, from
// the vertices as the side tests see them: p - rayO = q.x rayE1 + q.y rayE2
// + t rayD.  spread: the largest difference of its scalars.
vec3 tetGradient(TetVertex a, TetVertex b, TetVertex c, TetVertex d, out float spread)
{
  vec3 e1 = vec3(b.q - a.q, b.t - a.t);
  vec3 e2 = vec3(c.q - a.q, c.t - a.t);
  vec3 e3 = vec3(d.q - a.q, d.t - a.t);
  vec3 ds = vec3(b.s, c.s, d.s) - a.s;
  vec3 lo = min(vec3(0.0), ds);
  vec3 hi = max(vec3(0.0), ds);
  spread = max(max(hi.x, hi.y), hi.z) - min(min(lo.x, lo.y), lo.z);
  vec3 c23 = cross(e2, e3);
  vec3 g = (ds.x * c23 + ds.y * cross(e3, e1) + ds.z * cross(e1, e2)) / dot(e1, c23);
  return g.x * rayE1 + g.y * rayE2 + (g.z * rayInvDD) * rayD;
}

// A and B for gradient g (normalized mesh frame); toEye: world, unit.
void tetShadeFactors(vec3 g, float spread, vec3 toEye, out vec3 A, out vec3 B)
{
  vec3 gw = tetNormalMatrix * g;
  float len = length(gw);
  bool lit = spread > tetFlatBelow && len > 0.0 && len < 3.0e38;
  vec3 n = gw * (-1.0 / max(len, 1.0e-37));
#ifdef TET_TWO_SIDED
  n = dot(n, toEye) < 0.0 ? -n : n;
#endif
  A = vec3(tetAmbient);
  B = vec3(0.0);
  for (int i = 0; i < TET_LIGHTS; ++i)
  {
    vec3 l = tetLightDirection[i];
    A += tetLightDiffuse[i] * max(dot(n, l), 0.0);
    vec3 h = l + toEye;
    float hl = length(h);
    float nh = hl > 0.0 ? max(dot(n, h) / hl, 0.0) : 0.0;
    B += tetLightSpecular[i] * (nh > 0.0 ? pow(nh, tetSpecularPower) : 0.0);
  }
  A = lit ? A : vec3(1.0);
  B = lit ? B : vec3(0.0);
}

vec4 tetShadeSegment(vec4 segment, vec3 A, vec3 B)
{
  return vec4(min(A * segment.rgb + B * segment.a, vec3(segment.a)), segment.a);
}
#endif
