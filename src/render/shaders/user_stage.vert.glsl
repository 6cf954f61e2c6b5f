// igstudio's main of a user program's vertex stage, after the user's code (see render/user_shader.cpp):
// it fills the header's inputs, runs the user's vertex main, and passes on what the fragment
// stage needs. In the Gouraud styles it runs the user's fragment code too, per vertex, for both
// sides, as the built-in Gouraud styles light each vertex (mesh.vert).
uniform mat4 igModel;
uniform mat4 igViewProjection;
uniform bool igUseVertexColour;
uniform vec3 igKd;  // Kd of this item: the material's, a part's own colour, or white (textured)
uniform bool igHasTexture;

#if defined(USER_FLAT)
// The triangle's face normal at its own last vertex (core/per_triangle_layout.hpp, mesh.vert).
layout(location = 4) in vec3 igFaceNormalAttribute;  // object space
flat out vec3 igPosition;
flat out vec3 igKdOut;
flat out vec3 igFaceNormal;
out vec2 igTexcoord;
#elif defined(USER_SMOOTH)
out vec3 igPosition;
out vec3 igNormal;
out vec3 igKdOut;
out vec2 igTexcoord;
#else
out vec3 igFront;
out vec3 igBack;
out vec2 igTexcoord;

// The user's fragment code at this vertex: the texture is applied per fragment afterwards, as
// the built-in Gouraud styles do, so the code sees no texture here.
vec3 igShadeVertex(vec3 P, vec3 N, vec3 diffuse) {
    position = P;
    normal = N;
    Kd = diffuse;
    hasTexture = false;
    fragColour = vec4(0.0, 0.0, 0.0, 1.0);
    igUserFragmentMain();
    return fragColour.rgb;
}
#endif

void main() {
    // The clip position exactly as the built-in styles compute it, so both rasterise alike.
    gl_Position = igViewProjection * (igModel * vec4(vertexPosition, 1.0));
    position = (modelView * vec4(vertexPosition, 1.0)).xyz;
    normal = normalMatrix * vertexNormal;
    texcoord = vertexTexcoord;
    Kd = igUseVertexColour ? vertexColour.rgb : igKd;
    hasTexture = igHasTexture;
    fragColour = vec4(0.0, 0.0, 0.0, 1.0);
    igUserVertexMain();
#if defined(USER_FLAT)
    igPosition = position;
    igKdOut = Kd;
    igFaceNormal = normalMatrix * igFaceNormalAttribute;
#elif defined(USER_SMOOTH)
    igPosition = position;
    igNormal = normal;
    igKdOut = Kd;
#else
    vec3 P = position;
    vec3 N = normal;
    vec3 diffuse = Kd;
    igFront = igShadeVertex(P, N, diffuse);
    igBack = igShadeVertex(P, -N, diffuse);
#endif
    igTexcoord = texcoord;
}
