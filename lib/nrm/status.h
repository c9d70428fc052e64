/* nrm/status.h - error reporting for every libnormal call that can fail.
 *
 * Functions that can fail return an nrm_status; NRM_OK is zero so that
 * `if (st) ...` reads naturally.  nrm_strerror() gives a one-line message. */
#ifndef NRM_STATUS_H
#define NRM_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

typedef enum nrm_status {
    NRM_OK = 0,
    NRM_E_ARG,          /* an argument is out of its documented range */
    NRM_E_UNKNOWN,      /* a method or format name that libnormal does not know */
    NRM_E_UNSUPPORTED,  /* the combination exists but is not offered (e.g. a SIMD path this CPU lacks) */
    NRM_E_NOMEM,        /* an allocation failed */
    NRM_E_RANGE         /* a value is outside what the method or format can represent */
} nrm_status;

/* Static, never-NULL description of st; unknown values give "unknown status". */
const char *nrm_strerror(nrm_status st);

#ifdef __cplusplus
}
#endif

#endif
