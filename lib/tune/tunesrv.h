/* tunesrv.h: mv-tune's web server over a tuning session (tune.h): the
 * page, three.js, and the API of mv-tune(1).  The one module that uses
 * libmicrohttpd.
 *
 * It listens on 127.0.0.1 only and answers only requests whose Host is
 * that address (or localhost) at its port, and POSTs whose Origin, when
 * present, is its own: a page of another site cannot drive it.  Bodies
 * are at most MV_TUNESRV_BODY bytes; requests that touch the session are
 * serialised, a change that comes while another is solved is refused
 * (409).  Saves go to a directory fixed at the start, under names the
 * server picks.
 */
#ifndef MV_TUNESRV_H
#define MV_TUNESRV_H

#include "base/err.h"
#include "tune/tune.h"

#define MV_TUNESRV_BODY 4096

typedef struct {
	int port;                /* 0: a free port */
	const char *savedir;     /* saves go here */
	const char *pagedir;     /* index.html, tune.js (data/tune) */
	const char *threedir;    /* libjs-three's folder: build/three.min.js, examples/js/controls */
	const char *provenance;  /* the command line, for saved streams */
	/* Called with one line for every change (may be NULL); serialised. */
	void (*log)(void *ctx, const char *line);
	void *logctx;
} mv_tunesrv_opts;

typedef struct mv_tunesrv mv_tunesrv;

/* Reads the page and three.js and starts serving t (which the server
 * uses from now until mv_tunesrv_stop). */
int mv_tunesrv_start(mv_tunesrv **s, mv_tune *t, const mv_tunesrv_opts *o, mv_err *e);
int mv_tunesrv_port(const mv_tunesrv *s);
void mv_tunesrv_stop(mv_tunesrv *s);

#endif
