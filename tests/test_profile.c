/* Profiles: Horner's rule against the naive sum, slopes against central
 * differences, scaling, ranges and callbacks. */
#include "engine_common.h"

/* naive sum of c_k x^k and its derivative, with the sum of |terms| as the
 * scale that rounding is measured against */
static void naive(const double *c, size_t n, double x, double *g, double *dg,
                  double *scale)
{
    *g = *dg = *scale = 0;
    for (size_t k = 0; k < n; k++) {
        *g += c[k] * pow(x, (double)k);
        *scale += fabs(c[k] * pow(x, (double)k));
        if (k) *dg += k * c[k] * pow(x, (double)k - 1);
    }
}

static void test_horner_matches_naive_sum(void **state)
{
    uint64_t seed = 12345;
    double c[13];
    (void)state;
    for (int trial = 0; trial < 20; trial++) {
        for (int k = 0; k < 13; k++) c[k] = rnd_in(&seed, -2, 2);
        profile_t *p = profile_poly(c, 13);
        assert_non_null(p);
        for (double u = -1.2; u <= 1.2; u += 0.1) {
            double g, dg, gn, dgn, sc, dsc = 0;
            assert_int_equal(profile_eval(p, u, &g, &dg), FL_OK);
            naive(c, 13, u, &gn, &dgn, &sc);
            for (int k = 1; k < 13; k++) dsc += fabs(k * c[k] * pow(u, k - 1));
            /* rounding only: 13 terms, a few ulps of the largest term each */
            NEAR(g, gn, 1e-14 * sc + 1e-300, "g");
            NEAR(dg, dgn, 1e-14 * dsc + 1e-300, "g'");
        }
        profile_free(p);
    }
}

static void test_slope_is_derivative_of_g(void **state)
{
    profile_t *p = flanged_poly();
    (void)state;
    for (double u = -0.7; u <= 0.7; u += 0.05) {
        double g, dg, gp, gm, d, h = 1e-4;
        assert_int_equal(profile_eval(p, u, &g, &dg), FL_OK);
        assert_int_equal(profile_eval(p, u + h, &gp, &d), FL_OK);
        assert_int_equal(profile_eval(p, u - h, &gm, &d), FL_OK);
        /* central difference error h^2/6 |g'''|, g''' = 0.12 + 672 u^5 <= 113
         * for |u| <= 0.7: below 2e-7 */
        NEAR(dg, (gp - gm) / (2 * h), 1e-6, "slope vs central difference");
    }
    profile_free(p);
}

static void test_scaled_poly_is_poly_in_x(void **state)
{
    const double c[4] = { 0.1, -0.3, 0.25, 0.05 };
    double u0 = 0.4, us = 2.5;
    profile_t *p = profile_poly_scaled(c, 4, u0, us);
    (void)state;
    assert_non_null(p);
    for (double u = -3; u <= 3; u += 0.25) {
        double g, dg, x = (u - u0) / us;
        double ge = c[0] + x * (c[1] + x * (c[2] + x * c[3]));
        double dge = (c[1] + x * (2 * c[2] + 3 * x * c[3])) / us;
        assert_int_equal(profile_eval(p, u, &g, &dg), FL_OK);
        NEAR(g, ge, 1e-15, "scaled g");
        NEAR(dg, dge, 1e-15, "scaled g' = (dg/dx)/uscale");
    }
    profile_free(p);
    assert_null(profile_poly_scaled(c, 4, 0, 0));
    assert_null(profile_poly_scaled(c, 0, 0, 1));
}

static void test_conical_and_constant_poly(void **state)
{
    const double one[1] = { 3.5 };
    profile_t *p = profile_conical(0.05), *q = profile_poly(one, 1);
    double g, dg;
    (void)state;
    assert_int_equal(profile_eval(p, -0.3, &g, &dg), FL_OK);
    NEAR(g, -0.015, 1e-17, "conical g");
    NEAR(dg, 0.05, 0, "conical slope");
    assert_int_equal(profile_eval(q, 7, &g, &dg), FL_OK);
    NEAR(g, 3.5, 0, "constant g");
    NEAR(dg, 0, 0, "constant slope");
    profile_free(p);
    profile_free(q);
    profile_free(NULL);
}

static void test_range_and_non_finite(void **state)
{
    profile_t *p = profile_conical(0.05);
    double g, dg;
    (void)state;
    p->umin = -0.5;
    p->umax = 0.75;
    assert_int_equal(profile_eval(p, 0.75, &g, &dg), FL_OK);
    assert_int_equal(profile_eval(p, -0.5, &g, &dg), FL_OK);
    assert_int_equal(profile_eval(p, 0.7500001, &g, &dg), FL_EOFFPROFILE);
    assert_int_equal(profile_eval(p, -0.51, &g, &dg), FL_EOFFPROFILE);
    assert_int_equal(profile_eval(p, NAN, &g, &dg), FL_ENONFINITE);
    p->umin = -HUGE_VAL;
    p->umax = HUGE_VAL;
    assert_int_equal(profile_eval(p, HUGE_VAL, &g, &dg), FL_ENONFINITE);
    profile_free(p);
}

static int cb_square(void *ctx, double u, double *g, double *dg)
{
    int *calls = ctx;
    ++*calls;
    if (u > 1) return FL_ECALLBACK;
    *g = u * u;
    *dg = u > 0.9 ? NAN : 2 * u;
    return FL_OK;
}

static void test_callback_status_passes_through(void **state)
{
    int calls = 0;
    profile_t *p = profile_callback(cb_square, &calls);
    double g, dg;
    (void)state;
    assert_int_equal(profile_eval(p, 0.5, &g, &dg), FL_OK);
    NEAR(g, 0.25, 0, "callback g");
    NEAR(dg, 1.0, 0, "callback slope");
    assert_int_equal(profile_eval(p, 2, &g, &dg), FL_ECALLBACK);
    assert_int_equal(profile_eval(p, 0.95, &g, &dg), FL_ENONFINITE);
    assert_int_equal(calls, 3);
    profile_free(p);
    assert_null(profile_callback(NULL, NULL));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_horner_matches_naive_sum),
        cmocka_unit_test(test_slope_is_derivative_of_g),
        cmocka_unit_test(test_scaled_poly_is_poly_in_x),
        cmocka_unit_test(test_conical_and_constant_poly),
        cmocka_unit_test(test_range_and_non_finite),
        cmocka_unit_test(test_callback_status_passes_through),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
