in vec3 vPosition;
in vec3 vNormal;
in vec4 vColour;
in vec2 vTexcoord;
in vec3 vGouraud;
flat in vec3 vFlatPosition;

uniform int uStyle;
// Kd of this item: the material's, or a part's own colour (see DrawItem::litInOwnColour).
uniform vec3 uDiffuse;
uniform mat3 uNormalMatrix;
uniform usamplerBuffer uChessClasses;  // one 0/1 per triangle
uniform samplerBuffer uFaceNormals;    // one object-space unit normal per triangle
uniform sampler2D uTexture;
uniform bool uHasTexcoords;
uniform vec3 uChessColours[2];
uniform int uSelectedTriangle;  // -1: none in this item
uniform bool uHighlighted;      // the selected object of an array

out vec4 fragColour;

const int kSolid = 0;
const int kChess = 1;
const int kFlatLit = 2;
const int kGouraudLit = 3;
const int kTextureUnlit = 4;
const int kTextureFlatLit = 5;
const int kTextureGouraudLit = 6;
const int kPhongLit = 7;

vec3 faceNormal() {
    vec3 n = uNormalMatrix * texelFetch(uFaceNormals, gl_PrimitiveID).xyz;
    return gl_FrontFacing ? n : -n;
}

vec3 smoothNormal() { return gl_FrontFacing ? vNormal : -vNormal; }

void main() {
    if (gl_PrimitiveID == uSelectedTriangle) {
        fragColour = vec4(1.0, 1.0, 0.0, 1.0);
        return;
    }
    bool textured = uHasTexcoords &&
        (uStyle == kTextureUnlit || uStyle == kTextureFlatLit || uStyle == kTextureGouraudLit);
    // Lit textured modes: the texel modulates the lighting of a white material (GL_MODULATE).
    vec3 texel = textured ? texture(uTexture, vTexcoord).rgb : vec3(1.0);
    vec3 diffuse = textured ? vec3(1.0) : uDiffuse;
    vec3 colour;
    if (uStyle == kSolid) {
        colour = vColour.rgb;
    } else if (uStyle == kChess) {
        colour = uChessColours[texelFetch(uChessClasses, gl_PrimitiveID).r & 1u];
    } else if (uStyle == kTextureUnlit) {
        colour = textured ? texel : vGouraud;
    } else if (uStyle == kFlatLit || uStyle == kTextureFlatLit) {
        // Every input is constant over the triangle, so is the colour.
        colour = shade(vFlatPosition, faceNormal(), diffuse) * texel;
    } else if (uStyle == kGouraudLit || uStyle == kTextureGouraudLit) {
        colour = vGouraud * texel;
    } else {
        colour = shade(vPosition, smoothNormal(), uDiffuse);
    }
    if (uHighlighted) {
        colour = mix(colour, vec3(1.0, 0.55, 0.1), 0.35);
    }
    fragColour = vec4(colour, 1.0);
}
