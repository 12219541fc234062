/* PLACEHOLDER for the measured-profile issue: table profiles. */
#include "model/profile.h"
#include "model/status.h"

profile_t *profile_table(const double *u, const double *g, size_t n, int *status)
{
    (void)u; (void)g; (void)n;
    if (status) *status = FL_EINVAL;
    return NULL;
}

int profile_table_eval(const profile_t *p, double u, double *g, double *dg)
{
    (void)p; (void)u; (void)g; (void)dg;
    return FL_EINVAL;
}

void profile_table_release(profile_t *p) { (void)p; }
