// igstudio's main of a user program's fragment stage, after the user's code (see
// render/user_shader.cpp): it fills the header's inputs as the built-in styles form them
// (mesh.frag), runs the user's main, and marks a picked triangle or object as they do.
#if defined(USER_FLAT)
flat in vec3 igPosition;
flat in vec3 igKdOut;
flat in vec3 igFaceNormal;  // eye space, the triangle's (user_stage.vert)
in vec2 igTexcoord;
#elif defined(USER_SMOOTH)
in vec3 igPosition;
in vec3 igNormal;
in vec3 igKdOut;
in vec2 igTexcoord;
#else
in vec3 igFront;
in vec3 igBack;
in vec2 igTexcoord;
#endif
uniform bool igHasTexture;
// The picked triangle is drawn again over the fill, alone, with this set (as in mesh.frag).
uniform bool igSelectedTriangle;
uniform bool igHighlighted;  // the selected object of an array

out vec4 igColour;

void main() {
    vec3 colour;
#if defined(USER_FLAT) || defined(USER_SMOOTH)
#if defined(USER_FLAT)
    // Every input but the texture coordinates is constant over the triangle, as in F3 and F6.
    normal = igFaceNormal;
#else
    normal = igNormal;
#endif
    normal = gl_FrontFacing ? normal : -normal;
    position = igPosition;
    texcoord = igTexcoord;
    Kd = igKdOut;
    hasTexture = igHasTexture;
    fragColour = vec4(0.0, 0.0, 0.0, 1.0);
    igUserFragmentMain();
    colour = fragColour.rgb;
#else
    colour = gl_FrontFacing ? igFront : igBack;
    if (igHasTexture) {
        colour *= texture(textureMap, igTexcoord).rgb;
    }
#endif
    if (igSelectedTriangle) {
        colour = vec3(1.0, 1.0, 0.0);
    } else if (igHighlighted) {
        colour = mix(colour, vec3(1.0, 0.55, 0.1), 0.35);
    }
    igColour = vec4(colour, 1.0);
}
