// The overlay image, one texel per framebuffer pixel (no filtering, so text stays sharp). Its
// rows are stored bottom-up, as gl_FragCoord counts them; uBottom is the framebuffer row that
// holds the image's bottom row, so the image hangs from its top edge, and uLeft the column of
// its left edge.
uniform sampler2D uOverlay;
uniform int uBottom;
uniform int uLeft;

out vec4 fragColour;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy) - ivec2(uLeft, uBottom);
    ivec2 size = textureSize(uOverlay, 0);
    if (pixel.x < 0 || pixel.y < 0 || pixel.x >= size.x || pixel.y >= size.y) {
        discard;
    }
    fragColour = texelFetch(uOverlay, pixel, 0);
}
