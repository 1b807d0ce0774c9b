/* Status codes and the library version. */
#include "jamscope.h"
#include "jam_version.h"

const char *jam_strerror(enum jam_status status)
{
    switch (status) {
    case JAM_OK: return "success";
    case JAM_EINVAL: return "invalid input";
    case JAM_ERANGE: return "value out of range";
    case JAM_ENOMEM: return "out of memory";
    case JAM_ELIMIT: return "step limit reached";
    case JAM_EIO: return "input/output error";
    case JAM_ENOTSUP: return "not built into this jamscope";
    case JAM_ECANCELED: return "stopped";
    }
    return "unknown status";
}

const char *jam_version(void)
{
    return JAM_VERSION;
}
