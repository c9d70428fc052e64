/* nrm/version.h - libnormal's version (semantic: a major bump breaks the API). */
#ifndef NRM_VERSION_H
#define NRM_VERSION_H

#define NRM_VERSION_MAJOR 0
#define NRM_VERSION_MINOR 4
#define NRM_VERSION_PATCH 0
#define NRM_VERSION_STRING "0.4.0"

#endif
