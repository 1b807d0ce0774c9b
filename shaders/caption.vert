// The caption: a textured quad at the top of the frame.
layout(location = 0) in vec2 corner;
uniform vec4 rect;                       // x0, y0, x1, y1 in NDC
out vec2 uv;
void main()
{
    vec2 p = corner + 0.5;
    gl_Position = vec4(mix(rect.x, rect.z, p.x), mix(rect.y, rect.w, p.y), 0.0, 1.0);
    uv = vec2(p.x, 1.0 - p.y);
}
