/* status.c - messages for nrm_status. */
#include "nrm/status.h"

const char *nrm_strerror(nrm_status st)
{
    switch (st) {
    case NRM_OK: return "success";
    case NRM_E_ARG: return "argument out of range";
    case NRM_E_UNKNOWN: return "unknown method or format name";
    case NRM_E_UNSUPPORTED: return "not supported on this CPU or in this format";
    case NRM_E_NOMEM: return "out of memory";
    case NRM_E_RANGE: return "value outside the representable range";
    }
    return "unknown status";
}
