/* mv-fit: the design's coefficients fitted to a target valve or to design
 * goals by an optimizer with adjoint gradients (see mv-fit(1)). */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"

static const char purpose[] = "fit the design's coefficients to a target valve or design goals";

#define MAXSETS 64

typedef struct {
	double p;   /* dyn/cm^2 */
	const char *params, *sets[MAXSETS], *vary, *bounds[MAXSETS], *target, *params_out;
	int nsets, nbounds, check, quiet;
	double range, gradient_fd;
	long seed;
	mv_fit_goals g;
	mv_fit_opts fo;
	const char *input;
} options;

static void
usage(const void *ctx)
{
	(void)ctx;
	printf("usage: %s --vary LIST [goals] [options] [mesh.mv] > fitted.mv\n"
	       "%s: %s.\n"
	       "  -p, --pressure P            load, mmHg (suffix dyn: dyn/cm^2); default 100\n"
	       "      --pressure-dyn P        load in dyn/cm^2\n"
	       "      --params FILE           start coefficients, as given to mv-mesh\n"
	       "  -P, --param K=V             override one start coefficient (repeatable)\n"
	       "      --vary LIST             coefficients to fit, comma separated; region names\n"
	       "                              anterior posterior hoops edge chordae for all theirs\n"
	       "      --bound K=LO:HI         bounds of a varied coefficient (repeatable)\n"
	       "      --range F               every varied coefficient within [start/F, start F]\n"
	       "goals (penalties; at least one):\n"
	       "      --target FILE           a loaded valve of the same N: least squares\n"
	       "      --target-weight R=W     weight of region R (anterior posterior chordae; 1)\n"
	       "      --coapt SIDE            free edge of anterior, posterior or both within\n"
	       "                              --coapt-dist of the other leaflet\n"
	       "      --coapt-dist CM         (default: the ring's point spacing)\n"
	       "      --coapt-weight W        (1)\n"
	       "      --tension R=LO:HI       link region R's tensions within [LO, HI] dyn\n"
	       "      --tension-weight W      (1)\n"
	       "optimizer:\n"
	       "      --algorithm A           slsqp (default), lbfgs, mma (NLopt)\n"
	       "      --xtol X                relative step to stop at (1e-10)\n"
	       "      --max-eval N            most evaluations (200)\n"
	       "      --params-out FILE       the fitted coefficients as a parameter file\n"
	       "      --check-gradient        print the Taylor test (eps, error) at the start, no fit\n"
	       "      --compare-fd H          print adjoint and central-difference gradients\n"
	       "                              (step H in s = p/p0) at the start, no fit\n"
	       "      --seed N                random direction of the Taylor test (1)\n"
	       "  -q, --quiet                 no progress or report on stderr\n"
	       "  -h, --help                  this help;  -V, --version  version\n"
	       "Reads the mesh stream from the file operand or stdin.  See mv-fit(1).\n",
	       mv_cli_name(), mv_cli_name(), purpose);
}

enum { O_PDYN = 256, O_PARAMS, O_VARY, O_BOUND, O_RANGE, O_TARGET, O_TWEIGHT, O_COAPT,
       O_CDIST, O_CWEIGHT, O_TENSION, O_TENWEIGHT, O_ALG, O_XTOL, O_MAXEVAL, O_POUT, O_CHECK,
       O_FD, O_SEED };

static void
push(const char **list, int *n, const char *arg, const char *opt)
{
	if (*n == MAXSETS)
		mv_cli_opterr("too many %s options (%d at most)", opt, MAXSETS);
	else
		list[(*n)++] = arg;
}

static void
target_weight(options *o, const char *arg)
{
	static const char *names[MV_FIT_NW] = {MV_REGION_ANTERIOR, MV_REGION_POSTERIOR, MV_REGION_CHORDAE};
	char key[32];
	const char *val;
	double w;
	int r;

	if (mv_opt_keyval(arg, key, sizeof key, &val) || mv_opt_double(val, &w) || !(w >= 0)) {
		mv_cli_opterr("--target-weight %s: expected REGION=W, W >= 0", arg);
		return;
	}
	for (r = 0; r < MV_FIT_NW; r++)
		if (!strcmp(key, names[r])) {
			o->g.w_region[r] = w;
			return;
		}
	mv_cli_opterr("--target-weight %s: region '%s' is not anterior, posterior or chordae", arg,
	              key);
}

/* "LO:HI" (HI may be inf). */
static int
lohi(const char *s, double *lo, double *hi)
{
	char buf[64], *colon;

	if (snprintf(buf, sizeof buf, "%s", s) >= (int)sizeof buf || !(colon = strchr(buf, ':')))
		return 1;
	*colon = 0;
	if (!strcmp(colon + 1, "inf"))
		*hi = INFINITY;
	else if (mv_opt_double(colon + 1, hi))
		return 1;
	return mv_opt_double(buf, lo) || !(*lo >= 0 && *lo < *hi);
}

static void
tension(options *o, const char *arg)
{
	mv_fit_tension *t = &o->g.tension[o->g.ntension];
	const char *val;

	if (o->g.ntension == MV_FIT_MAXTENSION) {
		mv_cli_opterr("too many --tension options (%d at most)", MV_FIT_MAXTENSION);
		return;
	}
	if (mv_opt_keyval(arg, t->region, sizeof t->region, &val) || lohi(val, &t->lo, &t->hi)) {
		mv_cli_opterr("--tension %s: expected REGION=LO:HI dyn, 0 <= LO < HI (HI may be inf)",
		              arg);
		return;
	}
	o->g.ntension++;
}

static void
coapt(options *o, const char *arg)
{
	int ant = !strcmp(arg, "anterior"), post = !strcmp(arg, "posterior"), both = !strcmp(arg, "both");

	if (!ant && !post && !both)
		mv_cli_opterr("--coapt %s: expected anterior, posterior or both", arg);
	o->g.coapt[MV_FIT_ANT] |= ant || both;
	o->g.coapt[MV_FIT_POST] |= post || both;
}

static void
optimizer_option(options *o, int c, const char *arg)
{
	switch (c) {
	case O_ALG:
		o->fo.algorithm = !strcmp(arg, "slsqp") ? MV_FIT_SLSQP
		                  : !strcmp(arg, "lbfgs") ? MV_FIT_LBFGS
		                  : !strcmp(arg, "mma")   ? MV_FIT_MMA
		                                          : -1;
		if (o->fo.algorithm < 0)
			mv_cli_opterr("--algorithm %s: expected slsqp, lbfgs or mma", arg);
		break;
	case O_XTOL: mv_cli_opt_positive("xtol", arg, NULL, &o->fo.xtol_rel); break;
	case O_MAXEVAL:
		mv_cli_opt_long("max-eval", arg, 1, 100000, &o->fo.maxeval);
		break;
	case O_SEED:
		mv_cli_opt_long("seed", arg, 0, LONG_MAX, &o->seed);
		break;
	case O_FD: mv_cli_opt_positive("compare-fd", arg, NULL, &o->gradient_fd); break;
	default: mv_cli_badopt(c);
	}
}

static void
one_option(void *ctx, int c, const char *arg)
{
	options *o = ctx;

	switch (c) {
	case 'p':
		if (mv_opt_pressure(arg, &o->p))
			mv_cli_opterr("-p %s: expected a pressure in mmHg (or with suffix dyn)", arg);
		break;
	case O_PDYN:
		if (mv_opt_double(arg, &o->p))
			mv_cli_opterr("--pressure-dyn %s: expected a number (dyn/cm^2)", arg);
		break;
	case 'q': o->quiet = 1; break;
	case O_PARAMS: o->params = arg; break;
	case 'P': push(o->sets, &o->nsets, arg, "--param"); break;
	case O_VARY: o->vary = arg; break;
	case O_BOUND: push(o->bounds, &o->nbounds, arg, "--bound"); break;
	case O_RANGE: mv_cli_opt_positive("range", arg, NULL, &o->range); break;
	case O_TARGET: o->target = arg; break;
	case O_TWEIGHT: target_weight(o, arg); break;
	case O_COAPT: coapt(o, arg); break;
	case O_CDIST: mv_cli_opt_positive("coapt-dist", arg, "cm", &o->g.coapt_dist); break;
	case O_CWEIGHT: mv_cli_opt_nonneg("coapt-weight", arg, NULL, &o->g.w_coapt); break;
	case O_TENSION: tension(o, arg); break;
	case O_TENWEIGHT: mv_cli_opt_nonneg("tension-weight", arg, NULL, &o->g.w_tension); break;
	case O_POUT: o->params_out = arg; break;
	case O_CHECK: o->check = 1; break;
	default: optimizer_option(o, c, arg);
	}
}

static int
parse(options *o, int argc, char **argv)
{
	static const struct option longopts[] = {
		{"pressure", required_argument, NULL, 'p'}, {"pressure-dyn", required_argument, NULL, O_PDYN},
		{"params", required_argument, NULL, O_PARAMS}, {"param", required_argument, NULL, 'P'},
		{"vary", required_argument, NULL, O_VARY}, {"bound", required_argument, NULL, O_BOUND},
		{"range", required_argument, NULL, O_RANGE}, {"target", required_argument, NULL, O_TARGET},
		{"target-weight", required_argument, NULL, O_TWEIGHT},
		{"coapt", required_argument, NULL, O_COAPT}, {"coapt-dist", required_argument, NULL, O_CDIST},
		{"coapt-weight", required_argument, NULL, O_CWEIGHT},
		{"tension", required_argument, NULL, O_TENSION},
		{"tension-weight", required_argument, NULL, O_TENWEIGHT},
		{"algorithm", required_argument, NULL, O_ALG}, {"xtol", required_argument, NULL, O_XTOL},
		{"max-eval", required_argument, NULL, O_MAXEVAL},
		{"params-out", required_argument, NULL, O_POUT},
		{"check-gradient", no_argument, NULL, O_CHECK}, {"compare-fd", required_argument, NULL, O_FD},
		{"seed", required_argument, NULL, O_SEED}, {"quiet", no_argument, NULL, 'q'},
		{"help", no_argument, NULL, 'h'}, {"version", no_argument, NULL, 'V'},
		{NULL, 0, NULL, 0}};
	int r;

	memset(o, 0, sizeof *o);
	o->p = 100 * MV_MMHG;
	o->seed = 1;
	o->g.w_target = 1;
	for (r = 0; r < MV_FIT_NW; r++)
		o->g.w_region[r] = 1;
	o->g.w_coapt = 1;
	o->g.w_tension = 1;
	mv_fit_defaults(&o->fo);
	return mv_clisolve_parse(argc, argv, "p:P:qhV", longopts, one_option, usage, o, &o->input);
}

/* The start coefficients, the varied ones and their bounds. */
static int
coefficients(const options *o, mv_params *p0, mv_fit_vary *v, mv_err *e)
{
	char key[32];
	const char *val;
	double lo, hi;
	int i, k;

	if (mv_params_defaults(p0, e) || (o->params && mv_params_read(p0, o->params, 0, e)))
		return 1;
	for (i = 0; i < o->nsets; i++)
		if (mv_params_set(p0, o->sets[i], e))
			return 1;
	memset(v, 0, sizeof *v);
	if (!o->vary)
		return mv_err_set(e, "--vary: no coefficient to fit");
	if (mv_fit_vary_parse(v, p0, o->vary, e))
		return 1;
	for (k = 0; k < v->m && o->range > 0; k++) {
		double p = mv_params_get(p0, v->key[k]);
		v->lo[k] = fmax(v->lo[k], p / o->range), v->hi[k] = fmin(v->hi[k], p * o->range);
	}
	for (i = 0; i < o->nbounds; i++) {
		if (mv_opt_keyval(o->bounds[i], key, sizeof key, &val) || lohi(val, &lo, &hi) || !(lo > 0))
			return mv_err_set(e, "--bound %s: expected KEY=LO:HI, 0 < LO < HI", o->bounds[i]);
		for (k = 0; k < v->m && strcmp(v->key[k], key); k++)
			;
		if (k == v->m)
			return mv_err_set(e, "--bound %s: %s is not a varied coefficient", o->bounds[i], key);
		if (!(lo >= v->lo[k] && hi <= v->hi[k]))
			return mv_err_set(e, "--bound %s: outside the coefficient's range [%g, %g]",
			                  o->bounds[i], v->lo[k], v->hi[k]);
		v->lo[k] = lo, v->hi[k] = hi;
	}
	return 0;
}

/* ---- reports ------------------------------------------------------------ */

static void
progress(void *ctx, const mv_fit_step *st)
{
	const mv_fit *f = ctx;
	char moved[256] = "";
	size_t n = 0;
	int k, i;

	for (k = 0; k < 3 && st->moved[k] >= 0; k++) {
		i = st->moved[k];
		n += (size_t)snprintf(moved + n, sizeof moved - n, " %s %+.3g%%", mv_fit_key(f, i),
		                      100 * (st->s[i] - 1));
	}
	if (st->no_equilibrium) {
		mv_cli_note(0, "eval %3ld  no equilibrium (past a fold): penalized  step %.3e %s", st->eval,
		            st->step, moved);
		return;
	}
	if (st->has_grad)
		mv_cli_note(0, "eval %3ld  phi %.6e  |grad| %.3e  step %.3e %s", st->eval, st->phi,
		            st->gnorm, st->step, moved);
	else
		mv_cli_note(0, "eval %3ld  phi %.6e  |grad|     -      step %.3e %s", st->eval, st->phi,
		            st->step, moved);
}

static void
judge_line(int quiet, const char *what, const mv_stream *s)
{
	mv_judge j;
	mv_err e;

	if (mv_judge_valve(s, &j, &e)) {
		mv_cli_note(quiet, "%s: not judged (%s)", what, e.msg);
		return;
	}
	mv_cli_note(quiet,
	            "%s: free edges within %.4f cm of the other leaflet: anterior %ld of %ld "
	            "(gap %.4f cm), posterior %ld of %ld (gap %.4f cm); crossing triangle pairs %ld",
	            what, j.touch, j.touching[0], j.edge[0], j.gap[0], j.touching[1], j.edge[1],
	            j.gap[1], j.cross.pairs);
}

/* The target term's Gauss-Newton Hessian: eigenvalues, and the weakest
 * direction when it cannot be resolved. */
static int
identifiability(const options *o, mv_fit *f, mv_err *e)
{
	double val[MV_FIT_MAXVARY], vec[MV_FIT_MAXVARY * MV_FIT_MAXVARY], lmin, lmax, c;
	char dir[512] = "";
	size_t n = 0;
	int m = mv_fit_size(f), k, big = 0;

	if (mv_fit_hessian_eigen(f, val, vec, e))
		return 1;
	lmin = val[0], lmax = val[m - 1];
	mv_cli_note(o->quiet, "Hessian of the target (cm^2 per unit s^2): eigenvalues %.3e .. %.3e, "
	            "condition %.3e", lmin, lmax, lmin > 0 ? lmax / lmin : INFINITY);
	/* a direction whose curvature is below 1e-12 of the largest moves the
	 * valve by less than the solve resolves: its coefficients are not
	 * told apart by the geometry */
	if (!(lmin < 1e-12 * lmax))
		return 0;
	for (k = 0; k < m; k++)
		if (fabs(c = vec[k * m]) > 0.1 && n < sizeof dir) {
			n += (size_t)snprintf(dir + n, sizeof dir - n, " %+.3f %s", c, mv_fit_key(f, k));
			big++;
		}
	mv_cli_note(o->quiet, "not identifiable: the geometry does not tell apart%s (the direction%s "
	            "of curvature %.1e)", big > 1 ? " the combination" : "", dir, lmin);
	return 0;
}

static void
summary(const options *o, const mv_fit *f, const double *s, const mv_fit_result *r)
{
	int i;

	for (i = 0; i < mv_fit_size(f); i++)
		mv_cli_note(o->quiet, "%-12s %.10g -> %.10g (%+.6g%%)", mv_fit_key(f, i),
		            mv_fit_start(f, i), mv_fit_start(f, i) * s[i], 100 * (s[i] - 1));
	mv_cli_note(o->quiet, "objective %.6e -> %.6e, |grad| %.3e; NLopt: %s", r->phi0, r->phi,
	            r->gnorm, r->why);
	if (o->target)
		mv_cli_note(o->quiet, "largest distance to the target over the free vertices %.3e cm",
		            r->misfit);
	mv_cli_note(o->quiet, "%ld evaluations (%ld without an equilibrium): %ld solves (%ld "
	            "factorizations), %ld adjoint back-substitutions (%ld factorizations); seconds: "
	            "solves %.3f adjoint %.3f total %.3f",
	            r->evals + r->failed_solves, r->failed_solves, r->solves, r->factorizations,
	            r->adjoint_solves, r->adjoint_factorizations, r->t_solve, r->t_adjoint, r->t_total);
}

/* ---- the checks of --check-gradient and --compare-fd ------------------- */

static int
check_gradient(const options *o, mv_fit *f, mv_err *e)
{
	int m = mv_fit_size(f), i, k;
	double s[MV_FIT_MAXVARY], t[MV_FIT_MAXVARY], g[MV_FIT_MAXVARY], psi[MV_FIT_MAXVARY];
	double phi0, phi, gp = 0, eps = 0.1, err[8];

	for (i = 0; i < m; i++)
		s[i] = 1;
	mv_newton_random(psi, m, (unsigned long)o->seed);
	if (mv_fit_eval(f, s, &phi0, g, e))
		return 1;
	for (i = 0; i < m; i++)
		gp += g[i] * psi[i];
	for (k = 0; k < 8; k++, eps /= 10) {
		for (i = 0; i < m; i++)
			t[i] = s[i] + eps * psi[i];
		if (mv_fit_eval(f, t, &phi, NULL, e))
			return 1;
		err[k] = fabs(phi - phi0 - eps * gp);
	}
	for (k = 0, eps = 0.1; k < 8; k++, eps /= 10)
		printf("%.0e %.6e\n", eps, err[k]);
	return 0;
}

static int
compare_fd(const options *o, mv_fit *f, mv_err *e)
{
	int m = mv_fit_size(f), i;
	double s[MV_FIT_MAXVARY], ga[MV_FIT_MAXVARY], gf[MV_FIT_MAXVARY], phi, t0, ta, tf;
	mv_fit_result c0, c1;

	for (i = 0; i < m; i++)
		s[i] = 1;
	if (mv_fit_eval(f, s, &phi, NULL, e))   /* the start solved: both below begin there */
		return 1;
	c0 = *mv_fit_counts(f);
	t0 = mv_clock_now();
	if (mv_fit_eval(f, s, &phi, ga, e))
		return 1;
	ta = mv_clock_now() - t0;
	c1 = *mv_fit_counts(f);
	t0 = mv_clock_now();
	if (mv_fit_grad_fd(f, s, o->gradient_fd, gf, e))
		return 1;
	tf = mv_clock_now() - t0;
	printf("# adjoint: %.4f s, of it the adjoint solve %.4f s (%ld factorizations, the solve "
	       "%ld); central differences h %g: %.4f s (%ld factorizations)\n", ta,
	       c1.t_adjoint - c0.t_adjoint, c1.adjoint_factorizations - c0.adjoint_factorizations,
	       c1.factorizations - c0.factorizations, o->gradient_fd, tf,
	       mv_fit_counts(f)->factorizations - c1.factorizations);
	printf("# key adjoint fd rel_diff\n");
	for (i = 0; i < m; i++)
		printf("%s %.12e %.12e %.3e\n", mv_fit_key(f, i), ga[i], gf[i],
		       fabs(ga[i] - gf[i]) / fmax(fabs(ga[i]), 1e-300));
	return 0;
}

/* ---- the fit ----------------------------------------------------------- */

static int
write_params(const char *path, const mv_params *p, mv_err *e)
{
	FILE *fp = fopen(path, "w");
	int rc;

	if (!fp)
		return mv_err_set(e, "--params-out %s: cannot write", path);
	fprintf(fp, "# mv-fit: fitted coefficients (read with mv-mesh --params)\n");
	rc = mv_params_write(p, fp, e);
	if (fclose(fp) && !rc)
		rc = mv_err_set(e, "--params-out %s: write error", path);
	return rc;
}

/* The valve mv-mesh --params FILE | mv-equilibrium makes of the fitted
 * coefficients (from the mesh's guess): the same equilibrium, or another
 * one of the design equations. */
static int
resolve_note(const options *o, const mv_stream *s, const mv_params *pf, mv_err *e)
{
	const mv_table *a = mv_stream_table(s, "vertices"), *b;
	mv_stream *m = NULL;
	mv_solve c;
	double d = 0, dx, dy, dz;
	long N, i;
	int rc;

	mv_solve_defaults(&c, 20, 0);
	c.quiet = 1;
	if (mv_meta_long(s, "N", &N, e) || mv_mesh_rebuild(s, N, pf, &m, e))
		return 1;
	if ((rc = mv_solve_stream(&c, m, o->p, e))) {
		mv_cli_note(o->quiet, "mv-mesh --params %s | mv-equilibrium: no solution (%s)",
		            o->params_out, e->msg);
		mv_stream_free(m);
		return 0;
	}
	b = mv_stream_table(m, "vertices");
	for (i = 0; i < a->n && i < b->n; i++) {
		dx = mv_table_num(a, "x")[i] - mv_table_num(b, "x")[i];
		dy = mv_table_num(a, "y")[i] - mv_table_num(b, "y")[i];
		dz = mv_table_num(a, "z")[i] - mv_table_num(b, "z")[i];
		d = fmax(d, sqrt(dx * dx + dy * dy + dz * dz));
	}
	mv_cli_note(o->quiet, "mv-mesh --params %s | mv-equilibrium (the recipe, from the mesh's "
	            "guess): %s, largest distance %.3e cm", o->params_out,
	            d < 1e-6 ? "the same valve" : "ANOTHER equilibrium of the fitted coefficients", d);
	if (d >= 1e-6)
		judge_line(o->quiet, "that one", m);
	mv_stream_free(m);
	return 0;
}

static int
fit(const options *o, mv_fit *f, mv_stream *s, const mv_params *p0, mv_err *e)
{
	double x[MV_FIT_MAXVARY], phi;
	mv_params pf = *p0;
	mv_fit_result r;
	int i;

	for (i = 0; i < mv_fit_size(f); i++)
		x[i] = 1;
	if (mv_fit_eval(f, x, &phi, NULL, e) || mv_fit_store(f, s, &pf, e))
		return 1;
	judge_line(o->quiet, "start", s);
	if (mv_fit_run(f, x, o->quiet ? NULL : progress, f, &r, e) || mv_fit_store(f, s, &pf, e))
		return 1;
	summary(o, f, x, &r);
	judge_line(o->quiet, "fitted", s);
	if (o->target && !o->quiet && identifiability(o, f, e))
		return 1;
	mv_meta_set(s, "params", "%s", o->params_out ? o->params_out : "mv-fit");
	return o->params_out && (write_params(o->params_out, &pf, e) ||
	                         (!o->quiet && resolve_note(o, s, &pf, e)));
}

static int
run(const options *o, mv_stream *s, mv_err *e)
{
	mv_params p0;
	mv_fit_vary v;
	mv_fit *f = NULL;
	mv_stream *target = NULL;
	mv_fit_goals g = o->g;
	int rc;

	if (coefficients(o, &p0, &v, e))
		return 1;
	if (o->target && mv_stream_read_path(&target, o->target, e))
		return mv_err_prefix(e, "--target");
	g.target = target;
	rc = mv_fit_new(&f, s, &p0, &v, o->p, &g, &o->fo, e) ||
	     (o->check            ? check_gradient(o, f, e)
	      : o->gradient_fd > 0 ? compare_fd(o, f, e)
	                           : fit(o, f, s, &p0, e) ||
	                                 mv_stream_write(s, stdout, mv_cli_cmdline(), e));
	mv_fit_free(f);
	mv_stream_free(target);
	return rc;
}

int
main(int argc, char **argv)
{
	options o;
	mv_stream *s = NULL;
	mv_err e;
	int rc;

	mv_cli_init(argc, argv);
	if ((rc = parse(&o, argc, argv)))
		return rc == 1 ? mv_cli_close_stdout() : mv_cli_usage_status();
	if (mv_cli_opterrs())
		return mv_cli_usage_status();
	rc = mv_stream_read_path(&s, o.input, &e) || run(&o, s, &e);
	mv_stream_free(s);
	if (rc)
		return mv_cli_fail("%s", e.msg);
	return mv_cli_close_stdout();
}
