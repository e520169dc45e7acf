/* tunesrv.c: mv-tune's HTTP server (tunesrv.h) on libmicrohttpd: one
 * thread per connection, one lock over the session. */
#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include <microhttpd.h>

#include "base/err.h"
#include "base/opt.h"
#include "stream/stream.h"
#include "design/params.h"
#include "base/json.h"
#include "tune/judge.h"
#include "tune/tune.h"
#include "tune/tunejson.h"
#include "tune/tunesrv.h"

/* The connections served at once (a thread each), and how long one may
 * sit idle (s): 16 and 10 s let 40 idle connections hold a request back
 * 15 s; a browser keeps 6 per server and opens new ones when these close. */
#define MV_TUNESRV_CONNECTIONS 128
#define MV_TUNESRV_TIMEOUT 3
#define MV_TUNESRV_FIELDS 64

typedef struct {
	const char *url, *type;
	char *data;
	size_t size;
} file;

enum { F_INDEX, F_JS, F_THREE, F_ORBIT, F_N };

struct mv_tunesrv {
	struct MHD_Daemon *d;
	mv_tune *t;
	mv_tunesrv_opts o;
	pthread_mutex_t lock;
	int port;
	file page[F_N];
	mv_judge judge;          /* of the current valve */
	mv_stream *unloaded;     /* of revision unloaded_rev, or NULL */
	mv_judge ujudge;
	long unloaded_rev;
};

typedef struct {
	char body[MV_TUNESRV_BODY + 1];
	size_t n;
	int too_big, started;
} request;

/* An answer: JSON (or a page), and its status. */
typedef struct {
	int status;
	mv_json j;
	const file *f;
} answer;

static int
read_file(const char *path, file *f, mv_err *e)
{
	FILE *in = fopen(path, "rb");
	long n;

	if (!in)
		return mv_err_set(e, "%s: %s", path, strerror(errno));
	if (fseek(in, 0, SEEK_END) || (n = ftell(in)) < 0 || fseek(in, 0, SEEK_SET) ||
	    !(f->data = malloc((size_t)n + 1)) || fread(f->data, 1, (size_t)n, in) != (size_t)n) {
		fclose(in);
		return mv_err_set(e, "%s: cannot read", path);
	}
	fclose(in);
	f->size = (size_t)n;
	return 0;
}

static int
load_pages(mv_tunesrv *s, mv_err *e)
{
	static const char *urls[F_N] = {"/", "/tune.js", "/three.min.js", "/OrbitControls.js"};
	static const char *types[F_N] = {"text/html; charset=utf-8", "text/javascript",
	                                 "text/javascript", "text/javascript"};
	char path[F_N][1024];
	int i;

	snprintf(path[F_INDEX], sizeof path[0], "%s/index.html", s->o.pagedir);
	snprintf(path[F_JS], sizeof path[0], "%s/tune.js", s->o.pagedir);
	snprintf(path[F_THREE], sizeof path[0], "%s/build/three.min.js", s->o.threedir);
	snprintf(path[F_ORBIT], sizeof path[0], "%s/examples/js/controls/OrbitControls.js",
	         s->o.threedir);
	for (i = 0; i < F_N; i++) {
		s->page[i].url = urls[i];
		s->page[i].type = types[i];
		if (read_file(path[i], &s->page[i], e))
			return i >= F_THREE ? mv_err_prefix(e, "three.js (Debian's libjs-three)") : 1;
	}
	return 0;
}

static void
say(mv_tunesrv *s, const char *fmt, ...)
{
	char line[1024];
	va_list ap;

	if (!s->o.log)
		return;
	va_start(ap, fmt);
	vsnprintf(line, sizeof line, fmt, ap);
	va_end(ap);
	s->o.log(s->o.logctx, line);
}

static int
fail(answer *a, int status, const char *fmt, ...)
{
	char msg[1200];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	mv_json_free(&a->j);
	a->status = status;
	mv_json_raw(&a->j, "{\"ok\":false,\"status\":%d,\"error\":", status);
	mv_json_str(&a->j, msg);
	mv_json_raw(&a->j, "}");
	return 1;
}

/* The judgement of the current valve, after every change. */
static void
rejudge(mv_tunesrv *s)
{
	mv_err e;

	if (mv_judge_valve(mv_tune_valve(s->t), &s->judge, &e))
		say(s, "%s", e.msg);
	else if (s->judge.collapsed)
		say(s, "rev %ld: warning: %ld links shorter than %g of their law's length (shortest %.3g): "
		    "a collapsed valve?", mv_tune_rev(s->t), s->judge.collapsed, MV_JUDGE_SHORT,
		    s->judge.shortest);
}

/* {"ok":true,"state":...} and, with valve, "valve":... */
static void
state(mv_tunesrv *s, answer *a, int valve)
{
	mv_err e;

	mv_json_raw(&a->j, "{\"ok\":true,\"state\":");
	mv_tunejson_state(&a->j, s->t, &s->judge);
	if (valve) {
		mv_json_raw(&a->j, ",\"valve\":");
		if (mv_tunejson_valve(&a->j, mv_tune_valve(s->t), &e))
			mv_json_raw(&a->j, "null");
	}
	mv_json_raw(&a->j, "}");
}

typedef struct {
	char *key, *val;
} field;

/* key=value&... (application/x-www-form-urlencoded) into f, decoded. */
static int
form(char *body, field *f, int *n, answer *a)
{
	char *save, *tok;
	int i;

	*n = 0;
	for (tok = strtok_r(body, "&", &save); tok; tok = strtok_r(NULL, "&", &save)) {
		char *eq = strchr(tok, '=');
		if (!eq)
			return fail(a, MHD_HTTP_BAD_REQUEST, "malformed field '%.40s': expected key=value", tok);
		if (*n == MV_TUNESRV_FIELDS)
			return fail(a, MHD_HTTP_BAD_REQUEST, "more than %d fields", MV_TUNESRV_FIELDS);
		*eq = 0;
		f[*n].key = tok;
		f[*n].val = eq + 1;
		/* %00 would end the C string early: "alpha_ant=1.9%00xyz" read as 1.9 */
		if (MHD_http_unescape(f[*n].key) != strlen(f[*n].key) ||
		    MHD_http_unescape(f[*n].val) != strlen(f[*n].val))
			return fail(a, MHD_HTTP_BAD_REQUEST, "field '%.40s': a NUL byte (%%00): expected text",
			            f[*n].key);
		for (i = 0; i < *n; i++)
			if (!strcmp(f[i].key, tok))
				return fail(a, MHD_HTTP_BAD_REQUEST, "'%.40s' given twice", tok);
		(*n)++;
	}
	return 0;
}

/* Checks every comma-separated value of a coefficient is a number and
 * that there are as many as the key takes. */
static int
numbers(const mv_param *q, const char *val, answer *a)
{
	char buf[512], *save, *tok;
	double v;
	int n = 0;

	snprintf(buf, sizeof buf, "%s", val);
	for (tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save), n++)
		if (mv_opt_double(tok, &v))
			return fail(a, MHD_HTTP_BAD_REQUEST, "%s: '%.40s' is not a number", q->key, tok);
	if (n != q->n)
		return fail(a, MHD_HTTP_BAD_REQUEST, "%s takes %d value%s, got %d", q->key, q->n,
		            q->n == 1 ? "" : "s", n);
	return 0;
}

/* One field of a change into the candidate design d. */
static int
field_into(mv_tunesrv *s, const field *f, mv_tune_design *d, answer *a)
{
	char kv[600];
	const mv_param *q;
	long v;
	double p;
	mv_err e;

	if (!strcmp(f->key, "rev")) {
		if (mv_opt_long(f->val, &v))
			return fail(a, MHD_HTTP_BAD_REQUEST, "rev '%.40s': expected a whole number", f->val);
		if (v != mv_tune_rev(s->t))
			return fail(a, MHD_HTTP_CONFLICT, "the valve changed since revision %ld (now %ld): "
			            "reload", v, mv_tune_rev(s->t));
		return 0;
	}
	if (!strcmp(f->key, "N")) {
		if (mv_opt_long(f->val, &d->N))
			return fail(a, MHD_HTTP_BAD_REQUEST, "N '%.40s': expected a whole number", f->val);
		return 0;
	}
	if (!strcmp(f->key, "pressure")) {
		if (mv_opt_double(f->val, &p))
			return fail(a, MHD_HTTP_BAD_REQUEST, "pressure '%.40s' is not a number (mmHg)", f->val);
		d->p = p * MV_MMHG;
		return 0;
	}
	if (!(q = mv_params_find(&d->par, f->key)))
		return fail(a, MHD_HTTP_BAD_REQUEST, "unknown key '%.40s'", f->key);
	if (numbers(q, f->val, a))
		return 1;
	snprintf(kv, sizeof kv, "%s=%s", f->key, f->val);
	if (mv_params_set_from(&d->par, kv, "refused", &e))
		return fail(a, MHD_HTTP_UNPROCESSABLE_CONTENT, "%s", e.msg);
	return 0;
}

static void
log_change(mv_tunesrv *s, const char *what)
{
	const mv_tune_info *in = mv_tune_last(s->t);

	say(s, "rev %ld: %s%s: %ld steps (%ld stages), |F| %.3g dyn, %.3f s", mv_tune_rev(s->t), what,
	    in->changed, in->iterations, in->stages, in->res, in->seconds);
}

static int
do_set(mv_tunesrv *s, char *body, answer *a)
{
	mv_tune_design d = *mv_tune_current(s->t);
	field f[MV_TUNESRV_FIELDS];
	long rev = mv_tune_rev(s->t);
	int n, i, changes = 0;
	mv_err e;

	if (form(body, f, &n, a))
		return 1;
	for (i = 0; i < n; i++) {
		if (field_into(s, &f[i], &d, a))
			return 1;
		changes += strcmp(f[i].key, "rev") != 0;
	}
	if (!changes)
		return fail(a, MHD_HTTP_BAD_REQUEST, "nothing to change: expected key=value fields");
	if (mv_tune_change(s->t, &d, &e))
		return fail(a, MHD_HTTP_UNPROCESSABLE_CONTENT, "%s", e.msg);
	if (mv_tune_rev(s->t) != rev) {
		rejudge(s);
		log_change(s, "");
	}
	state(s, a, 1);
	return 0;
}

static int
do_history(mv_tunesrv *s, char *body, int redo, answer *a)
{
	field f[MV_TUNESRV_FIELDS];
	int n, i;
	mv_err e;

	if (form(body, f, &n, a))
		return 1;
	for (i = 0; i < n; i++)
		if (strcmp(f[i].key, "rev"))
			return fail(a, MHD_HTTP_BAD_REQUEST, "unknown key '%.40s' (only rev)", f[i].key);
		else if (field_into(s, &f[i], NULL, a))
			return 1;
	if (redo ? mv_tune_redo(s->t, &e) : mv_tune_undo(s->t, &e))
		return fail(a, MHD_HTTP_CONFLICT, "%s", e.msg);
	rejudge(s);
	log_change(s, redo ? "redo: " : "undo: ");
	state(s, a, 1);
	return 0;
}

/* Opens savedir/name for writing, never over an existing file. */
static FILE *
create(const mv_tunesrv *s, const char *name)
{
	char path[1200];
	int fd;

	snprintf(path, sizeof path, "%s/%s", s->o.savedir, name);
	if ((fd = open(path, O_WRONLY | O_CREAT | O_EXCL, 0644)) < 0)
		return NULL;
	return fdopen(fd, "w");
}

static int
write_pair(const mv_tunesrv *s, FILE *fp, FILE *fv, const char *np, mv_err *e)
{
	char prov[1400];
	int rc;

	snprintf(prov, sizeof prov, "%s (revision %ld, coefficients in %s)", s->o.provenance,
	         mv_tune_rev(s->t), np);
	rc = mv_tune_write_params(mv_tune_current(s->t), fp, e) ||
	     mv_stream_write(mv_tune_valve(s->t), fv, prov, e);

	rc |= fclose(fp) != 0;
	rc |= fclose(fv) != 0;
	return rc;
}

static void
unlink_in(const mv_tunesrv *s, const char *name)
{
	char path[1200];

	snprintf(path, sizeof path, "%s/%s", s->o.savedir, name);
	unlink(path);
}

/* A save that fails for another reason than a taken name (the folder
 * removed, not writable, the disk full): errno's word, not "all taken". */
static int
cannot_create(const mv_tunesrv *s, const char *name, int err, answer *a)
{
	return fail(a, MHD_HTTP_INTERNAL_SERVER_ERROR, "save: cannot create %s/%s: %s", s->o.savedir, name,
	            strerror(err));
}

/* tune-NNN.params and tune-NNN.mv, the first NNN free for both. */
static int
do_save(mv_tunesrv *s, answer *a)
{
	char np[32], nv[32];
	FILE *fp, *fv;
	mv_err e;
	int i, err;

	for (i = 1; i < 1000; i++) {
		snprintf(np, sizeof np, "tune-%03d.params", i);
		snprintf(nv, sizeof nv, "tune-%03d.mv", i);
		if (!(fp = create(s, np)) && errno != EEXIST)
			return cannot_create(s, np, errno, a);
		if (!fp)
			continue;
		if ((fv = create(s, nv)))
			break;
		err = errno;
		fclose(fp);
		unlink_in(s, np);
		if (err != EEXIST)
			return cannot_create(s, nv, err, a);
	}
	if (i == 1000)
		return fail(a, MHD_HTTP_CONFLICT, "save: tune-001 .. tune-999 are all taken in %s",
		            s->o.savedir);
	if (write_pair(s, fp, fv, np, &e)) {
		unlink_in(s, np);
		unlink_in(s, nv);
		return fail(a, MHD_HTTP_CONFLICT, "save: %s", e.msg);
	}
	say(s, "rev %ld saved: %s/%s, %s", mv_tune_rev(s->t), s->o.savedir, np, nv);
	mv_json_raw(&a->j, "{\"ok\":true,\"rev\":%ld,\"params\":", mv_tune_rev(s->t));
	mv_json_str(&a->j, np);
	mv_json_raw(&a->j, ",\"valve\":");
	mv_json_str(&a->j, nv);
	mv_json_raw(&a->j, "}");
	return 0;
}

/* The unloaded valve of the current revision, solved once per revision. */
static int
do_unloaded(mv_tunesrv *s, answer *a)
{
	mv_constitute_opts o;
	mv_err e;

	if (!s->unloaded || s->unloaded_rev != mv_tune_rev(s->t)) {
		mv_stream_free(s->unloaded);
		s->unloaded = NULL;
		mv_constitute_defaults(&o);
		if (mv_tune_unloaded(s->t, &o, &s->unloaded, &e) ||
		    mv_judge_valve(s->unloaded, &s->ujudge, &e)) {
			mv_stream_free(s->unloaded);
			s->unloaded = NULL;
			return fail(a, MHD_HTTP_UNPROCESSABLE_CONTENT, "%s", e.msg);
		}
		s->unloaded_rev = mv_tune_rev(s->t);
	}
	mv_json_raw(&a->j, "{\"ok\":true,\"rev\":%ld,\"judge\":", s->unloaded_rev);
	mv_tunejson_judge(&a->j, &s->ujudge);
	mv_json_raw(&a->j, ",\"valve\":");
	if (mv_tunejson_valve(&a->j, s->unloaded, &e))
		return fail(a, MHD_HTTP_UNPROCESSABLE_CONTENT, "%s", e.msg);
	mv_json_raw(&a->j, "}");
	return 0;
}

/* The API under the lock: GETs wait for it, POSTs are refused while a
 * change is solved. */
static void
api(mv_tunesrv *s, const char *url, int post, char *body, answer *a)
{
	if (post ? pthread_mutex_trylock(&s->lock) : pthread_mutex_lock(&s->lock)) {
		fail(a, MHD_HTTP_CONFLICT, "busy: another change is being solved; try again");
		return;
	}
	if (!strcmp(url, "/api/state"))
		state(s, a, 0);
	else if (!strcmp(url, "/api/valve"))
		state(s, a, 1);
	else if (!strcmp(url, "/api/unloaded"))
		do_unloaded(s, a);
	else if (!strcmp(url, "/api/set"))
		do_set(s, body, a);
	else if (!strcmp(url, "/api/undo") || !strcmp(url, "/api/redo"))
		do_history(s, body, url[5] == 'r', a);
	else
		do_save(s, a);
	pthread_mutex_unlock(&s->lock);
}

/* 0: url is a page or an API path for this method; else a->status set. */
static int
route(mv_tunesrv *s, const char *url, const char *method, answer *a)
{
	static const char *gets[] = {"/api/state", "/api/valve", "/api/unloaded"};
	static const char *posts[] = {"/api/set", "/api/undo", "/api/redo", "/api/save"};
	int get = !strcmp(method, "GET") || !strcmp(method, "HEAD"), post = !strcmp(method, "POST");
	size_t i;

	for (i = 0; i < F_N; i++)
		if (!strcmp(url, s->page[i].url) || (i == F_INDEX && !strcmp(url, "/index.html"))) {
			a->f = &s->page[i];
			return get ? 0 : fail(a, MHD_HTTP_METHOD_NOT_ALLOWED, "%s: GET only", url);
		}
	for (i = 0; i < sizeof gets / sizeof *gets; i++)
		if (!strcmp(url, gets[i]))
			return get ? 0 : fail(a, MHD_HTTP_METHOD_NOT_ALLOWED, "%s: GET only", url);
	for (i = 0; i < sizeof posts / sizeof *posts; i++)
		if (!strcmp(url, posts[i]))
			return post ? 0 : fail(a, MHD_HTTP_METHOD_NOT_ALLOWED, "%s: POST only", url);
	return fail(a, MHD_HTTP_NOT_FOUND, "%.100s: no such page", url);
}

/* 0 when the request names this server (Host) and, for a POST, comes
 * from its own page or from no page at all (Origin). */
static int
ours(mv_tunesrv *s, struct MHD_Connection *c, int post, answer *a)
{
	const char *host = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Host");
	const char *origin = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Origin");
	char h1[64], h2[64], o1[80], o2[80];

	snprintf(h1, sizeof h1, "127.0.0.1:%d", s->port);
	snprintf(h2, sizeof h2, "localhost:%d", s->port);
	snprintf(o1, sizeof o1, "http://%s", h1);
	snprintf(o2, sizeof o2, "http://%s", h2);
	/* a request without Host could come from anywhere (HTTP/1.0): refused too */
	if (!host)
		return fail(a, MHD_HTTP_FORBIDDEN, "no Host header: this server answers %s only", h1);
	if (strcmp(host, h1) && strcmp(host, h2))
		return fail(a, MHD_HTTP_FORBIDDEN, "Host '%.60s': this server answers %s only", host, h1);
	if (post && origin && strcmp(origin, o1) && strcmp(origin, o2))
		return fail(a, MHD_HTTP_FORBIDDEN, "Origin '%.60s': only this server's page may post",
		            origin);
	return 0;
}

static enum MHD_Result
send_answer(struct MHD_Connection *c, answer *a)
{
	struct MHD_Response *r;
	enum MHD_Result ok;

	if (a->f && a->status == MHD_HTTP_OK)
		r = MHD_create_response_from_buffer(a->f->size, a->f->data, MHD_RESPMEM_PERSISTENT);
	else
		r = MHD_create_response_from_buffer(a->j.oom || !a->j.s ? 0 : a->j.n, a->j.s,
		                                    MHD_RESPMEM_MUST_COPY);
	if (!r)
		return MHD_NO;
	MHD_add_response_header(r, "Content-Type",
	                        a->f && a->status == MHD_HTTP_OK ? a->f->type : "application/json");
	MHD_add_response_header(r, "Cache-Control", "no-store");
	MHD_add_response_header(r, "X-Content-Type-Options", "nosniff");
	MHD_add_response_header(r, "Content-Security-Policy",
	                        "default-src 'self'; style-src 'self' 'unsafe-inline'; "
	                        "frame-ancestors 'none'");
	ok = MHD_queue_response(c, (unsigned)(a->j.oom ? MHD_HTTP_INTERNAL_SERVER_ERROR : a->status),
	                        r);
	MHD_destroy_response(r);
	return ok;
}

/* The first call of a request: refuses a declared body over the limit
 * before it is read. */
static int
too_long(struct MHD_Connection *c)
{
	const char *len = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Content-Length");
	long n;

	return len && (mv_opt_long(len, &n) || n < 0 || n > MV_TUNESRV_BODY);
}

static enum MHD_Result
handler(void *cls, struct MHD_Connection *c, const char *url, const char *method,
        const char *version, const char *upload, size_t *upsize, void **ctx)
{
	mv_tunesrv *s = cls;
	request *rq = *ctx;
	answer a = {MHD_HTTP_OK, {0}, NULL};
	int post = !strcmp(method, "POST");
	enum MHD_Result ok;

	(void)version;
	if (!rq) {
		if (!(rq = mv_alloc(1, sizeof *rq)))
			return MHD_NO;
		*ctx = rq;
		if (!too_long(c))
			return MHD_YES;
		rq->too_big = 1;
	} else if (*upsize) {
		if (rq->n + *upsize > MV_TUNESRV_BODY)
			rq->too_big = 1;
		else
			memcpy(rq->body + rq->n, upload, *upsize);
		rq->n += rq->too_big ? 0 : *upsize;
		*upsize = 0;
		return MHD_YES;
	}
	if (rq->started)
		return MHD_YES;
	rq->started = 1;
	rq->body[rq->n] = 0;
	mv_json_init(&a.j);
	if (rq->too_big)
		fail(&a, MHD_HTTP_CONTENT_TOO_LARGE, "request body over %d bytes", MV_TUNESRV_BODY);
	else if (!ours(s, c, post, &a) && !route(s, url, method, &a) && !a.f)
		api(s, url, post, rq->body, &a);
	ok = send_answer(c, &a);
	mv_json_free(&a.j);
	return ok;
}

static void
completed(void *cls, struct MHD_Connection *c, void **ctx, enum MHD_RequestTerminationCode why)
{
	(void)cls, (void)c, (void)why;
	free(*ctx);
	*ctx = NULL;
}

int
mv_tunesrv_start(mv_tunesrv **out, mv_tune *t, const mv_tunesrv_opts *o, mv_err *e)
{
	struct sockaddr_in sin;
	const union MHD_DaemonInfo *info;
	mv_tunesrv *s;

	*out = NULL;
	if (o->port < 0 || o->port > 65535)
		return mv_err_set(e, "port %d: expected 0 .. 65535", o->port);
	if (!(s = mv_alloc(1, sizeof *s)))
		return mv_err_set(e, "out of memory");
	s->t = t;
	s->o = *o;
	pthread_mutex_init(&s->lock, NULL);
	if (load_pages(s, e)) {
		mv_tunesrv_stop(s);
		return 1;
	}
	rejudge(s);
	memset(&sin, 0, sizeof sin);
	sin.sin_family = AF_INET;
	sin.sin_port = htons((unsigned short)o->port);
	sin.sin_addr.s_addr = htonl(INADDR_LOOPBACK);   /* never another interface */
	s->d = MHD_start_daemon(MHD_USE_INTERNAL_POLLING_THREAD | MHD_USE_THREAD_PER_CONNECTION,
	                        (unsigned short)o->port, NULL, NULL, handler, s, MHD_OPTION_SOCK_ADDR,
	                        (struct sockaddr *)&sin, MHD_OPTION_CONNECTION_LIMIT,
	                        (unsigned)MV_TUNESRV_CONNECTIONS, MHD_OPTION_CONNECTION_TIMEOUT,
	                        (unsigned)MV_TUNESRV_TIMEOUT, MHD_OPTION_NOTIFY_COMPLETED, completed,
	                        NULL, MHD_OPTION_END);
	if (!s->d || !(info = MHD_get_daemon_info(s->d, MHD_DAEMON_INFO_BIND_PORT))) {
		mv_tunesrv_stop(s);
		return mv_err_set(e, "cannot listen on 127.0.0.1:%d (in use?)", o->port);
	}
	s->port = info->port;
	*out = s;
	return 0;
}

int
mv_tunesrv_port(const mv_tunesrv *s)
{
	return s->port;
}

void
mv_tunesrv_stop(mv_tunesrv *s)
{
	int i;

	if (!s)
		return;
	if (s->d)
		MHD_stop_daemon(s->d);
	for (i = 0; i < F_N; i++)
		free(s->page[i].data);
	mv_stream_free(s->unloaded);
	pthread_mutex_destroy(&s->lock);
	free(s);
}
