/* The S1002 wheel profile (EN 13715) from its published piecewise analytic
 * definition (sections A to H: a line, two polynomials, arcs and a line on
 * the flange), F(S) in mm with S in mm from the nominal rolling circle,
 * S < 0 toward the flange, valid for -70 <= S <= 60.  Used by the tests as
 * the reference the shipped data files are checked against. */
#ifndef FLANGE_TEST_S1002_H
#define FLANGE_TEST_S1002_H
#include <math.h>
static inline double s1002_F(double s)
{
    static const double B[9] = { 0.0, -3.358537058e-02, 1.565681624e-03, -2.810427944e-05,
        5.844240864e-08, -1.562379023e-08, 5.309217349e-15, -5.957839843e-12, 2.646656573e-13 };
    static const double C[8] = { -4.320221063e+03, -1.038384026e+03, -1.065501873e+02, -6.051367875,
        -2.054332446e-01, -4.169739389e-03, -4.687195829e-05, -2.252755540e-07 };
    double f = 0;
    int k;
    if (s >= 32.15796) return 1.364323640 - 0.066666667 * s;
    if (s >= -26.0) { for (k = 8; k >= 0; k--) f = f * s + B[k]; return f; }
    if (s >= -35.0) { for (k = 7; k >= 0; k--) f = f * s + C[k]; return f; }
    if (s >= -38.426669071) return 16.446 - sqrt(13.0 * 13.0 - (s + 26.210665) * (s + 26.210665));
    if (s >= -39.764473993) return -93.576667419 - 2.747477419 * s;
    if (s >= -49.662510381) return 8.834924130 + sqrt(400.0 - (s + 58.558326413) * (s + 58.558326413));
    if (s >= -62.764705882) return 16.0 + sqrt(144.0 - (s + 55.0) * (s + 55.0));
    return 9.519259302 + sqrt(fmax(0, 20.5 * 20.5 - (s + 49.5) * (s + 49.5)));
}

#endif
