//VTK::System::Dec
// TetVolume ray casting: one flag per tile of the frame, 1 where a ray in it
// may enter the mesh again (the last entry pass found it a face, and it is
// not done).  See vtkTetRayCastEntryMask.
uniform sampler2D tetState; // TET_STATE_* channels
uniform sampler2D tetEntry; // (face + 1, t), 0 where the last entry pass found none
uniform ivec2 tetStateSize;
uniform int tetTile;
in vec2 texCoord; // unused, but the quad's VAO binds it
//VTK::Output::Dec

void main()
{
  ivec2 base = ivec2(gl_FragCoord.xy) * tetTile;
  float live = 0.0;
  for (int y = 0; y < tetTile; ++y)
  {
    for (int x = 0; x < tetTile; ++x)
    {
      ivec2 p = min(base + ivec2(x, y), tetStateSize - 1);
      bool entered = texelFetch(tetEntry, p, 0).x > 0.5;
      live = entered && texelFetch(tetState, p, 0)[TET_STATE_DONE] < 0.5 ? 1.0 : live;
    }
  }
  gl_FragData[0] = vec4(texCoord.x >= -1.0 ? live : 1.0); // (texCoord: keeps the input)
}
