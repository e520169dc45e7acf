/* t.h: the unit-test harness.  Each CHECK prints "ok - name" or
 * "FAIL - name: detail"; tests/run counts the lines.  main returns
 * t_done(), non-zero when anything failed. */
#ifndef MV_T_H
#define MV_T_H

#include <math.h>
#include <stdio.h>

static int t_pass, t_fail;

#define CHECK(cond, ...)                                                   \
	do {                                                                   \
		if (cond) {                                                        \
			t_pass++;                                                      \
			printf("ok - ");                                               \
			printf(__VA_ARGS__);                                           \
			printf("\n");                                                  \
		} else {                                                           \
			t_fail++;                                                      \
			printf("FAIL - ");                                             \
			printf(__VA_ARGS__);                                           \
			printf("  [%s:%d: %s]\n", __FILE__, __LINE__, #cond);          \
		}                                                                  \
	} while (0)

/* |got - want| <= tol, printing both. */
#define CHECK_NEAR(got, want, tol, name)                                   \
	do {                                                                   \
		double g_ = (got), w_ = (want);                                    \
		CHECK(fabs(g_ - w_) <= (tol), "%s: got %.17g, want %.17g (tol %g)", \
		      name, g_, w_, (double)(tol));                                \
	} while (0)

/* Relative: |got - want| <= tol |want|. */
#define CHECK_REL(got, want, tol, name)                                    \
	do {                                                                   \
		double g_ = (got), w_ = (want);                                    \
		CHECK(fabs(g_ - w_) <= (tol) * fabs(w_),                           \
		      "%s: got %.17g, want %.17g (rel tol %g)", name, g_, w_,      \
		      (double)(tol));                                              \
	} while (0)

static int
t_done(void)
{
	fflush(stdout);
	return t_fail != 0;
}

#endif
