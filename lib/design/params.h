/* params.h: named coefficient sets (data/params/NAME.txt): the paper's
 * "Values of coefficients", tunable by users. */
#ifndef MV_PARAMS_H
#define MV_PARAMS_H

#include <stdio.h>

#include "base/err.h"

#define MV_PARAM_MAXVAL 4
#define MV_PARAM_MAX 96

typedef struct {
	char key[32];
	double v[MV_PARAM_MAXVAL];
	int n;
} mv_param;

typedef struct {
	mv_param p[MV_PARAM_MAX];
	int n;
	char source[512];   /* the defaults file, for provenance */
} mv_params;

/* Reads a file.  define = 1: keys are created (the defaults file);
 * define = 0: every key must exist with the same number of values. */
int mv_params_read(mv_params *p, const char *path, int define, mv_err *e);
/* Loads data/params/default.txt. */
int mv_params_defaults(mv_params *p, mv_err *e);
/* "key=v[,v...]" override of an existing key. */
int mv_params_set(mv_params *p, const char *keyval, mv_err *e);
/* The same, messages prefixed with where instead of "--param". */
int mv_params_set_from(mv_params *p, const char *keyval, const char *where, mv_err *e);
/* Every key, one "key value ..." line each, every value in the fewest
 * digits that read back to it exactly. */
int mv_params_write(const mv_params *p, FILE *f, mv_err *e);
/* Value(s) of a key; NULL if unknown. */
const mv_param *mv_params_find(const mv_params *p, const char *key);
double mv_params_get(const mv_params *p, const char *key);   /* NAN if none */

#endif
