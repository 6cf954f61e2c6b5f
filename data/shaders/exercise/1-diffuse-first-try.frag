// P4 exercise, first try: the ambient and diffuse terms of the seed's equation,
//   I = Il_a * Ka + Il_d * Kd * cos(alpha)
// with two mistakes docs/your-own-shader.md finds with `igstudio compare`.
void main() {
    vec3 intensity = vec3(0.0);
    for (int i = 0; i < 2; ++i) {
        if (!light[i].on) {
            continue;
        }
        vec3 L = light[i].position.w == 0.0 ? light[i].position.xyz
                                            : normalize(light[i].position.xyz - position);
        intensity += light[i].ambient * Ka + light[i].diffuse * Kd * dot(normal, L);
    }
    fragColour = vec4(intensity, 1.0);
}
