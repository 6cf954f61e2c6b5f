// The seed's lighting equation (section 4.2.2), per RGB channel, summed over the lights that are
// on and clamped to 1, exactly as igstudio's built-in lit styles compute it:
//   I = Il_a * Ka + Il_d * Kd * cos(alpha) + Il_s * Ks * cos^n(beta)
// `igstudio compare --shader data/shaders/seed_phong.frag` passes in every lit style.
void main() {
    vec3 N = normalize(normal);
    vec3 O = normalize(eye - position);  // towards the observer
    vec3 intensity = vec3(0.0);
    for (int i = 0; i < 2; ++i) {
        if (!light[i].on) {
            continue;
        }
        // Towards the light: its direction when it is at infinity (w == 0).
        vec3 L = light[i].position.w == 0.0 ? light[i].position.xyz
                                            : normalize(light[i].position.xyz - position);
        float cosAlpha = max(dot(N, L), 0.0);
        intensity += light[i].ambient * Ka;
        intensity += light[i].diffuse * Kd * cosAlpha;
        // A light behind the surface adds no highlight.
        if (cosAlpha > 0.0) {
            vec3 R = reflect(-L, N);
            float cosBeta = max(dot(R, O), 0.0);
            intensity += light[i].specular * Ks * pow(cosBeta, shininess);
        }
    }
    vec3 colour = min(intensity, vec3(1.0));
    if (hasTexture) {
        colour *= texture(textureMap, texcoord).rgb;  // GL_MODULATE
    }
    fragColour = vec4(colour, 1.0);
}
