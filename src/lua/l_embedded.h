/* The Lua modules under lua/, compiled into the executable by bin2c. */
#ifndef FLANGE_L_EMBEDDED_H
#define FLANGE_L_EMBEDDED_H
#include <stddef.h>
struct l_embedded {
    const char *name;    /* module name, e.g. "flange.help" */
    const char *chunkname;
    const char *data;
    size_t len;
};
extern const struct l_embedded l_embedded[];
#endif
