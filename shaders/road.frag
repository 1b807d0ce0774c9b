// Asphalt, white edges, and dashed markings between the rows.
uniform vec2 cells;                      // N, K
uniform vec4 area_px;                    // the road's rectangle in pixels: x0, y0, x1, y1
uniform float cell_px;                   // pixels of one cell along the road
out vec4 frag;
void main()
{
    vec2 f = gl_FragCoord.xy;
    if (f.y < area_px.y - 2.0 || f.y > area_px.w + 2.0) {
        frag = vec4(0.96, 0.96, 0.94, 1.0);
        return;
    }
    vec3 c = vec3(0.33, 0.34, 0.36);
    float lane = (f.y - area_px.y) / (area_px.w - area_px.y) * cells.y;
    float edge = min(f.y - area_px.y, area_px.w - f.y);
    if (edge < 1.5)
        c = vec3(0.95);
    float k = fract(lane);
    float dist = min(k, 1.0 - k) * (area_px.w - area_px.y) / cells.y;
    bool dash = fract((f.x - area_px.x) / (cell_px * 2.0)) < 0.5;
    if (lane > 0.5 && lane < cells.y - 0.5 && dist < 0.75 && dash)
        c = vec3(0.9, 0.9, 0.85);
    frag = vec4(c, 1.0);
}
