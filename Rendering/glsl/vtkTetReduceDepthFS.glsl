//VTK::System::Dec
// TetVolume, a coarse frame: each coarse pixel's opaque depth is that of the
// viewport pixel under its centre, so its ray stops where that pixel's would.
uniform sampler2D tetFullDepth;
in vec2 texCoord; // the coarse pixel's centre, 0..1 over the viewport
//VTK::Output::Dec

void main()
{
  ivec2 px = ivec2(floor(texCoord * vec2(textureSize(tetFullDepth, 0))));
  gl_FragData[0] = vec4(texelFetch(tetFullDepth, px, 0).r, 0.0, 0.0, 0.0);
}
