/* Contact mechanics for the creep coefficient: the Hertz contact ellipse of
 * a wheel on a rail and Kalker's linear creepage coefficients (Kalker 1990,
 * "Three-Dimensional Elastic Bodies in Rolling Contact", table E.3).
 *
 * Directions: x is the rolling direction, y lateral.  a is the semi-axis
 * of the contact ellipse along x, b along y.  Wheel and rail are of the
 * same material (E, nu); G = E/(2(1 + nu)).  Kalker's linear forces:
 *   Fx = -f11 vx,  Fy = -f22 vy - f23 spin,
 *   f11 = G a b C11,  f22 = G a b C22,  f23 = G (a b)^1.5 C23. */
#ifndef FLANGE_KALKER_H
#define FLANGE_KALKER_H

typedef struct hertz {
    double A, B;       /* relative curvatures along x and y: gap = A x^2 + B y^2 */
    double a, b;       /* semi-axes along x and y */
    double m, n;       /* Hertz's coefficients: major = m*c0, minor = n*c0,
                          c0 = (3 N (1 - nu^2) / (2 E (A + B)))^(1/3) */
    double e;          /* eccentricity sqrt(1 - (minor/major)^2) */
    double K, E;       /* complete elliptic integrals K(e), E(e) */
    double p0;         /* peak pressure 3N / (2 pi a b) */
} hertz_t;

/* Relative curvatures of a wheel of rolling radius r on a straight rail,
 * lateral radii r_profile (wheel; > 0 convex, < 0 concave as at a flange
 * root, +-HUGE_VAL for a straight, conical tread) and r_rail (rail
 * head, > 0).  A = 1/(2r), B = (1/r_profile + 1/r_rail)/2.  FL_EINVAL if
 * r <= 0, r_rail <= 0 or B <= 0 (conformal: the wheel wraps the rail). */
int hertz_curvatures(double r, double r_profile, double r_rail, double *A, double *B);

/* The ellipse for normal force N > 0 with curvatures A, B > 0, Young's
 * modulus E > 0 and Poisson's ratio nu (0 <= nu < 1 here; Kalker's table
 * needs nu <= 0.5).  The ratio of the axes solves
 *   B_max/A_min = ((1/k^2) E(e) - K(e)) / (K(e) - E(e)),  k = minor/major,
 * by Brent's method, with K and E in Carlson's forms (accurate for k near
 * 0 and 1).  FL_EINVAL for bad arguments or a curvature ratio above
 * HERTZ_MAX_RATIO (a line contact: Hertz's point theory no longer fits). */
#define HERTZ_MAX_RATIO 1e7
int hertz_ellipse(double N, double A, double B, double E, double nu, hertz_t *h);

/* Kalker's C11, C22, C23 for axis ratio a/b > 0 and 0 <= nu <= 0.5.
 * Inside the table (0.1 <= a/b <= 10) Steffen interpolation of ln C in
 * ln(a/b) through the 19 tabulated ratios and quadratic interpolation of
 * 1/C in nu through nu = 0, 0.25, 0.5: tabulated values are reproduced
 * at the nodes.  Outside, Kalker's asymptotic forms for g = min(a/b, b/a)
 * -> 0, multiplied by 1 + (T/S - 1)*g/0.1 where T/S is the ratio of the
 * table's end value to the asymptote at g = 0.1, so that the coefficient
 * is continuous at the table's end and tends to the asymptote.
 * FL_EINVAL for a/b not positive and finite or nu outside [0, 0.5]. */
typedef struct kalker_coef {
    double C11, C22, C23;
} kalker_coef_t;
int kalker_coefficients(double a_over_b, double nu, kalker_coef_t *c);

/* The asymptotic forms themselves (for the tests and documentation):
 * a/b -> 0 (a < b, g = a/b):
 *   C11 = pi^2/(4(1 - nu)),  C22 = pi^2/4,
 *   C23 = pi sqrt(g)/(3(1 - nu)) (1 + nu (ln(16/g) - 5));
 * b/a -> 0 (a > b, g = b/a, L = ln(16/g^2)):
 *   C11 = 2 pi/(g (L - 2 nu)) (1 + (3 - ln 4)/(L - 2 nu)),
 *   C22 = 2 pi/(g D) (1 + (1 - nu)(3 - ln 4)/D),  D = (1 - nu) L + 2 nu,
 *   C23 = 2 pi/(3 g^1.5 ((1 - nu) L - 2 + 4 nu)). */
void kalker_asymptotic(double a_over_b, double nu, kalker_coef_t *c);

/* The compiled-in table (generated from data/kalker-coefficients.csv):
 * branch 0 is a <= b (g = a/b), 1 is a > b (g = b/a); row 0..9 is
 * g = 0.1..1.0; coef 0..2 is C11, C22, C23; inu 0..2 is nu = 0, .25, .5. */
double kalker_table(int branch, int row, int coef, int inu);

/* Hertz ellipse plus Kalker's coefficients for one wheel. */
typedef struct kalker_contact {
    hertz_t hz;
    double G;                 /* shear modulus */
    kalker_coef_t C;
    double f11, f22, f23;     /* G a b C11, G a b C22, G (a b)^1.5 C23 */
} kalker_contact_t;

int kalker_contact(double N, double r, double r_profile, double r_rail,
                   double E, double nu, kalker_contact_t *k);

#endif
