//VTK::System::Dec
// TetVolume: the scalar merge draws with the rasterizer off (see
// vtkTetScalarMergeVS.glsl); a program still needs a fragment stage.
//VTK::Output::Dec

void main()
{
  gl_FragData[0] = vec4(0.0);
}
