// Asphalt, white edges, and dashed markings between the rows: a straight
// strip, or an annulus for the ring view.
uniform vec2 cells;                      // N, K
uniform vec4 area_px;                    // strip: the road's rectangle in pixels
uniform float cell_px;                   // strip: pixels of one cell along the road
uniform int ring_view;
uniform vec3 ring;                       // ring: centre x, y and the outer radius
uniform float lane_px;                   // ring: the width of a row
out vec4 frag;
void main()
{
    vec2 f = gl_FragCoord.xy;
    vec3 paper = vec3(0.96, 0.96, 0.94), c = vec3(0.33, 0.34, 0.36);
    float across, width, along;
    if (ring_view == 0) {
        across = f.y - area_px.y;
        width = area_px.w - area_px.y;
        along = (f.x - area_px.x) / (cell_px * 2.0);
    } else {
        vec2 d = f - ring.xy;
        across = ring.z - length(d);
        width = lane_px * cells.y;
        along = atan(d.x, d.y) / 6.2831853 * cells.x / 2.0;
    }
    if (across < -2.0 || across > width + 2.0) {
        frag = vec4(paper, 1.0);
        return;
    }
    float lane = across / width * cells.y;
    if (min(across, width - across) < 1.5)
        c = vec3(0.95);
    float k = fract(lane);
    float dist = min(k, 1.0 - k) * width / cells.y;
    if (lane > 0.5 && lane < cells.y - 0.5 && dist < 0.75 && fract(along) < 0.5)
        c = vec3(0.9, 0.9, 0.85);
    frag = vec4(c, 1.0);
}
