// Toon (cel) shading: the diffuse term in three flat bands, a hard-edged highlight, and a dark
// rim where the surface turns away from the eye.
void main() {
    vec3 N = normalize(normal);
    vec3 O = normalize(eye - position);
    vec3 colour = vec3(0.0);
    for (int i = 0; i < 2; ++i) {
        if (!light[i].on) {
            continue;
        }
        vec3 L = light[i].position.w == 0.0 ? light[i].position.xyz
                                            : normalize(light[i].position.xyz - position);
        float cosAlpha = max(dot(N, L), 0.0);
        float band = cosAlpha > 0.8 ? 1.0 : cosAlpha > 0.4 ? 0.6 : cosAlpha > 0.05 ? 0.3 : 0.0;
        colour += light[i].ambient * Ka + light[i].diffuse * Kd * band;
        float cosBeta = max(dot(reflect(-L, N), O), 0.0);
        if (cosAlpha > 0.0 && pow(cosBeta, shininess) > 0.5) {
            colour += light[i].specular * Ks;
        }
    }
    if (dot(N, O) < 0.25) {
        colour *= 0.35;  // the outline
    }
    colour = min(colour, vec3(1.0));
    if (hasTexture) {
        colour *= texture(textureMap, texcoord).rgb;
    }
    fragColour = vec4(colour, 1.0);
}
