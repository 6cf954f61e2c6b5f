layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColour;
layout(location = 3) in vec2 aTexcoord;

uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;
uniform int uStyle;
uniform bool uUseVertexColour;
uniform vec3 uColour;
uniform vec3 uDiffuse;
uniform bool uHasTexcoords;

out vec3 vPosition;
out vec3 vNormal;
out vec4 vColour;
out vec2 vTexcoord;
out vec3 vGouraud;
// Flat shading lights each triangle once, at its provoking vertex, so the colour is constant.
flat out vec3 vFlatPosition;

const int kGouraudLit = 3;
const int kTextureUnlit = 4;
const int kTextureGouraudLit = 6;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vPosition = world.xyz;
    vFlatPosition = world.xyz;
    vNormal = uNormalMatrix * aNormal;
    vColour = uUseVertexColour ? aColour : vec4(uColour, 1.0);
    vTexcoord = aTexcoord;
    vGouraud = vec3(0.0);
    // A texture modulates the lit colour of a white material (Kd = 1), as OpenGL's GL_MODULATE
    // did; without texture coordinates the object is lit with its material instead, and the
    // unlit texture mode falls back to Gouraud.
    bool textured = uHasTexcoords && (uStyle == kTextureUnlit || uStyle == kTextureGouraudLit);
    if (uStyle == kGouraudLit || uStyle == kTextureGouraudLit ||
        (uStyle == kTextureUnlit && !textured)) {
        vGouraud = shade(vPosition, vNormal, textured ? vec3(1.0) : uDiffuse);
    }
    gl_Position = uViewProjection * world;
}
