// TetVolume: mesh access and pixel rays, shared by every TetVolume shader.
// Positions are in the normalized mesh frame of vtkTetMeshBuffers.
uniform samplerBuffer tetPoints;  // (x, y, z, point scalar) per point (RGBA32F)
uniform samplerBuffer tetScalars; // per tet, with TET_CELL_SCALARS
uniform mat4 tetInvMVP;           // clip space -> normalized mesh frame
uniform mat3 tetRayNear;          // the pixel ray's near point, affine in NDC (x, y):
uniform mat3 tetRayDir;           // columns at (0, 0), per x, per y; its near-to-far vector
uniform vec2 tetViewportSize;
uniform sampler2D tetOpaqueDepth; // window depth of the opaque geometry

// NaN and Inf scalars arrive as a sentinel above this.
const float tetMissingScalar = TET_MISSING_SCALAR_ABOVE;

vec3 tetPoint(int v)
{
  return texelFetch(tetPoints, v).xyz;
}

// Bits [first, first + count) of a little-endian bit string in w (count
// < 32), as vtkTetMeshBuffers packs them.  With constant arguments the
// compiler folds it to a shift or two and a mask.  The second word is
// shifted in two steps so a shift of 32 never occurs.
uint tetBitField(uvec4 w, int first, int count)
{
  int i = first / 32;
  uint shift = uint(first - 32 * i);
  uint lo = w[i] >> shift;
  uint hi = (w[min(i + 1, 3)] << (31u - shift)) << 1u;
  return (lo | hi) & ((1u << uint(count)) - 1u);
}

// The scalar of tet i (TET_CELL_SCALARS; a point's is its texel's w).
float tetCellScalar(int i)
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
  // O and D from their affine forms (vtkTetFrame::SetRayUniforms),
  // not by dividing the float inverse MVP's points: with a near plane far
  // closer than the far one, that moved rays by 1e-4 of the mesh, enough to
  // lift a ray grazing a boundary face out of the mesh.
  rayO = tetRayNear * vec3(1.0, ndc);
  rayD = tetRayDir * vec3(1.0, ndc);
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
