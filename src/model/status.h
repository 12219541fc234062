/* Status codes shared by the model core.  The core never prints or exits:
 * every fallible function returns one of these, and the caller (the Lua
 * bindings) turns it into a message. */
#ifndef FLANGE_STATUS_H
#define FLANGE_STATUS_H

enum fl_status {
    FL_OK = 0,
    FL_EINVAL,        /* bad argument to a core function */
    FL_ENOMEM,        /* allocation failed */
    FL_EOFFPROFILE,   /* contact ran off the range of a profile */
    FL_ECALLBACK,     /* a user callback (Lua profile, law, force) failed */
    FL_ENONFINITE,    /* a non-finite value appeared in the state or rates */
    FL_ENOCONV,       /* the creepage solve did not converge */
    FL_ELIFT,         /* a wheel lifted (non-positive normal force) */
    FL_EYAW,          /* |psi| beyond the small-angle limit */
    FL_ESTEP,         /* the integrator's step size collapsed / tolerance not met */
    FL_EINTR,         /* interrupted by the user (Ctrl-C) */
    FL_EIO,           /* an I/O error */
    FL_ENOSTEADY,     /* no steady state found */
    FL_NSTATUS
};

/* A short English description of a status code, never NULL. */
const char *fl_strerror(int status);

#endif
