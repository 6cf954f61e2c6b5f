// Writes (draw item + 1, triangle): 0 in the first channel is the cleared "nothing" value.
// A pick draws runs of the mesh's triangles, and gl_PrimitiveID restarts at 0 in each draw:
// uFirstTriangle is the run's first triangle.
uniform uint uItem;
uniform uint uFirstTriangle;

out uvec2 pickId;

void main() { pickId = uvec2(uItem + 1u, uFirstTriangle + uint(gl_PrimitiveID)); }
