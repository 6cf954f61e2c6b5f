// Deliberately wrong: the seed's equation with one mistake a student could make. R is the
// reflection of L itself instead of -L, so the highlight shows on the far side of the object,
// where no highlight should be. `igstudio compare --shader data/shaders/wrong_highlight.frag`
// fails and names the pixel where the difference is largest.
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
            vec3 R = reflect(L, N);  // the mistake: reflect(-L, N)
            intensity += light[i].specular * Ks * pow(max(dot(R, O), 0.0), shininess);
        }
    }
    vec3 colour = min(intensity, vec3(1.0));
    if (hasTexture) {
        colour *= texture(textureMap, texcoord).rgb;
    }
    fragColour = vec4(colour, 1.0);
}
