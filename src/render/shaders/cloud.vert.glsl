// The points of a point cloud (a mesh without triangles): Kd is the file's colour where it has
// colours, and a point is lit by the seed's model where it has a normal and the style is lit,
// from the side the viewer sees (a scan's normals point either way).
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColour;

uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;
uniform bool uUseVertexColour;
uniform bool uLit;
uniform float uPointSize;

out vec3 vColour;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vec3 diffuse = vertexDiffuse(uUseVertexColour, aColour.rgb);
    vec3 normal = uNormalMatrix * aNormal;
    // A cloud without normals has zero ones (no faces to take them from): shown unlit.
    if (uLit && dot(normal, normal) > 0.0) {
        vColour = shade(world.xyz, dot(normal, uEye - world.xyz) < 0.0 ? -normal : normal,
                        diffuse);
    } else {
        vColour = diffuse;
    }
    gl_PointSize = uPointSize;
    gl_Position = uViewProjection * world;
}
