/* test_num: mv_num_format == printf("%.17g") and mv_num_parse == strtod,
 * character for character and bit for bit, on random and awkward doubles. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"
#include "t.h"

static uint64_t rng = 88172645463325252ULL;

static uint64_t
next(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return rng;
}

static double
random_double(int kind)
{
	uint64_t b = next();
	double v;

	switch (kind) {
	case 0:   /* any finite bit pattern */
		do {
			b = next();
			memcpy(&v, &b, sizeof v);
		} while (!isfinite(v));
		return v;
	case 1:   /* the valve's range: cm, dyn */
		return ((double)(b >> 11) / 9007199254740992.0 - 0.5) * pow(10, (double)(next() % 16) - 6);
	default:   /* short decimals, near ties and integers */
		return (double)(int64_t)(b % 2000001 - 1000000) / pow(10, (double)(next() % 8));
	}
}

int
main(void)
{
	static const double special[] = {0.1, 0.5, 1.0 / 3, 2.4240430545454545e6, 4.6, 1e22, 1e23,
	                                 9.999999999999999e22, 5e-324, 2.2250738585072014e-308,
	                                 1.7976931348623157e308, 123456789012345678.0, 1e-5, 1e-4,
	                                 0.00012345678901234567, 99999999999999999.0, 1e16, 1e17,
	                                 0.30000000000000004, 1.5, 2.5, 1e15 + 0.5};
	char mine[40], ref[40], *end;
	long i, kind, fmt_bad = 0, parse_bad = 0, n = 0;
	size_t k;

	for (k = 0; k < sizeof special / sizeof special[0]; k++)
		for (int sign = -1; sign <= 1; sign += 2) {
			double v = sign * special[k];
			mv_num_format(v, mine);
			snprintf(ref, sizeof ref, "%.17g", v);
			CHECK(!strcmp(mine, ref), "format %s: got %s", ref, mine);
			double p = mv_num_parse(ref, &end), q = strtod(ref, NULL);
			CHECK(!memcmp(&p, &q, sizeof p) && !*end, "parse %s", ref);
		}
	for (kind = 0; kind < 3; kind++)
		for (i = 0; i < 300000; i++, n++) {
			double v = random_double((int)kind), p, q;
			int len = mv_num_format(v, mine);
			snprintf(ref, sizeof ref, "%.17g", v);
			fmt_bad += strcmp(mine, ref) != 0 || len != (int)strlen(ref);
			p = mv_num_parse(ref, &end);
			q = strtod(ref, NULL);
			parse_bad += memcmp(&p, &q, sizeof p) != 0 || *end;
			/* shorter decimals too (%.6g, %.15g): the parser must agree on them */
			snprintf(ref, sizeof ref, i % 2 ? "%.6g" : "%.15g", v);
			p = mv_num_parse(ref, &end);
			q = strtod(ref, NULL);
			parse_bad += memcmp(&p, &q, sizeof p) != 0 || *end;
		}
	CHECK(fmt_bad == 0, "format equals %%.17g on %ld random doubles (%ld differ)", n, fmt_bad);
	CHECK(parse_bad == 0, "parse equals strtod on %ld decimals (%ld differ)", 2 * n, parse_bad);
	{
		static const char *odd[] = {"1.", ".5", "+3", "-0", "1e5", "1E-5", "00012.50",
		                            "123456789012345678901234", "1e400", "1e-400", "0x1p3"};
		for (k = 0; k < sizeof odd / sizeof odd[0]; k++) {
			char *e1, *e2;
			double p = mv_num_parse(odd[k], &e1), q = strtod(odd[k], &e2);
			CHECK(!memcmp(&p, &q, sizeof p) && e1 - odd[k] == e2 - odd[k], "parse '%s' like strtod",
			      odd[k]);
		}
		CHECK(mv_num_parse("abc", &end) == 0 && !strcmp(end, "abc"), "no number: end at start");
	}
	return t_done();
}
