// The eye-space normal as a colour: x, y, z from -1..1 to red, green, blue 0..1. A surface
// facing the eye is blue-violet, one facing right is pink, one facing up is light green.
void main() {
    fragColour = vec4(normalize(normal) * 0.5 + 0.5, 1.0);
}
