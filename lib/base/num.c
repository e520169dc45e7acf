/* num.c: %.17g formatting and strtod parsing without big-number arithmetic
 * in the common case.
 *
 * Both directions multiply a 64-bit integer by a 64-bit approximation P of
 * a power of ten (10^s ~ P 2^pe, P truncated from a 128-bit running
 * product, relative error < 2^-63).  The 128-bit product then carries a
 * relative error < 2^-62; where that could change the rounding, the C
 * library decides.  The table is built once, on first use.
 */
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/num.h"

typedef unsigned __int128 u128;

#define SMIN (-348)
#define SMAX 348
static uint64_t pmant[SMAX - SMIN + 1];
static int pexp[SMAX - SMIN + 1];
static pthread_once_t once = PTHREAD_ONCE_INIT;

static int
bitlen128(u128 x)
{
	uint64_t hi = (uint64_t)(x >> 64);

	return hi ? 128 - __builtin_clzll(hi) : x ? 64 - __builtin_clzll((uint64_t)x) : 0;
}

/* 10^s = M 2^e with M a 128-bit integer whose top bit is set, kept by
 * repeated multiplication or division by ten (truncation error 2^-127 a
 * step). */
static void
build_table(void)
{
	u128 one = (u128)1 << 127, m = one;
	int e = -127, s;

	for (s = 0; s <= SMAX; s++) {
		pmant[s - SMIN] = (uint64_t)(m >> 64);
		pexp[s - SMIN] = e + 64;
		/* m * 10 = t 2^64 + low with t < 2^68 */
		u128 lo = (u128)(uint64_t)m * 10, t = (m >> 64) * 10 + (lo >> 64);
		int sh = bitlen128(t) - 64;
		m = (t << (64 - sh)) | ((u128)(uint64_t)lo >> sh);
		e += sh;
	}
	m = one;
	e = -127;
	for (s = 0; s >= SMIN; s--) {
		pmant[s - SMIN] = (uint64_t)(m >> 64);
		pexp[s - SMIN] = e + 64;
		u128 q = m / 10, r = m % 10;
		int sh = 128 - bitlen128(q);
		m = (q << sh) | ((r << sh) / 10);
		e -= sh;
	}
}

/* ---- formatting ---------------------------------------------------------- */

static int
format_slow(double v, char *buf)
{
	return snprintf(buf, 32, "%.17g", v);
}

/* Digits of D (17 of them) with decimal exponent E, in %.17g's layout. */
static int
layout(int neg, uint64_t D, int E, char *buf)
{
	char dig[17];
	int n = 17, i, len = 0;

	for (i = 16; i >= 0; i--) {
		dig[i] = (char)('0' + D % 10);
		D /= 10;
	}
	while (n > 1 && dig[n - 1] == '0')
		n--;
	if (neg)
		buf[len++] = '-';
	if (E < -4 || E >= 17) {
		buf[len++] = dig[0];
		if (n > 1) {
			buf[len++] = '.';
			memcpy(buf + len, dig + 1, (size_t)(n - 1));
			len += n - 1;
		}
		return len + sprintf(buf + len, "e%c%02d", E < 0 ? '-' : '+', E < 0 ? -E : E);
	}
	if (E < 0) {
		buf[len++] = '0';
		buf[len++] = '.';
		for (i = 0; i < -E - 1; i++)
			buf[len++] = '0';
		memcpy(buf + len, dig, (size_t)n);
		buf[len + n] = 0;
		return len + n;
	}
	for (i = 0; i <= E; i++)
		buf[len++] = i < n ? dig[i] : '0';
	if (n > E + 1) {
		buf[len++] = '.';
		memcpy(buf + len, dig + E + 1, (size_t)(n - E - 1));
		len += n - E - 1;
	}
	buf[len] = 0;
	return len;
}

/* round(m 2^e 10^s) when decidable: 0 and *D; 1 when ambiguous. */
static int
scaled_round(uint64_t m, int e, int s, uint64_t *D)
{
	u128 prod = (u128)m * pmant[s - SMIN], frac, half, margin;
	int sh = -(e + pexp[s - SMIN]);

	if (sh < 12 || sh > 120)
		return 1;
	frac = prod & (((u128)1 << sh) - 1);
	half = (u128)1 << (sh - 1);
	margin = (u128)1 << (sh - 5);   /* 2^-5 units of D >> the error 2^-6 */
	if (frac + margin >= half && frac <= half + margin)
		return 1;
	*D = (uint64_t)(prod >> sh) + (frac > half);
	return 0;
}

int
mv_num_format(double v, char *buf)
{
	static const uint64_t lo = 10000000000000000ULL, hi = 100000000000000000ULL;
	int bexp, E, tries;
	uint64_t m, D;
	double f;

	if (!isfinite(v) || v == 0 || !isnormal(v))
		return format_slow(v, buf);
	pthread_once(&once, build_table);
	f = frexp(fabs(v), &bexp);              /* |v| = f 2^bexp, f in [0.5, 1) */
	m = (uint64_t)ldexp(f, 53);             /* exact: 53-bit integer */
	E = (int)floor((bexp - 1) * 0.30102999566398120);
	for (tries = 0; tries < 3; tries++) {
		if (16 - E < SMIN || 16 - E > SMAX || scaled_round(m, bexp - 53, 16 - E, &D))
			return format_slow(v, buf);
		if (D >= hi && D != hi)
			E++;
		else if (D < lo)
			E--;
		else
			break;
	}
	if (tries == 3)
		return format_slow(v, buf);
	if (D == hi) {   /* rounded up to the next decade */
		D = lo;
		E++;
	}
	return layout(v < 0, D, E, buf);
}

/* ---- parsing ----------------------------------------------------------- */

static const double exact10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                   1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                   1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* w 10^q correctly rounded, when decidable: 0 and *v. */
static int
scale_decimal(uint64_t w, int q, double *v)
{
	u128 prod, rest, half, margin;
	uint64_t mant;
	int lz, b, cut, e2;

	if (w < (1ULL << 53) && q >= -22 && q <= 22) {   /* both exact: one rounding */
		*v = q >= 0 ? (double)w * exact10[q] : (double)w / exact10[-q];
		return 0;
	}
	if (q < SMIN || q > SMAX)
		return 1;
	pthread_once(&once, build_table);
	lz = __builtin_clzll(w);
	prod = (u128)(w << lz) * pmant[q - SMIN];
	b = bitlen128(prod);
	cut = b - 53;
	rest = prod & (((u128)1 << cut) - 1);
	half = (u128)1 << (cut - 1);
	margin = (u128)1 << (cut - 9);   /* 2^-9 ulp >> the error 2^-10 ulp */
	if (rest + margin >= half && rest <= half + margin)
		return 1;
	mant = (uint64_t)(prod >> cut) + (rest > half);
	e2 = cut + pexp[q - SMIN] - lz;
	if (mant == (1ULL << 53)) {
		mant >>= 1;
		e2++;
	}
	if (e2 + 52 > 1023 || e2 + 52 < -1022)   /* overflow or subnormal */
		return 1;
	*v = ldexp((double)mant, e2);
	return 0;
}

double
mv_num_parse(const char *s, char **end)
{
	const char *p = s;
	uint64_t w = 0;
	int neg = 0, digits = 0, q = 0, any = 0, eneg = 0, ex = 0;
	double v;

	if (*p == '-' || *p == '+')
		neg = *p++ == '-';
	for (; *p >= '0' && *p <= '9'; p++, any = 1)
		if (w || *p != '0') {
			if (++digits > 19)
				return strtod(s, end);
			w = w * 10 + (uint64_t)(*p - '0');
		}
	if (*p == '.')
		for (p++; *p >= '0' && *p <= '9'; p++, any = 1) {
			if (w || *p != '0') {
				if (++digits > 19)
					return strtod(s, end);
				w = w * 10 + (uint64_t)(*p - '0');
			}
			q--;
		}
	if (!any || *p == 'x' || *p == 'X')   /* no digits, or hexadecimal */
		return strtod(s, end);
	if (*p == 'e' || *p == 'E') {
		const char *e = p + 1;
		if (*e == '-' || *e == '+')
			eneg = *e++ == '-';
		if (*e < '0' || *e > '9')
			return strtod(s, end);
		for (; *e >= '0' && *e <= '9'; e++)
			if ((ex = ex * 10 + (*e - '0')) > 100000)
				return strtod(s, end);
		q += eneg ? -ex : ex;
		p = e;
	}
	if (w == 0) {
		*end = (char *)p;
		return neg ? -0.0 : 0.0;
	}
	if (scale_decimal(w, q, &v))
		return strtod(s, end);
	*end = (char *)p;
	return neg ? -v : v;
}

double
mv_num_uniform(uint64_t *state)
{
	*state = *state * 6364136223846793005u + 1442695040888963407u;
	return (double)(*state >> 11) / 9007199254740992.0;   /* 53 bits / 2^53 */
}
