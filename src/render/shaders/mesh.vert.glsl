// One fill style per program (render/mesh_programs.cpp defines which, see mesh.frag): each
// computes and outputs only what its own style needs.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColour;
layout(location = 3) in vec2 aTexcoord;

uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;
uniform bool uUseVertexColour;
uniform vec3 uColour;

#if defined(SOLID) || defined(TEXTURED_UNLIT)
out vec4 vColour;
#endif
#ifdef FLAT_LIT
// Flat shading lights each triangle at its provoking vertex, so the colour is constant.
flat out vec3 vFlatPosition;
flat out vec3 vFlatDiffuse;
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

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
#ifdef SOLID
    vColour = uUseVertexColour ? aColour : vec4(uColour, 1.0);
#endif
#ifdef TEXTURED_UNLIT
    vColour = uUseVertexColour ? aColour : vec4(1.0);
#endif
#ifdef FLAT_LIT
    vFlatPosition = world.xyz;
    vFlatDiffuse = vertexDiffuse(uUseVertexColour, aColour.rgb);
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
