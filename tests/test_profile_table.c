/* Table profiles (Steffen interpolation) and the profile file reader,
 * checked against exact values, interpolation theory and the published
 * S1002 definition. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/profile.h"
#include "model/profile_io.h"
#include "model/profile_table.h"
#include "model/status.h"
#include "s1002.h"

#define PRW "data/s1002-wheel-mbench-v3.prw"
#define CSV "data/s1002-wheel-analytic.csv"

static void table_free(profile_t *p)
{
    profile_table_release(p);
    free(p);
}

static profile_t *table_or_fail(const double *u, const double *g, size_t n)
{
    int st = -1;
    profile_t *p = profile_table(u, g, n, &st);
    assert_non_null(p);
    assert_int_equal(st, FL_OK);
    return p;
}

static double eval_g(const profile_t *p, double u, double *dg)
{
    double g, d;
    assert_int_equal(profile_table_eval(p, u, &g, &d), FL_OK);
    if (dg) *dg = d;
    return g;
}

/* The interpolant passes through every point (to rounding: 1e-12 relative). */
static void test_reproduces_points(void **state)
{
    double u[40], g[40];
    for (int i = 0; i < 40; i++) {
        u[i] = i + 0.3 * sin(1.7 * i);             /* uneven spacing */
        g[i] = 5 * cos(0.4 * i) + 0.01 * i * i;    /* rises and falls */
    }
    profile_t *p = table_or_fail(u, g, 40);
    assert_int_equal(p->kind, PROFILE_TABLE);
    assert_true(p->umin == u[0] && p->umax == u[39]);
    for (int i = 0; i < 40; i++)
        assert_true(fabs(eval_g(p, u[i], NULL) - g[i]) <= 1e-12 * fmax(1, fabs(g[i])));
    table_free(p);
}

/* Slope of a smooth monotone function, g = exp(u) on [0, 1] with spacing h.
 * Away from the two end intervals Steffen's slope is the 3-point parabola's,
 * whose error is h^2 f'''/6 at the knots; the Hermite cubic in between adds
 * less, so |error| <= h^2 max|f'''|/4 with max|f'''| = e.  Halving h must
 * cut the error by 4 (second order): ratio in [3.5, 4.5]. */
static double exp_slope_error(int N)
{
    double u[81], g[81], h = 1.0 / N, worst = 0;
    for (int i = 0; i <= N; i++) {
        u[i] = i * h;
        g[i] = exp(u[i]);
    }
    profile_t *p = table_or_fail(u, g, (size_t)N + 1);
    for (int k = 0; k <= 2000; k++) {
        double x = 2 * h + (1 - 4 * h) * k / 2000.0, d;
        eval_g(p, x, &d);
        worst = fmax(worst, fabs(d - exp(x)));
    }
    table_free(p);
    assert_true(worst <= h * h * M_E / 4);
    return worst;
}

static void test_smooth_slope(void **state)
{
    double e20 = exp_slope_error(20), e40 = exp_slope_error(40);
    assert_true(e20 / e40 >= 3.5 && e20 / e40 <= 4.5);
}

/* Steffen's method never overshoots: a step stays within [0, 1] and
 * monotone, and the slope is continuous at the knots (left and right
 * limits agree to 1e-6 relative to the largest slope, 2e-9 away). */
static void test_no_overshoot_continuous_slope(void **state)
{
    double u[] = { 0, 1, 2, 3, 3.2, 4, 5, 6 }, g[] = { 0, 0, 0.02, 0.1, 0.9, 1, 1, 1 };
    profile_t *p = table_or_fail(u, g, 8);
    double prev = -1, dmax = 0;
    for (int k = 0; k <= 6000; k++) {
        double d, v = eval_g(p, k / 1000.0, &d);
        assert_true(v >= 0 && v <= 1);
        assert_true(v >= prev);
        assert_true(d >= 0);
        prev = v;
        dmax = fmax(dmax, d);
    }
    for (int i = 1; i < 7; i++) {
        double dl, dr;
        eval_g(p, u[i] - 1e-9, &dl);
        eval_g(p, u[i] + 1e-9, &dr);
        assert_true(fabs(dl - dr) <= 1e-6 * dmax);
    }
    table_free(p);
}

/* Points given with decreasing u make the same profile. */
static void test_decreasing_input(void **state)
{
    double u[] = { 0, 0.5, 1.5, 2, 3 }, g[] = { 0, 0.1, 0.5, 1.5, 4 };
    double ur[5], gr[5];
    for (int i = 0; i < 5; i++) {
        ur[i] = u[4 - i];
        gr[i] = g[4 - i];
    }
    profile_t *a = table_or_fail(u, g, 5), *b = table_or_fail(ur, gr, 5);
    assert_true(b->umin == 0 && b->umax == 3);
    for (double x = 0; x <= 3; x += 0.125) {
        double da, db;
        assert_true(eval_g(a, x, &da) == eval_g(b, x, &db));
        assert_true(da == db);
    }
    table_free(a);
    table_free(b);
}

static void check_rejects(const double *u, const double *g, size_t n, int code, size_t where)
{
    size_t w = 12345;
    int st = -1, dir = 7;
    assert_int_equal(profile_table_check(u, g, n, &dir, &w), code);
    assert_int_equal(dir, 0);
    if (code != PTABLE_TOO_FEW) assert_int_equal(w, where);
    assert_null(profile_table(u, g, n, &st));
    assert_int_equal(st, FL_EINVAL);
    assert_true(strlen(profile_table_check_str(code)) > 0);
}

static void test_bad_points(void **state)
{
    double u2[] = { 0, 1 }, g2[] = { 0, 1 };
    double ud[] = { 0, 1, 1, 2 }, gd[] = { 0, 1, 2, 3 };
    double um[] = { 0, 1, 2, 1.5, 3 }, gm[] = { 0, 1, 2, 3, 4 };
    double un[] = { 0, 1, 2, 3 }, gn[] = { 0, NAN, 2, 3 };
    double ui[] = { 0, 1, INFINITY, 3 }, gi[] = { 0, 1, 2, 3 };
    check_rejects(u2, g2, 2, PTABLE_TOO_FEW, 0);
    check_rejects(ud, gd, 4, PTABLE_DUPLICATE, 2);
    check_rejects(um, gm, 5, PTABLE_NONMONOTONE, 3);
    check_rejects(un, gn, 4, PTABLE_NONFINITE, 1);
    check_rejects(ui, gi, 4, PTABLE_NONFINITE, 2);
    /* three points are enough */
    int dir = 0;
    assert_int_equal(profile_table_check(u2, g2, 2, NULL, NULL), PTABLE_TOO_FEW);
    assert_int_equal(profile_table_check(gm, um, 3, &dir, NULL), PTABLE_OK);
    assert_int_equal(dir, 1);
}

/* Outside [umin, umax] the contact has run off the profile; the ends
 * themselves are on it. */
static void test_off_profile(void **state)
{
    double u[] = { -1, 0, 2 }, g[] = { 1, 0, 4 }, v, d;
    profile_t *p = table_or_fail(u, g, 3);
    assert_int_equal(profile_table_eval(p, -1, &v, &d), FL_OK);
    assert_true(v == 1);
    assert_int_equal(profile_table_eval(p, 2, &v, &d), FL_OK);
    assert_true(v == 4);
    assert_int_equal(profile_table_eval(p, -1.000001, &v, &d), FL_EOFFPROFILE);
    assert_int_equal(profile_table_eval(p, 2.5, &v, &d), FL_EOFFPROFILE);
    assert_int_equal(profile_table_eval(p, NAN, &v, &d), FL_ENONFINITE);
    table_free(p);
    profile_table_release(NULL);
}

/* --- the reader ----------------------------------------------------------- */

static int read_text(const char *text, const profile_read_opts_t *o, profile_data_t *d)
{
    FILE *f = fmemopen((void *)text, strlen(text), "r");
    assert_non_null(f);
    int st = profile_read_stream(f, PROFILE_FILE_AUTO, o, d);
    fclose(f);
    return st;
}

static void test_read_columns(void **state)
{
    profile_read_opts_t o;
    profile_data_t d;
    profile_read_defaults(&o);

    /* comments (# and !), a header, CRLF, an empty third field */
    const char *csv = "# a comment\r\n! another\r\nS_mm,F_mm,dFdS\r\n"
                      "-1.0,2.5,\r\n0, 1 ,3\r\n\r\n 2.5e0 ,-4, 7 # trailing\r\n";
    assert_int_equal(read_text(csv, &o, &d), FL_OK);
    assert_int_equal(d.format, PROFILE_FILE_COLUMNS);
    assert_int_equal(d.n, 3);
    assert_true(d.u[0] == -1 && d.g[0] == 2.5 && d.u[2] == 2.5 && d.g[2] == -4);
    profile_data_free(&d);

    /* columns by name, scale, flip and a range in final units */
    o.uname = "s_MM";
    o.gname = "dfds";
    o.scale = 2;
    o.flip = 1;
    o.from = -4;
    o.to = 0;
    const char *csv2 = "S_mm,F_mm,dFdS\n-1,9,1\n1,9,2\n2,9,3\n3,9,4\n";
    assert_int_equal(read_text(csv2, &o, &d), FL_OK);
    assert_int_equal(d.n, 2);          /* u = -2, -4; u = 2 dropped */
    assert_true(d.u[0] == -2 && d.g[0] == 4 && d.u[1] == -4 && d.g[1] == 6);
    profile_data_free(&d);

    /* white space separated, columns by number */
    profile_read_defaults(&o);
    o.ucol = 3;
    o.gcol = 1;
    assert_int_equal(read_text("1 2 3\n\t4\t5\t6\n", &o, &d), FL_OK);
    assert_int_equal(d.n, 2);
    assert_true(d.u[1] == 6 && d.g[1] == 4);
    profile_data_free(&d);
}

static void expect_read_error(const char *text, const profile_read_opts_t *o,
                              long line, const char *words)
{
    profile_data_t d;
    assert_int_equal(read_text(text, o, &d), FL_EINVAL);
    assert_int_equal(d.line, line);
    if (!strstr(d.msg, words)) fail_msg("'%s' does not say '%s'", d.msg, words);
    assert_null(d.u);
    profile_data_free(&d);
}

static void test_read_errors(void **state)
{
    profile_read_opts_t o, on;
    profile_read_defaults(&o);
    profile_read_defaults(&on);
    on.uname = "x";
    expect_read_error("1,2\n3,x\n", &o, 2, "not a finite number");
    expect_read_error("u 1\n3 4\n", &o, 1, "column 1 is not a finite number: 'u'");
    expect_read_error("1,2\n3\n", &o, 2, "column 2 is needed");
    expect_read_error("u,g\n1,\n", &o, 2, "column 2 is empty");
    expect_read_error("1 2\n3 nan\n", &o, 2, "not a finite number");
    expect_read_error("1 2\n", &on, 1, "no header");
    expect_read_error("u g\n1 2\n", &on, 1, "no column named 'x'");
    /* SIMPACK */
    expect_read_error("  point.begin\n1 2\n", &o, 3, "not closed");
    expect_read_error("spline.begin\n rotate = 0.1\n point.begin\n 1 2\n point.end\n", &o, 0,
                      "rotate");
    expect_read_error("header.begin\nheader.end\n point.begin\n point.end\n", &o, 0, "no points");
    expect_read_error(" point.begin\n 1 2 3 4\n point.end\n", &o, 2, "y z [weight]");

    profile_data_t d;
    assert_int_equal(profile_read("/nonexistent/profile.txt", 0, &o, &d), FL_EIO);
    assert_non_null(strstr(d.msg, "cannot open"));
    profile_data_free(&d);
}

/* SIMPACK settings: shift, then bounds, then mirror, then inversion. */
static void test_read_simpack_flags(void **state)
{
    const char *prw =
        "! comment\n  header.begin\n    type = 1 ! wheel\n  header.end\n"
        "  spline.begin\n    shift.y = +1.0e+00\n    shift.z = -1\n"
        "    bound.y.min = 0\n    bound.y.max = 3.5\n    bound.z.min = 1\n    bound.z.max = 0\n"
        "    mirror.y = 1\n    mirror.z = 1\n    inversion = 1\n    units.len.f = 1000\n"
        "    point.begin\n    ! y z weight\n!9 9\n"
        "-2 5\n0 6 1.0\n1 7\n2 8\n3 9\n    point.end\n  spline.end\n";
    profile_read_opts_t o;
    profile_data_t d;
    profile_read_defaults(&o);
    assert_int_equal(read_text(prw, &o, &d), FL_OK);
    assert_int_equal(d.format, PROFILE_FILE_SIMPACK);
    assert_int_equal(d.simpack_type, 1);
    assert_true(d.units_len_f == 1000);
    /* shifted y = -1, 1, 2, 3, 4; bounds keep 1..3; mirrored; reversed */
    assert_int_equal(d.n, 3);
    double eu[] = { -3, -2, -1 }, eg[] = { -7, -6, -5 };
    for (int i = 0; i < 3; i++) {
        assert_true(d.u[i] == eu[i]);
        assert_true(d.g[i] == eg[i]);
    }
    profile_data_free(&d);
}

/* The shipped S1002 files against the published definition: the .prw
 * points (after mirror.y) within 1e-5 mm (they agree to 2e-6), the CSV to
 * its 6 printed decimals (5e-7, 1e-6 allowed), so the two agree with each
 * other within 1e-5 mm wherever both are defined. */
static void test_s1002_files(void **state)
{
    profile_read_opts_t o;
    profile_data_t w, c;
    double worst = 0;
    profile_read_defaults(&o);
    assert_int_equal(profile_read(PRW, 0, &o, &w), FL_OK);
    assert_int_equal(w.format, PROFILE_FILE_SIMPACK);
    assert_int_equal(w.n, 399);        /* the commented-out first point is skipped */
    assert_int_equal(w.simpack_type, 1);
    for (size_t i = 0; i < w.n; i++)
        worst = fmax(worst, fabs(w.g[i] - s1002_F(w.u[i])));
    assert_true(worst <= 1e-5);

    assert_int_equal(profile_read(CSV, 0, &o, &c), FL_OK);
    assert_int_equal(c.n, 1301);
    worst = 0;
    for (size_t i = 0; i < c.n; i++)
        worst = fmax(worst, fabs(c.g[i] - s1002_F(c.u[i])));
    assert_true(worst <= 1e-6);

    /* the table made from the .prw: it spans S = -69.61 .. 60, and on the
     * tread (section B, S in [-25, 31], smooth, max|F'''| = 2.2e-3/mm^2)
     * it interpolates the CSV points to 1e-5 mm and the slope to
     * h^2 max|F'''|/4 + 1e-5 = 1e-4 with h = 0.387 mm. */
    profile_t *p = table_or_fail(w.u, w.g, w.n);
    assert_true(fabs(p->umin + 69.612628) < 1e-9 && p->umax == 60);
    for (size_t i = 0; i < c.n; i++) {
        if (c.u[i] < -25 || c.u[i] > 31) continue;
        double d, v = eval_g(p, c.u[i], &d), s = c.u[i], hh = 1e-4;
        double slope = (s1002_F(s + hh) - s1002_F(s - hh)) / (2 * hh);
        assert_true(fabs(v - c.g[i]) <= 1e-5);
        assert_true(fabs(d - slope) <= 1e-4);
    }
    table_free(p);

    /* flip and mm -> inch: u grows toward the flange, so g rises with u
     * toward the flange tip, 28 mm above the rolling circle at S = -55.
     * The tip falls between points; the highest point is 27.999518 mm and
     * Steffen's method does not overshoot it, so the interpolant is below
     * it and within h^2/(8 R) = 0.387^2/96 = 1.6e-3 mm of 28 (R = 12 mm). */
    o.flip = 1;
    o.scale = 1 / 25.4;
    profile_data_free(&w);
    assert_int_equal(profile_read(PRW, 0, &o, &w), FL_OK);
    p = table_or_fail(w.u, w.g, w.n);
    double tip = eval_g(p, 55 / 25.4, NULL) * 25.4;
    assert_true(tip <= 27.999518 + 1e-12 && tip > 28 - 1.6e-3);
    double d;
    eval_g(p, 0, &d);
    assert_true(d > 0 && d < 0.05);    /* tread slope near 1/40 */
    table_free(p);
    profile_data_free(&w);
    profile_data_free(&c);
}

/* Found by tests/fuzz/fuzz_profile_io: a SIMPACK header type too large
 * for an int (undefined behaviour in the conversion) is no type at all,
 * and points 1e-300 apart give a slope of about 1e300/1e-300 = inf,
 * which evaluation reports as non-finite instead of returning it.  Found
 * by fuzz_lua_api: flange.profile.load("/dev/full") read zeros until the
 * memory ran out. */
static void test_fuzz_findings(void **state)
{
    static const char *prw = "header.begin\ntype = 1e300\nheader.end\n"
                             "point.begin\n1 1\n2 2\n3 3\npoint.end\n";
    double u[] = { 0, 1e-300, 2e-300 }, g[] = { 0, 1, 0 }, v, d;
    profile_read_opts_t o;
    profile_data_t pd;
    (void)state;
    profile_read_defaults(&o);
    assert_int_equal(read_text(prw, &o, &pd), FL_OK);
    assert_int_equal(pd.simpack_type, -1);
    assert_int_equal(pd.n, 3);
    profile_data_free(&pd);
    /* endless devices end at their first NUL instead of filling the memory */
    assert_int_equal(profile_read("/dev/zero", PROFILE_FILE_AUTO, &o, &pd), FL_EINVAL);
    assert_non_null(strstr(pd.msg, "not text"));
    assert_null(pd.u);
    assert_int_equal(profile_read("/dev/null", PROFILE_FILE_AUTO, &o, &pd), FL_OK);
    assert_int_equal(pd.n, 0);
    profile_data_free(&pd);
    profile_t *p = table_or_fail(u, g, 3);
    assert_int_equal(profile_table_eval(p, 0.5e-300, &v, &d), FL_ENONFINITE);
    assert_int_equal(profile_eval(p, 0.5e-300, &v, &d), FL_ENONFINITE);
    table_free(p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reproduces_points),
        cmocka_unit_test(test_smooth_slope),
        cmocka_unit_test(test_no_overshoot_continuous_slope),
        cmocka_unit_test(test_decreasing_input),
        cmocka_unit_test(test_bad_points),
        cmocka_unit_test(test_off_profile),
        cmocka_unit_test(test_read_columns),
        cmocka_unit_test(test_read_errors),
        cmocka_unit_test(test_read_simpack_flags),
        cmocka_unit_test(test_s1002_files),
        cmocka_unit_test(test_fuzz_findings),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
