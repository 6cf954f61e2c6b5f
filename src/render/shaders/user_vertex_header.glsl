
// Only in a vertex shader: the vertex as the mesh stores it, and the matrices. Before your main
// runs, position, normal, texcoord and Kd already hold this vertex's values and gl_Position is
// set, so change only what you want to change.
layout(location = 0) in vec3 vertexPosition;  // object space
layout(location = 1) in vec3 vertexNormal;    // object space
layout(location = 2) in vec4 vertexColour;
layout(location = 3) in vec2 vertexTexcoord;
uniform mat4 modelView;     // object to eye space
uniform mat3 normalMatrix;  // object to eye space, for normals
uniform mat4 projection;    // eye to clip space: gl_Position = projection * vec4(position, 1.0)
