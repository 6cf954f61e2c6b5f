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

#ifdef SOLID
out vec4 vColour;
#endif
#ifdef FLAT_LIT
// Flat shading lights each triangle at its provoking vertex, so the colour is constant.
flat out vec3 vFlatPosition;
#endif
#ifdef GOURAUD_LIT
out vec3 vGouraud;
#endif
#ifdef PHONG_LIT
out vec3 vPosition;
out vec3 vNormal;
#endif
#ifdef TEXTURED
out vec2 vTexcoord;
#endif

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
#ifdef SOLID
    vColour = uUseVertexColour ? aColour : vec4(uColour, 1.0);
#endif
#ifdef FLAT_LIT
    vFlatPosition = world.xyz;
#endif
#ifdef GOURAUD_LIT
    vGouraud = shade(world.xyz, uNormalMatrix * aNormal, materialDiffuse());
#endif
#ifdef PHONG_LIT
    vPosition = world.xyz;
    vNormal = uNormalMatrix * aNormal;
#endif
#ifdef TEXTURED
    vTexcoord = aTexcoord;
#endif
    gl_Position = uViewProjection * world;
}
