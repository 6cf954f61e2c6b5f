layout(location = 0) in vec3 aPosition;
layout(location = 2) in vec4 aColour;

uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform bool uUseVertexColour;
uniform vec3 uColour;
uniform float uPointSize;

out vec3 vColour;

void main() {
    vColour = uUseVertexColour ? aColour.rgb : uColour;
    gl_PointSize = uPointSize;
    gl_Position = uViewProjection * uModel * vec4(aPosition, 1.0);
}
