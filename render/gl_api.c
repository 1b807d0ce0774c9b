/* Loading the OpenGL entry points (gl_api.h). */
#include <stdbool.h>
#include <stddef.h>

#include "gl_api.h"

bool jam_gl_api_load(struct gl_api *api, gl_lookup lookup)
{
    bool ok = true;
#define X(name)                                                    \
    api->name = (__typeof__(api->name))lookup("gl" #name);          \
    ok = ok && api->name != NULL;
    JAM_GL_FUNCS(X)
#undef X
    return ok;
}
