/*
 * status.c -- status code descriptions and the library version.
 */
#include "drawbar.h"

const char *drawbar_strerror(int status)
{
    switch (status) {
    case DRAWBAR_OK:
        return "success";
    case DRAWBAR_EINVAL:
        return "invalid input: a value is out of its physical range or not "
               "finite";
    case DRAWBAR_ENOEQUIL:
        return "no equilibrium: the pull exceeds the traction limit";
    case DRAWBAR_ENOCONV:
        return "no convergence: the solver did not reach the residual "
               "tolerance";
    case DRAWBAR_ENOMEM:
        return "out of memory";
    case DRAWBAR_EUNKNOWN:
        return "unknown name (parameter or preset)";
    case DRAWBAR_ERANGE:
        return "out of the computable range (e.g. a wheel load that no "
               "entry angle up to 1.4 rad, 80 degrees, can carry)";
    case DRAWBAR_EIO:
        return "input/output error: a file could not be written, synced, "
               "renamed or removed";
    case DRAWBAR_EBUSY:
        return "busy: the output folder is in use by another drawbar run";
    case DRAWBAR_EPHYS:
        return "no physical operating point: the equilibrium found violates "
               "a physical invariant (energy, loads, slips or efficiencies)";
    default:
        return "unknown status";
    }
}

const char *drawbar_version(void)
{
    return DRAWBAR_VERSION;
}
