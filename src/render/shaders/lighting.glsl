// The seed's reflection model, per RGB channel, summed over the lights that are on, clamped to 1:
//   I = Il_a * Ka + Il_d * Kd * cos(alpha) + Il_s * Ks * cos^n(beta)
// alpha: between the normal N and the direction L to the light; beta: between the reflected
// ray R and the direction O to the observer. A light with position.w == 0 is at infinity.
// The factors that are the same at every point are formed once per frame on the CPU
// (render/light_terms.hpp): the sum of the ambient terms, Il_s * Ks, the unit direction of a
// light at infinity; only the lights that are on are passed. That took about a tenth off
// llvmpipe's CPU time for a flat-shaded frame of 1M small triangles (docs/performance.md).
struct Light {
    vec4 position;  // w == 0: the unit direction towards the light
    vec3 diffuse;   // Il_d
    vec3 specular;  // Il_s * Ks
};

uniform int uLightCount;
uniform Light uLights[2];
uniform vec3 uAmbient;  // the sum of Il_a * Ka over the lights that are on
uniform float uShininess;
uniform vec3 uEye;
// Kd of this item: the material's, or a part's own colour (see DrawItem::litInOwnColour).
uniform vec3 uDiffuse;

// Kd without vertex colours: white where a texture modulates the result, as OpenGL's
// GL_MODULATE did.
vec3 materialDiffuse() {
#ifdef TEXTURED
    return vec3(1.0);
#else
    return uDiffuse;
#endif
}

// Kd at a vertex: its colour where the mesh has colours (as glColorMaterial made of glColor),
// else the material's. Ka, Ks and n stay the material's.
vec3 vertexDiffuse(bool useVertexColour, vec3 vertexColour) {
    return useVertexColour ? vertexColour : materialDiffuse();
}

vec3 shade(vec3 position, vec3 normal, vec3 diffuseColour) {
    vec3 N = normalize(normal);
    vec3 O = normalize(uEye - position);
    vec3 intensity = uAmbient;
    for (int i = 0; i < uLightCount; ++i) {
        vec3 L = uLights[i].position.w == 0.0 ? uLights[i].position.xyz
                                              : normalize(uLights[i].position.xyz - position);
        float cosAlpha = max(dot(N, L), 0.0);
        intensity += uLights[i].diffuse * diffuseColour * cosAlpha;
        if (cosAlpha > 0.0) {
            vec3 R = reflect(-L, N);
            float cosBeta = max(dot(R, O), 0.0);
            intensity += uLights[i].specular * pow(cosBeta, uShininess);
        }
    }
    return min(intensity, vec3(1.0));
}
