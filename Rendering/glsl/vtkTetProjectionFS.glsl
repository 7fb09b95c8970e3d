//VTK::System::Dec
// TetVolume cell projection: the segment of the pixel's ray inside the tet
// whose front face this fragment lies on, integrated exactly, premultiplied
// (blended back to front with ONE, ONE_MINUS_SRC_ALPHA); for maximum
// intensity (TET_MAXIMUM_INTENSITY), the largest scalar on it (blended with
// MAX).
//TET::Common
//TET::PreIntegration
uniform mat3 tetLengthMatrix; // normalized mesh frame -> world, linear part / scale
uniform float tetLengthScale; // that scale
flat in vec3 tetP0;
flat in vec3 tetG1; // gradients of the barycentric coordinates of vertices 1..3
flat in vec3 tetG2;
flat in vec3 tetG3;
flat in vec4 tetS;  // the scalars at the four vertices
flat in int tetInterval; // the TF interval of the smallest
flat in int tetEdgeOn;   // bit f: the tet's triangle f is a face seen edge-on
flat in vec4 tetGradientLengths; // |gradient| of each barycentric coordinate
//VTK::Output::Dec

void main()
{
  // A face seen edge-on: its pixels belong to the tet's other faces.
  if (((tetEdgeOn >> (gl_PrimitiveID % 4)) & 1) != 0)
  {
    discard;
  }
  vec3 rayO;
  vec3 rayD;
  vec2 rayW;
  tetPixelRay(gl_FragCoord.xy, rayO, rayD, rayW);
  // Parameters relative to the ray's point nearest vertex 0 keep the
  // barycentrics free of cancellation far from the near plane.
  float tc = dot(tetP0 - rayO, rayD) / dot(rayD, rayD);
  vec3 o = rayO + tc * rayD - tetP0;
  // Barycentric coordinate i along the ray: a[i] + (t - tc) b[i].
  vec4 a = vec4(0.0, dot(tetG1, o), dot(tetG2, o), dot(tetG3, o));
  a.x = 1.0 - a.y - a.z - a.w;
  vec4 b = vec4(0.0, dot(tetG1, rayD), dot(tetG2, rayD), dot(tetG3, rayD));
  b.x = -(b.y + b.z + b.w);
  // Entry: the last plane the ray comes inside of; exit: the first it
  // leaves (Weiler's eq. 3.6 over all four planes, which also covers the
  // back faces drawn for the tet holding the eye).  A ray lying in a face's
  // plane to rounding (a pixel row along a layer of faces seen edge-on)
  // gets no bound from it: its ratio is noise, and the rasterizer has
  // already given the pixel to the tets on one side.
  float lo = -3.0e38;
  float hi = 3.0e38;
  float parallel = 1.0e-5 * length(rayD);
  for (int i = 0; i < 4; ++i)
  {
    if (abs(a[i]) <= 1.0e-5 && abs(b[i]) <= parallel * tetGradientLengths[i])
    {
      continue;
    }
    if (b[i] > 0.0)
    {
      lo = max(lo, -a[i] / b[i]);
    }
    else if (b[i] < 0.0)
    {
      hi = min(hi, -a[i] / b[i]);
    }
    else if (a[i] < 0.0)
    {
      discard; // parallel to that face, outside it
    }
  }
  // Clip to the near plane (t = 0) and to the opaque geometry (or far plane).
  float tEnd = tetOpaqueT(gl_FragCoord.xy, rayW);
  float t0 = max(lo, -tc);
  float t1 = min(hi, tEnd - tc);
  if (!(t1 > t0))
  {
    discard;
  }
  float smin = min(min(tetS.x, tetS.y), min(tetS.z, tetS.w));
  float smax = max(max(tetS.x, tetS.y), max(tetS.z, tetS.w));
  float s0 = clamp(dot(a + t0 * b, tetS), smin, smax);
  float s1 = clamp(dot(a + t1 * b, tetS), smin, smax);
#ifdef TET_MAXIMUM_INTENSITY
  gl_FragData[0] = vec4(max(s0, s1));
#else
  vec4 acc = vec4(0.0);
  int interval = tetInterval; // the integral seeks on from there
  tetIntegrateSegment(
    s0, s1, (t1 - t0) * (length(tetLengthMatrix * rayD) * tetLengthScale), acc, interval);
  if (acc.a <= 0.0 && dot(acc.rgb, vec3(1.0)) <= 0.0)
  {
    discard;
  }
  gl_FragData[0] = acc;
#endif
}
