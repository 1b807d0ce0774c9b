// One car: an instanced quad at its (interpolated) cell position.
layout(location = 0) in vec2 corner;     // -0.5 .. 0.5
layout(location = 1) in vec2 cell;       // x along the road, y the row (cells)
layout(location = 2) in vec3 colour;
uniform vec2 cells;                      // N, K
uniform vec4 area;                       // the road's rectangle in NDC: x0, y0, x1, y1
uniform vec2 car_size;                   // of a cell, 0..1
out vec2 local;
out vec3 tint;
void main()
{
    vec2 p = (cell + 0.5 + corner * car_size) / cells;
    // Row 0 at the bottom of the road, as the lanes' y grows to the left.
    vec2 ndc = vec2(mix(area.x, area.z, p.x), mix(area.y, area.w, p.y));
    gl_Position = vec4(ndc, 0.0, 1.0);
    local = corner * 2.0;
    tint = colour;
}
