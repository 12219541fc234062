#include "model/status.h"

const char *fl_strerror(int status)
{
    static const char *const msg[FL_NSTATUS] = {
        [FL_OK] = "no error",
        [FL_EINVAL] = "invalid argument",
        [FL_ENOMEM] = "out of memory",
        [FL_EOFFPROFILE] = "the contact ran off the profile",
        [FL_ECALLBACK] = "a user callback failed",
        [FL_ENONFINITE] = "a non-finite value appeared",
        [FL_ENOCONV] = "the creepage solve did not converge",
        [FL_ELIFT] = "a wheel lifted off its rail",
        [FL_EYAW] = "the yaw angle exceeded the small-angle limit",
        [FL_ESTEP] = "the step size collapsed",
        [FL_EINTR] = "interrupted",
        [FL_EIO] = "input/output error",
        [FL_ENOSTEADY] = "no steady state found",
    };
    if (status < 0 || status >= FL_NSTATUS || !msg[status])
        return "unknown error";
    return msg[status];
}
