// One fill style per program, chosen by one of SOLID, CHESS, FLAT_LIT, GOURAUD_LIT, PHONG_LIT,
// and TEXTURED where a texture modulates the colour (alone: the texture unlit). One program with
// a uniform branch per style made every style's frame 1.4-1.65x as long on llvmpipe: code
// behind a branch not taken still costs much of its time there, and the linker keeps every
// output that any branch reads (docs/performance.md).
#if defined(SOLID) || defined(TEXTURED_UNLIT)
in vec4 vColour;
#endif
#ifdef CHESS
flat in vec3 vChessColour;
#endif
#ifdef FLAT_LIT
flat in vec3 vFlatFront;
#ifndef FRONT_ONLY
flat in vec3 vFlatBack;
#endif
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

#ifdef EDGES
// The lines layer drawn in the fill: each fragment blends in the edge colour by its distance in
// pixels to its triangle's edges, from the triangle's corners (see edgeCoverage).
flat in vec3 vCornerA;
flat in vec3 vCornerB;
flat in vec3 vCornerC;
uniform vec3 uEdgeColour;
#endif

// The picked triangle is drawn again over the fill, alone, with this set (Renderer's fill).
uniform bool uSelectedTriangle;
uniform bool uHighlighted;  // the selected object of an array

out vec4 fragColour;

// Both sides of an open mesh are lit: the normal turned towards the viewer.
vec3 towardsViewer(vec3 normal) { return gl_FrontFacing ? normal : -normal; }

vec3 styleColour() {
#if defined(SOLID)
    return vColour.rgb;
#elif defined(CHESS)
    return vChessColour;
#elif defined(FLAT_LIT)
#ifdef FRONT_ONLY
    return vFlatFront;
#else
    return gl_FrontFacing ? vFlatFront : vFlatBack;
#endif
#elif defined(GOURAUD_LIT)
#ifdef FRONT_ONLY
    return vGouraudFront;
#else
    return gl_FrontFacing ? vGouraudFront : vGouraudBack;
#endif
#elif defined(PHONG_LIT)
    return shade(vPosition, towardsViewer(vNormal), vDiffuse);
#elif defined(TEXTURED)
    // The unlit texture times the vertex colours, where there are any (a glTF's COLOR_0 and
    // base colour factor, an OBJ's Kd); white otherwise.
    return vColour.rgb;
#else
    return vec3(1.0);
#endif
}

#ifdef EDGES
// The distance in pixels from this fragment to the image of the edge from a to b: the line
// through two homogeneous points is their cross product, which holds for a vertex behind the
// eye too. An edge seen end on has no line: infinitely far.
float edgeDistance(vec3 a, vec3 b, vec3 fragment) {
    vec3 line = cross(a, b);
    float scale = length(line.xy);
    return scale > 0.0 ? abs(dot(line, fragment)) / scale : 1e30;
}

// How much of the pixel a one-pixel-wide line along the nearest edge covers: 1 on the edge, 0
// a pixel away. The triangles on both sides of an edge each draw their half, so the line is
// one pixel wide in all, anti-aliased without blending.
float edgeCoverage() {
    vec3 a = vCornerA;
    vec3 b = vCornerB;
    vec3 c = vCornerC;
    vec3 fragment = vec3(gl_FragCoord.xy, 1.0);
    float nearest = min(edgeDistance(a, b, fragment),
                        min(edgeDistance(b, c, fragment), edgeDistance(c, a, fragment)));
    return clamp(1.0 - nearest, 0.0, 1.0);
}
#endif

void main() {
    vec3 colour;
    if (uSelectedTriangle) {
        colour = vec3(1.0, 1.0, 0.0);
    } else {
        colour = styleColour();
#ifdef TEXTURED
        colour *= texture(uTexture, vTexcoord).rgb;
#endif
        if (uHighlighted) {
            colour = mix(colour, vec3(1.0, 0.55, 0.1), 0.35);
        }
    }
#ifdef EDGES
    colour = mix(colour, uEdgeColour, edgeCoverage());
#endif
    fragColour = vec4(colour, 1.0);
}
