// Writes (draw item + 1, triangle): 0 in the first channel is the cleared "nothing" value.
uniform uint uItem;

flat in uint vTriangle;

out uvec2 pickId;

void main() { pickId = uvec2(uItem + 1u, vTriangle); }
