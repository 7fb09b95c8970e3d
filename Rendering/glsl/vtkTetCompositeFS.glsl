//VTK::System::Dec
// TetVolume: the finished volume image over the scene, premultiplied
// (blended with ONE, ONE_MINUS_SRC_ALPHA).  For maximum intensity, the
// colour and opacity of the largest scalar each ray met.
//TET::PreIntegration
uniform sampler2D tetAccum;
uniform sampler2D tetMaxScalars; // for MIP, each pixel's largest scalar...
uniform int tetMaxScalarChannel;  // ...in this channel
in vec2 texCoord;
//VTK::Output::Dec

void main()
{
  ivec2 px = ivec2(texCoord * vec2(textureSize(tetAccum, 0)));
#ifdef TET_MAXIMUM_INTENSITY
  float smax = texelFetch(tetMaxScalars, px, 0)[tetMaxScalarChannel];
  vec4 color = smax > TET_NO_SCALAR_BELOW ? tetMaximumIntensityColor(smax) : vec4(0.0);
#else
  vec4 color = texelFetch(tetAccum, px, 0);
#endif
  if (color.a <= 0.0 && dot(color.rgb, vec3(1.0)) <= 0.0)
  {
    discard;
  }
  gl_FragData[0] = color;
}
