/* One wheelset on a knife-edge rail: contact geometry (MODEL.md sec. 2) and
 * the creepage equilibrium of sec. 4. */
#ifndef FLANGE_WHEELSET_H
#define FLANGE_WHEELSET_H

#include "model/profile.h"
#include "model/creep.h"

typedef struct wheelset {
    double r;                 /* nominal rolling radius */
    double l;                 /* half the distance between contact points */
    double W;                 /* vertical load per wheel */
    double delta0;            /* neutral (reference) point on the profile */
    const profile_t *profile; /* not owned */
    const creep_t *creep;     /* not owned */
} wheelset_t;

typedef struct ws_geom {
    double r1, r2;    /* rolling radii, wheel 1 on the +y side */
    double t1, t2;    /* tangents of the contact angles */
    double N1, N2;    /* normal forces, N cos(phi) = W */
    double Fg, Mg;    /* gravitational force and yaw couple */
} ws_geom_t;

/* Creepage solution of one wheelset. */
typedef struct ws_creep {
    double vy;             /* lateral creepage, y' - psi */
    double c;              /* l*psi' - l*kappa */
    double vx1, vx2;       /* longitudinal creepages */
    double Fx1, Fy1;       /* creep-force components of wheel 1 (on the rail) */
    double Fx2, Fy2;
    double F1, F2;         /* resultant magnitudes */
    double h1, h2;         /* saturation factors S/w */
    int iters;             /* Newton iterations used */
} ws_creep_t;

/* Geometry at lateral displacement y and yaw psi.  Returns FL_OK, or the
 * profile's status (FL_EOFFPROFILE, FL_ECALLBACK), FL_ENONFINITE. */
int wheelset_geometry(const wheelset_t *ws, double y, double psi, ws_geom_t *g);

/* Solve for (vy, c) such that the creep forces balance
 *   Fy1 + Fy2 = Qy,   Fx1 + Fx2 = Qpsi
 * (Qy = -(Fg + kL d), Qpsi = (Mg - kR e)/l).  guess, if not NULL, warm-
 * starts Newton; otherwise the linear solution does.  Returns FL_OK or
 * FL_ENOCONV / FL_ECALLBACK / FL_ENONFINITE.  No allocation. */
int wheelset_solve_creep(const wheelset_t *ws, const ws_geom_t *g,
                         double Qy, double Qpsi,
                         const ws_creep_t *guess, ws_creep_t *out);

#endif
