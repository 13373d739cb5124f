/* numeric table files: the beam and optics tables (docs/beams.md, table files) */
#ifndef BR_TABLE_H
#define BR_TABLE_H

#include "beamrider.h"

/* rows of `columns` numbers; the first column strictly increasing, the others >= 0 unless the
 * reader allows negative values */
struct br_table {
    int rows, columns;
    double *v; /* row-major */
};

/* Read a plain-text table: '#' starts a comment, blank lines are skipped, each other line holds
 * exactly `columns` numbers. Errors name the file, the line and `field` (the parameter). */
enum br_status br_table_read(const char *path, const char *field, int columns,
                             int allow_negative, struct br_table *t, struct br_error *err);
void br_table_free(struct br_table *t);

#endif
