// P4 exercise, second try: the diffuse term fixed. The interpolated normal is normalised, and
// cos(alpha) is clamped at 0, so a light behind the surface takes nothing away. What compare
// still finds is the specular term, not written yet.
void main() {
    vec3 intensity = vec3(0.0);
    for (int i = 0; i < 2; ++i) {
        if (!light[i].on) {
            continue;
        }
        vec3 L = light[i].position.w == 0.0 ? light[i].position.xyz
                                            : normalize(light[i].position.xyz - position);
        float cosAlpha = max(dot(normalize(normal), L), 0.0);
        intensity += light[i].ambient * Ka + light[i].diffuse * Kd * cosAlpha;
    }
    fragColour = vec4(intensity, 1.0);
}
