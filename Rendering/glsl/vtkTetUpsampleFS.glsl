//VTK::System::Dec
// TetVolume, a coarse frame: its premultiplied image over the scene,
// bilinear between the four nearest coarse pixels, less those whose ray
// stopped at opaque geometry far from this pixel's (or went on where this
// pixel's stops): at a silhouette each side takes its own side's rays.
uniform sampler2D tetImage;       // coarse, premultiplied RGBA
uniform sampler2D tetCoarseDepth; // coarse opaque depth (red)
uniform sampler2D tetFullDepth;   // the viewport's opaque depth
in vec2 texCoord; // the pixel's centre, 0..1 over the viewport
//VTK::Output::Dec

void main()
{
  vec2 fullSize = vec2(textureSize(tetFullDepth, 0));
  ivec2 coarseSize = textureSize(tetImage, 0);
  vec2 p = texCoord * fullSize;
  float z = texelFetch(tetFullDepth, ivec2(p), 0).r;
  vec2 u = p * vec2(coarseSize) / fullSize - 0.5;
  vec2 cell = floor(u);
  vec2 f = u - cell;
  ivec2 q[4];
  float dz[4];
  float nearest = 2.0;
  for (int k = 0; k < 4; ++k)
  {
    q[k] = clamp(ivec2(cell) + ivec2(k & 1, k >> 1), ivec2(0), coarseSize - 1);
    dz[k] = abs(texelFetch(tetCoarseDepth, q[k], 0).r - z);
    nearest = min(nearest, dz[k]);
  }
  // Window depth shrinks toward the far plane: 1 - z scales the tolerance
  // to about 5% of the distance from the eye.
  float tolerance = nearest + 0.05 * (1.0 - z) + 1e-7;
  vec4 sum = vec4(0.0);
  float weights = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    float w = ((k & 1) == 1 ? f.x : 1.0 - f.x) * ((k >> 1) == 1 ? f.y : 1.0 - f.y);
    w = dz[k] <= tolerance ? max(w, 1e-6) : 0.0;
    sum += w * texelFetch(tetImage, q[k], 0);
    weights += w;
  }
  vec4 color = sum / weights;
  if (color.a <= 0.0 && dot(color.rgb, vec3(1.0)) <= 0.0)
  {
    discard;
  }
  gl_FragData[0] = color;
}
