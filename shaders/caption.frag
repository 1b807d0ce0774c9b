// Text drawn by cairo into a texture: premultiplied BGRA.
in vec2 uv;
uniform sampler2D text;
out vec4 frag;
void main()
{
    vec4 t = texture(text, uv);
    frag = vec4(t.b, t.g, t.r, t.a);
}
