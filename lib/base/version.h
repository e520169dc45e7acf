/* version.h: the release of mvtools, as --version and the files it
 * writes name it. */
#ifndef MV_VERSION_H
#define MV_VERSION_H

#define MV_VERSION "0.1.0"

#endif
