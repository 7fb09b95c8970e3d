//VTK::System::Dec
// TetVolume: new point scalars into the w of the points buffer, one point
// per vertex, captured by transform feedback (vtkTetScalarMerge): the
// shaders read a point and its scalar in one fetch, and new scalars still
// travel alone from the CPU.
uniform samplerBuffer tetOldPoints; // (x, y, z, old scalar) per point
uniform samplerBuffer tetNewScalars;
out vec4 tetMerged;

void main()
{
  vec3 p = texelFetch(tetOldPoints, gl_VertexID).xyz;
  tetMerged = vec4(p, texelFetch(tetNewScalars, gl_VertexID).r);
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
