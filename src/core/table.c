/* reading numeric table files */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "table.h"

enum { MAX_ROWS = 100000 };

static enum br_status fail_at(struct br_error *err, const char *path, int line, const char *field,
                              const char *what)
{
    br_fail(err, BR_ERR_INPUT, field, "%s", what);
    if (err) {
        snprintf(err->file, sizeof err->file, "%s", path);
        err->line = line;
    }
    return BR_ERR_INPUT;
}

enum br_status br_table_read(const char *path, const char *field, int columns,
                             int allow_negative, struct br_table *t, struct br_error *err)
{
    memset(t, 0, sizeof *t);
    t->columns = columns;
    if (!path[0])
        return br_fail(err, BR_ERR_INPUT, field, "%s: no table file given", field);
    FILE *fp = fopen(path, "r");
    if (!fp) {
        char what[300];
        snprintf(what, sizeof what, "cannot open the table: %s", strerror(errno));
        return fail_at(err, path, 0, field, what);
    }
    char line[4096], what[400];
    int lineno = 0, cap = 0;
    enum br_status s = BR_OK;
    while (!s && fgets(line, sizeof line, fp)) {
        lineno++;
        size_t len = strlen(line);
        if (len == sizeof line - 1 && line[len - 1] != '\n') {
            s = fail_at(err, path, lineno, field, "line too long");
            break;
        }
        char *hash = strchr(line, '#');
        if (hash) *hash = '\0';
        double v[8];
        int n = 0;
        char *p = line, *end;
        for (;;) {
            while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n' || *p == ',') p++;
            if (!*p) break;
            double x = strtod(p, &end);
            if (end == p || !isfinite(x)) {
                /* the word alone, without the line's end */
                int len = (int)strcspn(p, " \t\r\n,");
                snprintf(what, sizeof what, "'%.*s' is not a finite number", len < 40 ? len : 40, p);
                s = fail_at(err, path, lineno, field, what);
                break;
            }
            if (n == columns) {
                snprintf(what, sizeof what, "expected %d columns, found more", columns);
                s = fail_at(err, path, lineno, field, what);
                break;
            }
            v[n++] = x;
            p = end;
        }
        if (s || n == 0) continue;
        if (n != columns) {
            snprintf(what, sizeof what, "expected %d columns, found %d", columns, n);
            s = fail_at(err, path, lineno, field, what);
            break;
        }
        for (int c = 1; c < columns; c++)
            if (v[c] < 0 && !allow_negative) {
                snprintf(what, sizeof what, "column %d: a negative value %g", c + 1, v[c]);
                s = fail_at(err, path, lineno, field, what);
            }
        if (!s && t->rows > 0 && !(v[0] > t->v[(t->rows - 1) * columns])) {
            snprintf(what, sizeof what, "the first column must increase strictly: %g after %g",
                     v[0], t->v[(t->rows - 1) * columns]);
            s = fail_at(err, path, lineno, field, what);
        }
        if (s) break;
        if (t->rows == MAX_ROWS) {
            s = fail_at(err, path, lineno, field, "more than 100000 rows");
            break;
        }
        if (t->rows == cap) {
            cap = cap ? 2 * cap : 64;
            double *grown = realloc(t->v, (size_t)cap * columns * sizeof *grown);
            if (!grown) {
                s = br_fail(err, BR_ERR_NOMEM, field, "no memory for the table");
                break;
            }
            t->v = grown;
        }
        memcpy(t->v + (size_t)t->rows * columns, v, columns * sizeof *v);
        t->rows++;
    }
    if (!s && ferror(fp)) s = fail_at(err, path, lineno, field, "read error");
    fclose(fp);
    if (!s && t->rows < 2)
        s = fail_at(err, path, lineno, field, "a table needs at least two rows");
    if (s) br_table_free(t);
    return s;
}

void br_table_free(struct br_table *t)
{
    free(t->v);
    t->v = NULL;
    t->rows = 0;
}
