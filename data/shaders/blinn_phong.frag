// Blinn-Phong: the highlight from the half vector H between L and O instead of the reflected
// ray R (cos(N, H) instead of cos(R, O)). The highlight is wider for the same n, so n is
// multiplied by 4 to keep its size near the seed's.
void main() {
    vec3 N = normalize(normal);
    vec3 O = normalize(eye - position);
    vec3 intensity = vec3(0.0);
    for (int i = 0; i < 2; ++i) {
        if (!light[i].on) {
            continue;
        }
        vec3 L = light[i].position.w == 0.0 ? light[i].position.xyz
                                            : normalize(light[i].position.xyz - position);
        float cosAlpha = max(dot(N, L), 0.0);
        intensity += light[i].ambient * Ka + light[i].diffuse * Kd * cosAlpha;
        if (cosAlpha > 0.0) {
            vec3 H = normalize(L + O);
            intensity += light[i].specular * Ks * pow(max(dot(N, H), 0.0), 4.0 * shininess);
        }
    }
    vec3 colour = min(intensity, vec3(1.0));
    if (hasTexture) {
        colour *= texture(textureMap, texcoord).rgb;
    }
    fragColour = vec4(colour, 1.0);
}
