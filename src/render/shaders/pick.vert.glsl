// The ID pass (Renderer's drawIds), drawn from the layout in which each triangle's last vertex
// is its own (core/per_triangle_layout.hpp): the flat id is the triangle's.
layout(location = 0) in vec3 aPosition;
layout(location = 8) in uint aTriangle;  // the mesh triangle whose last vertex this is

uniform mat4 uModel;
uniform mat4 uViewProjection;

flat out uint vTriangle;

void main() {
    vTriangle = aTriangle;
    gl_Position = uViewProjection * uModel * vec4(aPosition, 1.0);
}
