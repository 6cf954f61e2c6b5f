// What igstudio gives your shader. This header comes before your file, so do not declare these
// names again; your file starts with your own code (no #version line needed).
// Everything is in eye space, as in the seed's OpenGL: the eye is at the origin, looking down -z.
// A fragment shader sets fragColour from them. A vertex shader (--vertex-shader) may change
// position, normal, texcoord and Kd before the fragment shader gets them.

// The point being shaded
vec3 position;  // P
vec3 normal;    // N, turned towards the eye; interpolated, so not unit length: normalize it
vec2 texcoord;  // (u, v); v = 0 is the image's bottom row
vec3 Kd;        // diffuse reflectance: the material's, the mesh's vertex colour where it has
                // colours, white where a texture modulates the result (F6, F7)

// The material: the seed's Ka, Ks and n (Kd is above)
uniform vec3 Ka;
uniform vec3 Ks;
uniform float shininess;

// The two lights: light 0 white at infinity (key J), light 1 magenta at a point (key K)
struct Light {
    bool on;
    vec4 position;  // eye space; w == 0: the unit direction towards a light at infinity
    vec3 ambient;   // Il_a
    vec3 diffuse;   // Il_d
    vec3 specular;  // Il_s
};
uniform Light light[2];

// The texture: hasTexture is true in the textured styles (F6, F7) on a mesh with texture
// coordinates; multiply your lighting by texture(textureMap, texcoord).rgb there.
bool hasTexture;
uniform sampler2D textureMap;

const vec3 eye = vec3(0.0);  // the eye: the origin of eye space
uniform float time;          // seconds on the viewer's clock (it runs while the animation does)
uniform vec2 frameSize;      // the frame's width and height in pixels

vec4 fragColour;  // your result: rgb in 0..1 (alpha is not used)
