// A rounded rectangle with an anti-aliased edge and a soft vertical shade.
in vec2 local;
in vec3 tint;
uniform vec2 car_pixels;                 // the car's size on screen, pixels
out vec4 frag;
void main()
{
    vec2 half_size = car_pixels * 0.5;
    vec2 p = local * half_size;
    float r = min(half_size.x, half_size.y) * 0.45;
    vec2 q = abs(p) - (half_size - r);
    float d = length(max(q, 0.0)) + min(max(q.x, q.y), 0.0) - r;
    float alpha = clamp(0.5 - d, 0.0, 1.0);
    float shade = 1.0 - 0.25 * (local.y * 0.5 + 0.5);
    frag = vec4(tint * shade, alpha);
}
