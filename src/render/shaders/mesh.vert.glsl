// One fill style per program (render/mesh_programs.cpp defines which, see mesh.frag): each
// computes and outputs only what its own style needs.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColour;
layout(location = 3) in vec2 aTexcoord;
// Per-triangle data, drawn from the layout in which each triangle's last vertex is its own
// (core/per_triangle_layout.hpp): a `flat` output takes the last vertex's value, so these are
// the triangle's. The same in OpenGL 3.3 and ES 3.0, which has no gl_PrimitiveID.
#ifdef FLAT_LIT
layout(location = 4) in vec3 aFaceNormal;  // object space, unit
#endif
#ifdef CHESS
layout(location = 5) in uint aChessClass;  // 0 or 1
uniform vec3 uChessColours[2];
#endif
#ifdef EDGES
layout(location = 6) in vec3 aCornerA;  // the triangle's first two corners; aPosition the last
layout(location = 7) in vec3 aCornerB;
uniform mat4 uClipFromObject;  // uViewProjection * uModel
uniform vec2 uViewportSize;    // pixels
#endif

uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;
uniform bool uUseVertexColour;
uniform vec3 uColour;

#if defined(SOLID) || defined(TEXTURED_UNLIT)
out vec4 vColour;
#endif
#ifdef CHESS
flat out vec3 vChessColour;
#endif
#ifdef FLAT_LIT
// Flat shading lights each triangle once, at its last vertex with its face normal, for both
// sides (FRONT_ONLY: the front, where back faces are culled); the fragment takes the side it
// sees.
flat out vec3 vFlatFront;
#ifndef FRONT_ONLY
flat out vec3 vFlatBack;
#endif
#endif
#ifdef EDGES
// The triangle's corners in homogeneous window coordinates (see windowCorner).
flat out vec3 vCornerA;
flat out vec3 vCornerB;
flat out vec3 vCornerC;
#endif
#ifdef GOURAUD_LIT
// Both sides are lit at each vertex, the back with the negated normal; the fragment shader picks
// the side it sees (gl_FrontFacing), so an open or inward-facing mesh is never black.
// FRONT_ONLY: the mesh's back faces are culled, so only the front is lit.
out vec3 vGouraudFront;
#ifndef FRONT_ONLY
out vec3 vGouraudBack;
#endif
#endif
#ifdef PHONG_LIT
out vec3 vPosition;
out vec3 vNormal;
out vec3 vDiffuse;
#endif
#ifdef TEXTURED
out vec2 vTexcoord;
#endif

#ifdef EDGES
// A point in homogeneous window coordinates: (x, y) in pixels times w, and w.
vec3 windowCorner(vec3 position) {
    vec4 clip = uClipFromObject * vec4(position, 1.0);
    return vec3((clip.xy + clip.w) * 0.5 * uViewportSize, clip.w);
}
#endif

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
#ifdef SOLID
    vColour = uUseVertexColour ? aColour : vec4(uColour, 1.0);
#endif
#ifdef TEXTURED_UNLIT
    vColour = uUseVertexColour ? aColour : vec4(1.0);
#endif
#ifdef CHESS
    vChessColour = uChessColours[aChessClass & 1u];
#endif
#ifdef FLAT_LIT
    vec3 faceNormal = uNormalMatrix * aFaceNormal;
    vec3 flatDiffuse = vertexDiffuse(uUseVertexColour, aColour.rgb);
    vFlatFront = shade(world.xyz, faceNormal, flatDiffuse);
#ifndef FRONT_ONLY
    vFlatBack = shade(world.xyz, -faceNormal, flatDiffuse);
#endif
#endif
#ifdef EDGES
    vCornerA = windowCorner(aCornerA);
    vCornerB = windowCorner(aCornerB);
    vCornerC = windowCorner(aPosition);
#endif
#ifdef GOURAUD_LIT
    vec3 normal = uNormalMatrix * aNormal;
    vec3 diffuse = vertexDiffuse(uUseVertexColour, aColour.rgb);
    vGouraudFront = shade(world.xyz, normal, diffuse);
#ifndef FRONT_ONLY
    vGouraudBack = shade(world.xyz, -normal, diffuse);
#endif
#endif
#ifdef PHONG_LIT
    vPosition = world.xyz;
    vNormal = uNormalMatrix * aNormal;
    vDiffuse = vertexDiffuse(uUseVertexColour, aColour.rgb);
#endif
#ifdef TEXTURED
    vTexcoord = aTexcoord;
#endif
    gl_Position = uViewProjection * world;
}
