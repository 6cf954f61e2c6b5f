// One fill style per program, chosen by one of SOLID, CHESS, FLAT_LIT, GOURAUD_LIT, PHONG_LIT,
// and TEXTURED where a texture modulates the colour (alone: the texture unlit). One program with
// a uniform branch per style made every style's frame 1.4-1.65x as long on llvmpipe: code
// behind a branch not taken still costs much of its time there, and the linker keeps every
// output that any branch reads (docs/performance.md).
#ifdef SOLID
in vec4 vColour;
#endif
#ifdef CHESS
uniform usamplerBuffer uChessClasses;  // one 0/1 per triangle
uniform vec3 uChessColours[2];
#endif
#ifdef FLAT_LIT
flat in vec3 vFlatPosition;
flat in vec3 vFlatDiffuse;
uniform samplerBuffer uFaceNormals;  // one object-space unit normal per triangle
uniform mat3 uNormalMatrix;
#endif
#ifdef GOURAUD_LIT
in vec3 vGouraudFront;
#ifndef FRONT_ONLY
in vec3 vGouraudBack;
#endif
#endif
#ifdef PHONG_LIT
in vec3 vPosition;
in vec3 vNormal;
in vec3 vDiffuse;
#endif
#ifdef TEXTURED
in vec2 vTexcoord;
uniform sampler2D uTexture;
#endif

uniform int uSelectedTriangle;  // -1: none in this item
uniform bool uHighlighted;      // the selected object of an array

out vec4 fragColour;

// Both sides of an open mesh are lit: the normal turned towards the viewer.
vec3 towardsViewer(vec3 normal) { return gl_FrontFacing ? normal : -normal; }

vec3 styleColour() {
#if defined(SOLID)
    return vColour.rgb;
#elif defined(CHESS)
    return uChessColours[texelFetch(uChessClasses, gl_PrimitiveID).r & 1u];
#elif defined(FLAT_LIT)
    // Every input is constant over the triangle, so is the colour.
    vec3 normal = uNormalMatrix * texelFetch(uFaceNormals, gl_PrimitiveID).xyz;
    return shade(vFlatPosition, towardsViewer(normal), vFlatDiffuse);
#elif defined(GOURAUD_LIT)
#ifdef FRONT_ONLY
    return vGouraudFront;
#else
    return gl_FrontFacing ? vGouraudFront : vGouraudBack;
#endif
#elif defined(PHONG_LIT)
    return shade(vPosition, towardsViewer(vNormal), vDiffuse);
#else
    return vec3(1.0);
#endif
}

void main() {
    if (gl_PrimitiveID == uSelectedTriangle) {
        fragColour = vec4(1.0, 1.0, 0.0, 1.0);
        return;
    }
    vec3 colour = styleColour();
#ifdef TEXTURED
    colour *= texture(uTexture, vTexcoord).rgb;
#endif
    if (uHighlighted) {
        colour = mix(colour, vec3(1.0, 0.55, 0.1), 0.35);
    }
    fragColour = vec4(colour, 1.0);
}
