/* Table profiles: measured points (u, g) interpolated by Steffen's method
 * (a piecewise cubic with a continuous slope that never overshoots the
 * data, so a steep flange does not ring onto the tread).  The constructor
 * profile_table() is declared in profile.h; these are the checks behind
 * it, so that a binding can say exactly what is wrong with the points. */
#ifndef FLANGE_PROFILE_TABLE_H
#define FLANGE_PROFILE_TABLE_H

#include <stddef.h>

#define PROFILE_TABLE_MIN 3   /* fewest points Steffen's method accepts */

enum ptable_check {
    PTABLE_OK = 0,
    PTABLE_TOO_FEW,       /* fewer than PROFILE_TABLE_MIN points */
    PTABLE_NONFINITE,     /* a u or g that is NaN or infinite */
    PTABLE_DUPLICATE,     /* u[i] == u[i-1] */
    PTABLE_NONMONOTONE    /* u turns back: neither increasing nor decreasing */
};

/* Check points for a table.  u must be strictly monotone, either
 * increasing (*dir = +1) or decreasing (*dir = -1: profile_table reverses
 * the points; files often run toward the flange with decreasing
 * coordinate).  On failure returns the code and sets *where to the
 * 0-based index of the first offending point (the later of a pair).
 * dir and where may be NULL. */
int profile_table_check(const double *u, const double *g, size_t n,
                        int *dir, size_t *where);

/* Short English text of a check code ("u is not monotone", ...). */
const char *profile_table_check_str(int code);

#endif
