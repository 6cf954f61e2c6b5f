// The seed's reflection model, per RGB channel, summed over the lights that are on, clamped to 1:
//   I = Il_a * Ka + Il_d * Kd * cos(alpha) + Il_s * Ks * cos^n(beta)
// alpha: between the normal N and the direction L to the light; beta: between the reflected
// ray R and the direction O to the observer. A light with position.w == 0 is at infinity.
struct Light {
    bool enabled;
    vec4 position;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};

struct Material {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float shininess;
};

uniform Light uLights[2];
uniform Material uMaterial;
uniform vec3 uEye;

vec3 shade(vec3 position, vec3 normal, vec3 diffuseColour) {
    vec3 N = normalize(normal);
    vec3 O = normalize(uEye - position);
    vec3 intensity = vec3(0.0);
    for (int i = 0; i < 2; ++i) {
        if (!uLights[i].enabled) {
            continue;
        }
        vec3 L = uLights[i].position.w == 0.0 ? normalize(uLights[i].position.xyz)
                                              : normalize(uLights[i].position.xyz - position);
        float cosAlpha = max(dot(N, L), 0.0);
        intensity += uLights[i].ambient * uMaterial.ambient;
        intensity += uLights[i].diffuse * diffuseColour * cosAlpha;
        if (cosAlpha > 0.0) {
            vec3 R = reflect(-L, N);
            float cosBeta = max(dot(R, O), 0.0);
            intensity += uLights[i].specular * uMaterial.specular * pow(cosBeta, uMaterial.shininess);
        }
    }
    return min(intensity, vec3(1.0));
}
