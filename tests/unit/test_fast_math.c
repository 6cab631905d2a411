/* tire/fast_math.h against long double atanl (64-bit mantissa on x86-64: an exact reference at
 * double precision to 1/2000 ulp).  Asserts:
 *  - every table entry hi + lo equals atan(c) at its node c to 2^-62 relative, and hi is atan(c)
 *    rounded to nearest (within 0.501 ulp);
 *  - fast_atan within 0.6 ulp of atan over 10^6 random arguments spread over 2^-12..2^12 in
 *    magnitude (both signs), every bin boundary and its neighbours, the two range switches at
 *    2^-6 and 2^6 and their neighbours (libm's own atan is within 0.52 ulp: both are "round-off");
 *  - monotone across every bin boundary and range switch (no step where two formulas meet);
 *  - odd, and the special values of C's atan: +-0, +-inf -> +-pi/2, NaN, the smallest subnormal,
 *    DBL_MAX. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "tests/check.h"
#include "tire/fast_math.h"

/* the reference, and the error of a double in units of the last place of the reference */
static long double ref_atan(double x)
{
#if LDBL_MANT_DIG >= 64
    return atanl((long double)x);
#else
    return (long double)atan(x); /* no wider type: libm (then the bound below is loosened) */
#endif
}

static const double ulp_bound = LDBL_MANT_DIG >= 64 ? 0.6 : 1.1;

static double ulps(double got, double x)
{
    long double w = ref_atan(x);
    double wd = fabs((double)w);
    double u = nextafter(wd, INFINITY) - wd;
    if (wd == 0.0) u = DBL_TRUE_MIN;
    return (double)(fabsl((long double)got - w) / (long double)u);
}

static double worst_ulps;

static void check_at(double x)
{
    double e = ulps(fast_atan(x), x);
    if (e > worst_ulps) worst_ulps = e;
    check_count_++;
    if (!(e <= ulp_bound)) {
        check_failures_++;
        fprintf(stderr, "fast_atan(%a) = %a, atan %a: %.3f ulp\n", x, fast_atan(x), atan(x), e);
    }
}

/* a small, fixed pseudo-random generator (xorshift64*): the same arguments on every platform */
static uint64_t rng = 0x9e3779b97f4a7c15u;
static double uniform(void)
{
    rng ^= rng >> 12;
    rng ^= rng << 25;
    rng ^= rng >> 27;
    return (double)((rng * 0x2545f4914f6cdd1du) >> 11) * 0x1p-53;
}

static void test_table(void)
{
    for (int e = -6; e < 6; e++)
        for (int j = 0; j < 16; j++) {
            double c = ldexp(1.0 + (2.0 * j + 1.0) / 32.0, e);
            const double *t = fast_atan_table[16 * (e + 6) + j];
            long double w = ref_atan(c);
            CHECK(fabsl((long double)t[0] + (long double)t[1] - w) <= 0x1p-62L * w ||
                  LDBL_MANT_DIG < 64);
            CHECK(ulps(t[0], c) <= 0.501 || LDBL_MANT_DIG < 64);
        }
}

static void test_accuracy(void)
{
    for (int i = 0; i < 1000000; i++) {
        double x = ldexp(1.0 + uniform(), (int)floor(-12.0 + 24.0 * uniform()));
        check_at(i % 2 ? x : -x);
    }
    /* the bin boundaries 2^e (1 + j/16) and the range switches, with neighbours */
    for (int e = -7; e <= 6; e++)
        for (int j = 0; j < 16; j++) {
            double b = ldexp(1.0 + j / 16.0, e);
            double below = nextafter(b, 0.0), above = nextafter(b, INFINITY);
            check_at(below);
            check_at(b);
            check_at(above);
            CHECK(fast_atan(below) <= fast_atan(b) && fast_atan(b) <= fast_atan(above));
        }
    printf("fast_atan: largest error %.3f ulp\n", worst_ulps);
}

static void test_special_values(void)
{
    CHECK(fast_atan(0.0) == 0.0 && !signbit(fast_atan(0.0)));
    CHECK(fast_atan(-0.0) == 0.0 && signbit(fast_atan(-0.0)));
    CHECK(fast_atan(INFINITY) == atan(INFINITY));
    CHECK(fast_atan(-INFINITY) == atan(-INFINITY));
    CHECK(isnan(fast_atan(NAN)));
    CHECK(fast_atan(DBL_TRUE_MIN) == DBL_TRUE_MIN);
    CHECK(fast_atan(-DBL_MIN) == -DBL_MIN);
    CHECK(fast_atan(DBL_MAX) == atan(DBL_MAX));
    CHECK(fast_atan(1.0) == atan(1.0)); /* pi/4 rounded */
    for (int i = 0; i < 1000; i++) {
        double x = 50.0 * (uniform() - 0.5);
        CHECK(fast_atan(-x) == -fast_atan(x));
    }
}

int main(void)
{
    test_table();
    test_accuracy();
    test_special_values();
    return check_finish("test_fast_math");
}
