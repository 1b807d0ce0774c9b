// The installed headers compile as C++ and link from C++: the core and the
// render library through `pkg-config --cflags --libs jamscope-render`.
#include <jamscope/jamscope.h>
#include <jamscope/jamscope_render.h>

#include <cstdio>

int main()
{
    std::printf("%s %s\n", jam_version(), jam_style_name(JAM_STYLE_PAPER));
    return 0;
}
