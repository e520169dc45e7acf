/* test_motion: the periodic motion of moving targets (force.h, mv-model(7)
 * 7.5): anchors and anchor velocities against the paper's formula over
 * three cycles, the dashpot's U_t, the energy's moving anchor, the
 * paper's knots, the stream round trip and the reader's refusals. */
#include <stdlib.h>
#include <string.h>

#include "mv.h"
#include "t.h"

static const double shift[3] = {1.25, 0, 0.25}, times[5] = {0, 0.1, 0.46, 0.5, 0.8};

/* mv-model(7) section 7.5 written out: frac(t') and its slope, t' = t mod 0.8. */
static double
paper_frac(double t, double *slope)
{
	double tp = t - 0.8 * floor(t / 0.8);

	*slope = tp < 0.1 ? 10 : tp < 0.46 ? 0 : tp < 0.5 ? -25 : 0;
	return tp < 0.1 ? tp / 0.1 : tp < 0.46 ? 1 : tp < 0.5 ? (0.5 - tp) / 0.04 : 0;
}

/* Two targets at vertices 0 and 1: 0 fixed with a velocity, 1 moving with
 * the paper's motion on top of its own velocity. */
static long tv[2] = {0, 1};
static double tk[2] = {4, 7.5751345e5 / 3}, teta[2] = {0.1, 1515.027 / 3};
static double tX0[6] = {0.3, -0.2, 0.1, 0.5, -1, 2}, tV[6] = {0.01, 0, -0.02, 0.03, 0.02, 0};
static unsigned char tmoving[2] = {0, 1};

static mv_targets
two_targets(void)
{
	mv_targets t = {.n = 2, .v = tv, .k = tk, .eta = teta, .X0 = tX0, .V = tV, .moving = tmoving};
	mv_err e;

	if (mv_force_motion_paper(shift, times, &t.motion, &e))
		fprintf(stderr, "paper motion: %s\n", e.msg);
	return t;
}

static void
paper_knots(void)
{
	static const double want[5][4] = {
		{0, 0, 0, 0}, {0.1, 1.25, 0, 0.25}, {0.46, 1.25, 0, 0.25}, {0.5, 0, 0, 0}, {0.8, 0, 0, 0}};
	static const double late[5] = {0.05, 0.1, 0.46, 0.5, 0.8}, bad[5] = {0, 0.2, 0.1, 0.5, 0.8};
	static const double down[3] = {-1, -2, -3};
	mv_motion m;
	mv_err e;
	double d[3], u[3];
	int j, c, same = 1;

	CHECK(mv_force_motion_paper(shift, times, &m, &e) == 0 && m.n == 5, "paper's motion: 5 knots");
	for (j = 0; j < 5 && m.n == 5; j++) {
		same &= m.t[j] == want[j][0];
		for (c = 0; c < 3; c++)
			same &= m.d[3 * j + c] == want[j][c + 1] && !signbit(m.d[3 * j + c]);
	}
	CHECK(same, "paper's knots are the rows 0 0 0 0 / 0.1 1.25 0 0.25 / 0.46 1.25 0 0.25 / "
	      "0.5 0 0 0 / 0.8 0 0 0 exactly");
	mv_force_motion_free(&m);
	mv_force_motion_paper(down, times, &m, &e);
	CHECK(m.n == 5 && m.d[3] == -1 && !signbit(m.d[0]) && !signbit(m.d[9]) && !signbit(m.d[12]),
	      "a negative shift: -1 at T1, +0 (not -0, which the stream would print) at T0, T3, T4");
	mv_force_motion_free(&m);
	CHECK(mv_force_motion_paper(shift, late, &m, &e) == 0 && m.n == 6 && m.t[0] == 0 &&
	      m.t[1] == 0.05 && m.d[3] == 0 && m.d[6] == 1.25, "T0 = 0.05 > 0: a knot at 0, still until T0");
	mv_force_motion_at(&m, 0.03, d, u);
	CHECK(d[0] == 0 && u[0] == 0, "T0 = 0.05: d = 0 and no velocity at t = 0.03 (got %g, %g)", d[0], u[0]);
	mv_force_motion_at(&m, 0.075, d, u);
	CHECK_NEAR(d[0], 0.625, 1e-15, "T0 = 0.05: half way at t = 0.075");
	mv_force_motion_free(&m);
	CHECK(mv_force_motion_paper(shift, bad, &m, &e) == 1 && strstr(e.msg, "T2 0.1") &&
	      strstr(e.msg, "increasing") && m.n == 0, "times 0 0.2 0.1 0.5 0.8 refused: %s", e.msg);
}

/* Compares target 1's anchor with the formula at time t; updates worst
 * position and velocity errors, and for target 0 that it stays X0 + t V. */
static void
compare(const mv_targets *t, double time, double *wx, double *wu, int *fixed_ok)
{
	double X[3], U[3], s, f = paper_frac(time, &s);
	int c;

	mv_force_target_at(t, 1, time, X, U);
	for (c = 0; c < 3; c++) {
		*wx = fmax(*wx, fabs(X[c] - (tX0[3 + c] + time * tV[3 + c] + f * shift[c])));
		*wu = fmax(*wu, fabs(U[c] - (tV[3 + c] + s * shift[c])));
	}
	mv_force_target_at(t, 0, time, X, U);
	for (c = 0; c < 3; c++)
		*fixed_ok &= X[c] == tX0[c] + time * tV[c] && U[c] == tV[c];
}

static void
anchors(void)
{
	static const double knots[5] = {0, 0.1, 0.46, 0.5, 0.8}, off[4] = {-1e-9, -1e-12, 1e-12, 1e-9};
	mv_targets t = two_targets();
	double wx = 0, wu = 0, X[3], U[3];
	int i, p, j, q, fixed_ok = 1, n = 0;

	for (i = 0; i <= 2400; i++, n++)
		compare(&t, i * 1e-3 + 3e-11, &wx, &wu, &fixed_ok);   /* off the knots */
	CHECK(wx < 1e-13 && wu < 1e-9, "anchor and velocity of the paper's formula at %d times in "
	      "[0, 2.4] (worst %.3g cm, %.3g cm/s)", n, wx, wu);
	wx = wu = 0;
	for (p = 0, n = 0; p < 3; p++)
		for (j = 0; j < 5; j++)
			for (q = 0; q < 4; q++) {
				double time = p * 0.8 + knots[j] + off[q];
				if (time >= 0)
					compare(&t, time, &wx, &wu, &fixed_ok), n++;
			}
	CHECK(wx < 1e-13 && wu < 1e-6, "the same at %d times within 1e-9 s of a knot, 3 cycles "
	      "(worst %.3g cm, %.3g cm/s)", n, wx, wu);
	CHECK(fixed_ok, "the fixed target stays at X0 + t V with velocity V, bit for bit");
	mv_force_target_at(&t, 1, 0.1, X, U);
	CHECK(U[0] == tV[3] && X[0] == tX0[3] + 0.1 * tV[3] + 1.25, "at the knot 0.1 the velocity is the "
	      "next interval's (0), the anchor full (got %.17g)", U[0] - tV[3]);
	mv_force_target_at(&t, 1, 0.46, X, U);
	CHECK_NEAR(U[0] - tV[3], -31.25, 1e-12, "at the knot 0.46: -31.25 cm/s, the return's");
	mv_force_target_at(&t, 1, 0.5, X, U);
	CHECK(U[0] == tV[3] && U[2] == tV[5], "at the knot 0.5: still (velocity V)");
	mv_force_target_at(&t, 1, 1.6, X, U);
	CHECK_NEAR(U[2] - tV[5], 2.5, 1e-12, "at t = 1.6 (the third cycle's start): rising, 2.5 cm/s in z");
	mv_force_target_at(&t, 1, 0.8 + 0.25, X, U);
	CHECK_NEAR(X[0], tX0[3] + 1.05 * tV[3] + 1.25, 1e-13, "second cycle, t = 1.05: full shift");
	mv_force_motion_free(&t.motion);
}

static void
dashpot_and_energy(void)
{
	mv_targets t = two_targets();
	double a[3], ua[3], X[6] = {0}, U[6] = {0}, F[6] = {0}, r[3] = {0.02, -0.01, 0.03}, E, s, f;
	double time = 0.05, want, r2 = 0, dv = 0;
	int c, exact = 1;

	t.n = 2;
	mv_force_target_at(&t, 1, time, a, ua);
	for (c = 0; c < 3; c++)   /* vertex 1 displaced by r from its anchor, at its velocity */
		X[3 + c] = a[c] - r[c], U[3 + c] = ua[c];
	mv_force_target_at(&t, 0, time, X, U);   /* vertex 0 on its anchor */
	mv_force_targets_add(&t, X, U, time, F);
	for (c = 0; c < 3; c++)
		exact &= F[3 + c] == tk[1] * (a[c] - X[3 + c]);
	CHECK(exact && fabs(F[3] - tk[1] * r[0]) < 1e-9 * tk[1], "moving target with its vertex's velocity: "
	      "F = k r, no damping (F_x %.10g, k r_x %.10g)", F[3], tk[1] * r[0]);
	for (c = 0; c < 3; c++)   /* vertex at rest: the dashpot sees U_t */
		U[3 + c] = 0, F[3 + c] = 0, r2 += r[c] * r[c], dv += r[c] * ua[c];
	mv_force_targets_add(&t, X, U, time, F);
	want = (tk[1] + teta[1] * dv / r2) * r[0];
	CHECK_REL(F[3], want, 1e-9, "vertex at rest: F = (k + eta r.U_t/|r|^2) r, U_t = (12.5, 0, 2.5) + V");
	E = mv_force_targets_energy(&t, X, time);
	CHECK_REL(E, 0.5 * tk[1] * r2, 1e-9, "energy k |r|^2 / 2 about the moving anchor");
	f = paper_frac(0.3, &s);
	mv_force_target_at(&t, 0, 0.3, X, U);   /* vertex 0 on its anchor; vertex 1 at X0 + t V, */
	for (c = 0; c < 3; c++)                  /* frac shift from its moving one */
		X[3 + c] = tX0[3 + c] + 0.3 * tV[3 + c];
	E = mv_force_targets_energy(&t, X, 0.3);
	CHECK_REL(E, 0.5 * tk[1] * f * f * (1.25 * 1.25 + 0.25 * 0.25), 1e-12,
	          "energy at t = 0.3 with the vertex left at X0 + t V: k |shift|^2 / 2");
	mv_force_motion_free(&t.motion);
}

/* Reads text as a stream; 0 and the targets, or 1 with the message. */
static int
read_text(const char *text, mv_targets *t, mv_err *e)
{
	FILE *f = fmemopen((void *)text, strlen(text), "r");
	mv_stream *s = NULL;
	int rc;

	e->msg[0] = 0;
	rc = mv_stream_read(&s, f, "<test>", e) || mv_force_targets_read(s, t, e);
	fclose(f);
	mv_stream_free(s);
	return rc;
}

static mv_stream *
reread(const mv_stream *s)
{
	char *buf = NULL;
	size_t n = 0;
	FILE *f = open_memstream(&buf, &n);
	mv_stream *r = NULL;
	mv_err e;

	if (mv_stream_write(s, f, NULL, &e))
		fprintf(stderr, "write: %s\n", e.msg);
	fclose(f);
	f = fmemopen(buf, n, "r");
	if (mv_stream_read(&r, f, "<round trip>", &e))
		fprintf(stderr, "read: %s\n", e.msg);
	fclose(f);
	free(buf);
	return r;
}

/* A stream of 3 vertices with targets at 0, 1 and 2. */
static mv_stream *
small_stream(void)
{
	mv_stream *s = mv_stream_new();
	mv_table *v = mv_stream_add_table(s, "vertices", 3), *t;
	long i;

	mv_table_add_num(v, "x"), mv_table_add_num(v, "y"), mv_table_add_num(v, "z");
	mv_table_add_word(v, "region");
	t = mv_stream_add_table(s, "targets", 3);
	mv_table_add_num(t, "vertex"), mv_table_add_num(t, "k"), mv_table_add_num(t, "eta");
	for (i = 0; i < 3; i++) {
		mv_table_num(v, "x")[i] = 1.0 / (double)(i + 3);
		mv_table_num(v, "z")[i] = -0.1 * (double)i;
		mv_col_set(mv_table_word(v, "region"), i, "papillary");
		mv_table_num(t, "vertex")[i] = (double)i;
		mv_table_num(t, "k")[i] = 10, mv_table_num(t, "eta")[i] = 1;
	}
	return s;
}

static void
round_trip(void)
{
	static const double odd_t[4] = {0, 1.0 / 3, 0.7, 0.9}, odd_d[12] = {0.1, 0, 0, 1.0 / 7, -0.3, 0, 0,
	                                                                   2.0 / 3, 1e-9, 0.1, 0, 0};
	static unsigned char flags[3] = {1, 0, 1};
	mv_stream *s = small_stream(), *r;
	mv_targets w = {.n = 3, .moving = flags, .motion = {4, (double *)odd_t, (double *)odd_d}}, a, b;
	mv_err e;
	double Xa[3], Ua[3], Xb[3], Ub[3];
	long i, j;
	int same = 1, rc;

	rc = mv_force_targets_write_motion(&w, s, &e);
	CHECK(rc == 0 && mv_stream_table(s, "motion") && mv_table_num(mv_stream_table(s, "targets"), "moving"),
	      "written: a motion section and a moving column");
	r = reread(s);
	CHECK(r && mv_force_targets_read(s, &a, &e) == 0 && mv_force_targets_read(r, &b, &e) == 0,
	      "written motion read back");
	CHECK(b.motion.n == 4 && b.moving && b.moving[0] == 1 && b.moving[1] == 0 && b.moving[2] == 1,
	      "knots and flags read back");
	for (j = 0; j < 4 && b.motion.n == 4; j++)
		same &= b.motion.t[j] == odd_t[j] && !memcmp(b.motion.d + 3 * j, odd_d + 3 * j, 3 * sizeof *odd_d);
	for (i = 0; i < 3 && b.n == 3; i++)
		for (j = 0; j <= 300; j++) {
			double time = j * 0.009 + 1e-4;
			mv_force_target_at(&a, i, time, Xa, Ua);
			mv_force_target_at(&b, i, time, Xb, Ub);
			same &= !memcmp(Xa, Xb, sizeof Xa) && !memcmp(Ua, Ub, sizeof Ua);
		}
	CHECK(same, "round trip: the same knots and the same anchors and velocities bit for bit");
	mv_force_targets_free(&a);
	mv_force_targets_free(&b);
	mv_stream_free(r);
	w.motion.n = 0;   /* a still run dumps no motion */
	rc = mv_force_targets_write_motion(&w, s, &e);
	CHECK(rc == 0 && !mv_stream_table(s, "motion") &&
	      mv_table_col(mv_stream_table(s, "targets"), "moving") < 0 &&
	      mv_stream_table(s, "targets")->ncol == 3, "no motion: the motion section and the moving column removed");
	r = reread(s);
	CHECK(r && mv_force_targets_read(r, &b, &e) == 0 && b.n == 3 && !b.moving && !b.motion.n,
	      "and the stream reads back with fixed targets");
	mv_force_targets_free(&b);
	mv_stream_free(r);
	w.n = 2;
	CHECK(mv_force_targets_write_motion(&w, s, &e) == 1 && strstr(e.msg, "2 targets, 3 rows"),
	      "targets that do not match the stream's refused: %s", e.msg);
	mv_stream_free(s);
}

#define HEAD "mv 1\nvertices 2 x y z region\n0 0 0 papillary\n1 0 0 ring\n"

static void
refused(const char *name, const char *text, const char *want1, const char *want2)
{
	mv_targets t;
	mv_err e;
	int rc = read_text(text, &t, &e);

	CHECK(rc == 1 && strstr(e.msg, want1) && strstr(e.msg, want2) && t.n == 0 && !t.moving &&
	      !t.motion.n, "%s refused: %s", name, e.msg);
}

static void
refusals(void)
{
	static const char good[] = HEAD "targets 2 vertex k eta moving\n0 1 1 1\n1 1 1 0\n"
	                                "motion 3 t dx dy dz\n0 0 0 0\n0.2 1 0 0\n0.5 0 0 0\nend\n";
	mv_targets t;
	mv_err e;
	double X[3], U[3];

	CHECK(read_text(good, &t, &e) == 0 && t.moving && t.motion.n == 3, "a good motion reads: %s", e.msg);
	mv_force_target_at(&t, 0, 0.6, X, U);
	CHECK(fabs(X[0] - 0.5) < 1e-15 && U[0] == 5, "its anchor at t = 0.6 (0.1 into the second period): "
	      "0.5, 5 cm/s (got %.17g, %.17g)", X[0], U[0]);
	mv_force_targets_free(&t);
	refused("t not increasing", HEAD "targets 1 vertex k eta moving\n0 1 1 1\n"
	        "motion 4 t dx dy dz\n0 0 0 0\n0.2 1 0 0\n0.2 1 0 0\n0.5 0 0 0\nend\n",
	        "motion row 3: t 0.2", "strictly increasing");
	refused("t[0] = 0.1", HEAD "targets 1 vertex k eta moving\n0 1 1 1\n"
	        "motion 2 t dx dy dz\n0.1 0 0 0\n0.5 0 0 0\nend\n", "motion row 1: t 0.1", "expected 0");
	refused("d(end) != d(0)", HEAD "targets 1 vertex k eta moving\n0 1 1 1\n"
	        "motion 3 t dx dy dz\n0 0 0 0\n0.2 1 0 0\n0.5 0 0 1e-12\nend\n", "motion row 3: d (0, 0, 9.9",
	        "periodic");
	refused("one row", HEAD "motion 1 t dx dy dz\n0 0 0 0\nend\n", "motion: 1 rows", "at least 2");
	refused("moving 2", HEAD "targets 2 vertex k eta moving\n0 1 1 1\n1 1 1 2\n"
	        "motion 2 t dx dy dz\n0 0 0 0\n0.5 0 0 0\nend\n", "targets row 2 (line 7): moving 2", "expected 0 or 1");
	refused("moving yes", HEAD "targets 1 vertex k eta moving\n0 1 1 yes\n"
	        "motion 2 t dx dy dz\n0 0 0 0\n0.5 0 0 0\nend\n", "targets row 1 (line 6): moving 'yes'", "0 or 1");
	refused("moving without motion", HEAD "targets 2 vertex k eta moving\n0 1 1 0\n1 1 1 0\nend\n",
	        "targets: column moving", "motion section");
	refused("a motion before the vertices", "mv 1\nmotion 2 t dx dy dz\n0 0 0 0\n0.5 0 0 0\nend\n",
	        "motion", "before the vertices");
	refused("a motion without dz", HEAD "motion 2 t dx dy\n0 0 0\n0.5 0 0\nend\n", "motion",
	        "missing column 'dz'");
	CHECK(read_text(HEAD "targets 1 vertex k eta\n0 1 1\nmotion 2 t dx dy dz\n0 0 0 0\n0.5 0 0 0\nend\n",
	                &t, &e) == 0 && !t.moving && t.motion.n == 2, "a motion without moving targets is allowed");
	mv_force_targets_free(&t);
}

/* The fixed targets' force is the old one, bit for bit, with or without a
 * motion in the structure. */
static void
fixed_unchanged(void)
{
	mv_targets t = two_targets();
	double X[6] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, U[6] = {1, -2, 3, 0.5, 0, 1}, F[6] = {0}, G[6] = {0};
	double r[3], dv = 0, r2 = 0, c;
	int d, same = 1;

	mv_force_targets_add(&t, X, U, 0.07, F);
	for (d = 0; d < 3; d++) {
		r[d] = t.X0[d] + 0.07 * t.V[d] - X[d];
		r2 += r[d] * r[d];
		dv += r[d] * (t.V[d] - U[d]);
	}
	c = t.k[0] + t.eta[0] * dv / r2;
	for (d = 0; d < 3; d++)
		same &= F[d] == c * r[d];
	t.moving = NULL;
	mv_force_targets_add(&t, X, U, 0.07, G);
	CHECK(same && !memcmp(F, G, 3 * sizeof *F), "a fixed target's force is the formula's bit for bit, "
	      "moving targets beside it or not");
	mv_force_motion_free(&t.motion);
}

/* Every target, moving or fixed, wherever it stands among the others,
 * feels the formula's force about the anchor mv_force_target_at gives. */
static void
mixed_order(void)
{
	static const unsigned char pattern[3][7] = {
		{1, 0, 0, 1, 1, 0, 1}, {0, 0, 0, 0, 0, 0, 1}, {1, 1, 1, 1, 1, 1, 1}};
	static long v[7] = {6, 0, 5, 1, 4, 2, 3};
	double k[7], eta[7], X0[21], V[21], X[21], U[21];
	unsigned char flags[7];
	mv_targets t = {.n = 7, .v = v, .k = k, .eta = eta, .X0 = X0, .V = V, .moving = flags};
	mv_err e;
	int p, i, c, same = 1;

	for (i = 0; i < 21; i++)
		X0[i] = sin(i), V[i] = 0.01 * cos(i), X[i] = 0.5 * cos(3 * i), U[i] = sin(2 * i);
	for (i = 0; i < 7; i++)
		k[i] = 1 + i, eta[i] = 0.5 * i;
	mv_force_motion_paper(shift, times, &t.motion, &e);
	for (p = 0; p < 3; p++) {
		double F[21] = {0};
		memcpy(flags, pattern[p], sizeof flags);
		mv_force_targets_add(&t, X, U, 0.47, F);
		for (i = 0; i < 7; i++) {
			double a[3], ua[3], r[3], r2 = 0, dv = 0, f;
			mv_force_target_at(&t, i, 0.47, a, ua);
			for (c = 0; c < 3; c++) {
				r[c] = a[c] - X[3 * v[i] + c];
				r2 += r[c] * r[c], dv += r[c] * (ua[c] - U[3 * v[i] + c]);
			}
			f = k[i] + eta[i] * dv / r2;
			for (c = 0; c < 3; c++)
				same &= F[3 * v[i] + c] == f * r[c];
			same &= flags[i] == (a[0] != X0[3 * i] + 0.47 * V[3 * i]);   /* the moving ones moved */
		}
	}
	CHECK(same, "moving targets first, last, in runs and alone among fixed ones: each feels "
	      "the formula's force about its anchor, bit for bit");
	mv_force_motion_free(&t.motion);
}

int
main(void)
{
	paper_knots();
	anchors();
	dashpot_and_energy();
	round_trip();
	refusals();
	fixed_unchanged();
	mixed_order();
	return t_done();
}
