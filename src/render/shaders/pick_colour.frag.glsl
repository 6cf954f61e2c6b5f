// The pick buffer view (key b): each triangle in the colour of its id by the seed's 24-bit
// scheme (scene/pick_colour.hpp): bits 16..23 red, 8..15 green, 0..7 blue. The id is the
// frame's running triangle number, uFirstId being the first triangle of this draw item; it
// wraps below 0xFFFFFF, white, which stays "nothing" (the cleared background).
uniform uint uFirstId;

flat in uint vTriangle;

out vec4 fragColour;

void main() {
    uint id = (uFirstId + vTriangle) % 16777215u;
    fragColour = vec4(float((id >> 16) & 255u), float((id >> 8) & 255u), float(id & 255u), 255.0) /
                 255.0;
}
