// One car: an instanced quad at its (interpolated) cell position, on the
// straight strip or on the ring (an annulus, one ring per row, row 0
// outermost, driving clockwise from the top).
layout(location = 0) in vec2 corner;     // -0.5 .. 0.5
layout(location = 1) in vec2 cell;       // x along the road, y the row (cells)
layout(location = 2) in vec3 colour;
uniform vec2 cells;                      // N, K
uniform vec4 area;                       // strip: the road's rectangle in NDC
uniform vec2 car_size;                   // strip: of a cell, 0..1
uniform int ring_view;                   // 0 strip, 1 ring
uniform vec2 viewport;                   // pixels
uniform vec3 ring;                       // centre x, y and the outer radius, pixels
uniform vec2 car_pixels;                 // the car's size on screen, pixels
uniform float lane_px;                   // ring: the width of a row, pixels
out vec2 local;
out vec3 tint;
void main()
{
    local = corner * 2.0;
    tint = colour;
    if (ring_view == 0) {
        vec2 p = (cell + 0.5 + corner * car_size) / cells;
        // Row 0 at the bottom of the road, as the lanes' y grows to the left.
        gl_Position = vec4(mix(area.x, area.z, p.x), mix(area.y, area.w, p.y), 0.0, 1.0);
        return;
    }
    float a = 6.2831853 * (cell.x + 0.5) / cells.x;
    float r = ring.z - (cell.y + 0.5) * lane_px;
    vec2 normal = vec2(sin(a), cos(a));
    vec2 along = vec2(cos(a), -sin(a));
    vec2 px = ring.xy + normal * r + along * corner.x * car_pixels.x
              + normal * corner.y * car_pixels.y;
    gl_Position = vec4(px / viewport * 2.0 - 1.0, 0.0, 1.0);
}
