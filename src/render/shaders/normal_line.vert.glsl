// The normals view (key n): one GL_LINES instance per normal, vertex 0 at the origin, vertex 1
// at the tip. The direction goes through the normal matrix and is normalised in world space,
// so every line is uLength world units long and perpendicular to its surface whatever the
// part's scale.
layout(location = 0) in vec3 aOrigin;
layout(location = 1) in vec3 aDirection;

uniform mat4 uModel;
uniform mat3 uNormalMatrix;
uniform mat4 uViewProjection;
uniform float uLength;
uniform vec3 uColour;

out vec3 vColour;

void main() {
    vec3 origin = (uModel * vec4(aOrigin, 1.0)).xyz;
    vec3 direction = uNormalMatrix * aDirection;
    float size = length(direction);
    vec3 unit = size > 0.0 ? direction / size : vec3(0.0);
    vColour = uColour;
    gl_Position = uViewProjection * vec4(origin + unit * (uLength * float(gl_VertexID)), 1.0);
}
