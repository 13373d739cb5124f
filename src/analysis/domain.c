/* the domain of stability: which initial offsets lead to bounded motion. The memo's boundary
 * search (its execution mode 2), complete maps over a grid, and boundaries bisected along rays.
 * Points run in parallel (OpenMP; MPI ranks take shares); each point's run depends only on its
 * own values, so results are the same for any number of threads or ranks. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "physics/model.h"

#ifdef _OPENMP
#include <omp.h>
#endif

/* ---- the cache: results by their exact values, open addressing ----------------------------- */

struct br_domain_cache {
    int naxes;
    size_t size, used; /* slots (a power of two) and filled ones */
    struct br_domain_point *slot;
    unsigned char *full;
};

static uint64_t hash(const double *v, int n)
{
    uint64_t h = 1469598103934665603ULL;
    for (int i = 0; i < n; i++) {
        uint64_t u;
        memcpy(&u, &v[i], sizeof u);
        h = (h ^ u) * 1099511628211ULL;
        h ^= h >> 29;
    }
    return h;
}

struct br_domain_cache *br_domain_cache_create(int naxes)
{
    struct br_domain_cache *c = calloc(1, sizeof *c);
    if (!c) return NULL;
    c->naxes = naxes;
    c->size = 1024;
    c->slot = calloc(c->size, sizeof *c->slot);
    c->full = calloc(c->size, 1);
    if (!c->slot || !c->full) {
        br_domain_cache_free(c);
        return NULL;
    }
    return c;
}

void br_domain_cache_free(struct br_domain_cache *c)
{
    if (!c) return;
    free(c->slot);
    free(c->full);
    free(c);
}

static size_t find_slot(const struct br_domain_cache *c, const double *v)
{
    size_t i = hash(v, c->naxes) & (c->size - 1);
    while (c->full[i] && memcmp(c->slot[i].value, v, sizeof(double) * (size_t)c->naxes) != 0)
        i = (i + 1) & (c->size - 1);
    return i;
}

static int cache_get(const struct br_domain_cache *c, struct br_domain_point *pt)
{
    if (!c) return 0;
    size_t i = find_slot(c, pt->value);
    if (!c->full[i]) return 0;
    *pt = c->slot[i];
    return 1;
}

int br_domain_cache_put(struct br_domain_cache *c, const struct br_domain_point *pt)
{
    if (2 * (c->used + 1) > c->size) { /* grow to keep probes short */
        struct br_domain_cache big = *c;
        big.size = 2 * c->size;
        big.used = 0;
        big.slot = calloc(big.size, sizeof *big.slot);
        big.full = calloc(big.size, 1);
        if (!big.slot || !big.full) {
            free(big.slot);
            free(big.full);
            return -1;
        }
        for (size_t i = 0; i < c->size; i++)
            if (c->full[i]) {
                size_t j = find_slot(&big, c->slot[i].value);
                big.slot[j] = c->slot[i];
                big.full[j] = 1;
                big.used++;
            }
        free(c->slot);
        free(c->full);
        *c = big;
    }
    size_t i = find_slot(c, pt->value);
    if (!c->full[i]) c->used++;
    c->slot[i] = *pt;
    c->full[i] = 1;
    return 0;
}

/* ---- one point ------------------------------------------------------------------------------ */

static const char *const allowed[] = {"x0", "y0", "z0", "vx0", "vy0", "vz0", "roll0",
                                      "pitch0", "yaw0", "wx0", "wy0", "spin", NULL};

static int is_initial_state(const char *name)
{
    for (int i = 0; allowed[i]; i++)
        if (!strcmp(name, allowed[i])) return 1;
    return 0;
}

/* the run itself, no cache */
static enum br_status run_point(const struct br_model *m, const char *const *names, int naxes,
                                struct br_domain_point *pt, const volatile sig_atomic_t *cancel,
                                struct br_error *err)
{
    struct br_params p = m->p;
    for (int a = 0; a < naxes; a++) {
        enum br_status s = br_params_set_value(&p, names[a], pt->value[a], err);
        if (s) return s;
    }
    struct br_state s;
    br_state_from_initial(m, &p.initial, &s);
    struct br_sim_observer obs = {NULL, NULL, NULL, cancel};
    struct br_sim_report r;
    enum br_status st = br_simulate(m, &s, &obs, &r, err);
    if (st) return st;
    pt->status = r.status;
    pt->t_end = r.t_end;
    return BR_OK;
}

/* a point through the cache: shared by threads, so lookups and insertions are serialised */
static enum br_status point(const struct br_model *m, const char *const *names, int naxes,
                            struct br_domain_point *pt, struct br_domain_cache *cache,
                            const struct br_domain_hooks *hooks, int *fresh, struct br_error *err)
{
    int hit;
#pragma omp critical(br_domain_cache)
    hit = cache_get(cache, pt);
    *fresh = !hit;
    if (hit) return BR_OK;
    enum br_status s = run_point(m, names, naxes, pt, hooks ? hooks->cancel : NULL, err);
    if (s) return s;
    if (pt->status == BR_INTERRUPTED) return BR_INTERRUPTED;
#pragma omp critical(br_domain_cache)
    {
        if (cache) br_domain_cache_put(cache, pt);
        if (hooks && hooks->finished) hooks->finished(hooks->ctx, pt);
    }
    return BR_OK;
}

enum br_status br_domain_run(const struct br_model *m, const char *const *names, int naxes,
                             struct br_domain_point *pt, struct br_domain_cache *cache,
                             struct br_error *err)
{
    int fresh;
    return point(m, names, naxes, pt, cache, NULL, &fresh, err);
}

static int bounded(const struct br_domain_point *pt) { return pt->status == BR_OK; }

/* ---- the memo's boundary search ------------------------------------------------------------ */

static const char *const xy[2] = {"x0", "y0"};

/* evaluate candidates x_j = x + j * step for j = 1..count at height y (in parallel), and
 * return the first j whose boundedness differs from `from`, or 0 if none does */
static enum br_status first_change(const struct br_model *m, struct br_domain_cache *cache,
                                   const struct br_domain_hooks *hooks, double x, double step,
                                   double y, int count, int from, int *j_out, double *x_out,
                                   struct br_error *err)
{
    struct br_domain_point pts[64];
    enum br_status status = BR_OK;
    int n = count > 64 ? 64 : count;
#pragma omp parallel for schedule(dynamic, 1)
    for (int j = 0; j < n; j++) {
        double xj = x + (j + 1) * step;
        pts[j] = (struct br_domain_point){{xj < 0 ? 0.0 : xj, y, 0}, BR_OK, 0};
        int fresh;
        struct br_error e;
        enum br_status s = point(m, xy, 2, &pts[j], cache, hooks, &fresh, &e);
        if (s) {
#pragma omp critical(br_domain_error)
            if (!status) {
                status = s;
                if (err) *err = e;
            }
        }
    }
    *j_out = 0;
    if (status) return status;
    for (int j = 0; j < n; j++)
        if (bounded(&pts[j]) != from) {
            *j_out = j + 1;
            *x_out = pts[j].value[0];
            return BR_OK;
        }
    *x_out = pts[n - 1].value[0];
    return BR_OK;
}

static int batch(void)
{
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

/* the last bounded x of a row at height y, searching from xs (NAN: none down to x = 0) */
static enum br_status row(const struct br_model *m, struct br_domain_cache *cache,
                          const struct br_domain_hooks *hooks, double xs, double dx, double y,
                          double *xstar, struct br_error *err)
{
    const double xmax = m->p.bound_radius;
    struct br_domain_point start = {{xs, y, 0}, BR_OK, 0};
    int fresh;
    enum br_status s = point(m, xy, 2, &start, cache, hooks, &fresh, err);
    if (s) return s;
    int from = bounded(&start);
    double x = xs;
    for (;;) {
        /* outwards from a bounded start, inwards from an unbounded one */
        double step = from ? dx : -dx;
        int room = from ? (int)floor((xmax - x) / dx + 1e-9) : (int)ceil(x / dx - 1e-9);
        if (room <= 0) { /* at the bound (all bounded) or at the axis (none bounded) */
            *xstar = from ? x : NAN;
            return BR_OK;
        }
        int j;
        double xc;
        s = first_change(m, cache, hooks, x, step, y, room < batch() ? room : batch(), from, &j,
                         &xc, err);
        if (s) return s;
        if (j) {
            *xstar = from ? xc - dx : xc;
            if (from && *xstar < xs) *xstar = xs; /* (first candidate already unbounded) */
            return BR_OK;
        }
        x = xc;
        if (x <= 0.0 && !from) {
            *xstar = NAN;
            return BR_OK;
        }
    }
}

enum br_status br_boundary_search(const struct br_model *m, struct br_domain_cache *cache,
                                  const struct br_domain_hooks *hooks, double *bx, double *by,
                                  int max, int *n, struct br_error *err)
{
    const struct br_params *p = &m->p;
    const double dx = p->boundary_increment[0], dy = p->boundary_increment[1];
    *n = 0;
    if (!(dx > 0) || !(dy > 0))
        return br_fail(err, BR_ERR_INPUT, "Inputs for stability analysis: Increment",
                       "the boundary search needs positive increments, got %g and %g m", dx,
                       dy);
    double xs = p->boundary_start[0], y = p->boundary_start[1];
    for (int k = 0; *n < max; k++) {
        if (hooks && hooks->cancel && *hooks->cancel) return BR_INTERRUPTED;
        double xstar;
        enum br_status s = row(m, cache, hooks, xs, dx, y, &xstar, err);
        if (s) return s;
        if (isnan(xstar)) { /* the domain ended between this row and the last */
            if (k > 0) {
                bx[*n] = 0.0;
                by[*n] = y - dy;
                (*n)++;
            }
            return BR_OK;
        }
        bx[*n] = xstar;
        by[*n] = y;
        (*n)++;
        if (xstar <= 0.0 || y > p->bound_radius) return BR_OK;
        xs = xstar;
        y = p->boundary_start[1] + (k + 1) * dy;
    }
    return BR_OK;
}

/* ---- complete maps ------------------------------------------------------------------------- */

enum br_status br_domain_check_axes(const struct br_sweep_axis *axes, int naxes,
                                    struct br_error *err)
{
    if (naxes < 1 || naxes > 3)
        return br_fail(err, BR_ERR_INPUT, "axis", "a map has one to three axes");
    for (int a = 0; a < naxes; a++) {
        if (!is_initial_state(axes[a].name))
            return br_fail(err, BR_ERR_INPUT, axes[a].name,
                           "'%s' is not an initial-state parameter (x0, y0, z0, vx0, vy0, vz0, "
                           "roll0, pitch0, yaw0, wx0, wy0, spin)",
                           axes[a].name);
        if (!(axes[a].step > 0) || !(axes[a].to >= axes[a].from))
            return br_fail(err, BR_ERR_INPUT, axes[a].name,
                           "%s: need from <= to and a positive step", axes[a].name);
    }
    return BR_OK;
}

enum br_status br_domain_map(const struct br_model *m, const struct br_sweep_axis *axes,
                             int naxes, struct br_domain_point *out, struct br_domain_cache *cache,
                             const struct br_domain_hooks *hooks, struct br_error *err)
{
    enum br_status s = br_domain_check_axes(axes, naxes, err);
    if (s) return s;
    const char *names[3];
    int count[3] = {1, 1, 1}, total = 1;
    for (int a = 0; a < naxes; a++) {
        names[a] = axes[a].name;
        count[a] = br_sweep_axis_count(&axes[a]);
        total *= count[a];
    }
    const int rank = hooks ? hooks->rank : 0, ranks = hooks && hooks->ranks > 0 ? hooks->ranks : 1;
    int mine = 0;
    for (int k = 0; k < total; k++) mine += k % ranks == rank;
    enum br_status status = BR_OK;
    int done = 0;
#pragma omp parallel for schedule(dynamic, 4)
    for (int k = 0; k < total; k++) {
        struct br_domain_point *pt = &out[k];
        int i = k, idx[3];
        for (int a = 0; a < 3; a++) {
            idx[a] = i % count[a];
            i /= count[a];
        }
        memset(pt, 0, sizeof *pt);
        for (int a = 0; a < naxes; a++) pt->value[a] = axes[a].from + idx[a] * axes[a].step;
        pt->status = BR_INTERRUPTED;
        if (k % ranks != rank) continue; /* another rank's */
        int stop;
#pragma omp atomic read
        stop = status;
        if (stop || (hooks && hooks->cancel && *hooks->cancel)) continue;
        int fresh;
        struct br_error e;
        enum br_status st = point(m, names, naxes, pt, cache, hooks, &fresh, &e);
        if (st) {
#pragma omp critical(br_domain_error)
            if (!status) {
                status = st;
                if (err) *err = e;
            }
            continue;
        }
#pragma omp critical(br_domain_progress)
        {
            done++;
            if (hooks && hooks->progress) hooks->progress(hooks->ctx, done, mine);
        }
    }
    if (!status && hooks && hooks->cancel && *hooks->cancel) status = BR_INTERRUPTED;
    return status;
}

/* ---- boundaries along rays ----------------------------------------------------------------- */

static enum br_status ray(const struct br_model *m, double angle, double rmax, double dr,
                          double tol, double *r, struct br_domain_cache *cache,
                          const struct br_domain_hooks *hooks, struct br_error *err)
{
    const double c = cos(angle), sn = sin(angle);
    double inside = 0.0, outside = NAN;
    int fresh;
    for (int j = 1; j * dr <= rmax + 1e-12; j++) {
        struct br_domain_point pt = {{j * dr * c, j * dr * sn, 0}, BR_OK, 0};
        enum br_status s = point(m, xy, 2, &pt, cache, hooks, &fresh, err);
        if (s) return s;
        if (!bounded(&pt)) {
            outside = j * dr;
            break;
        }
        inside = j * dr;
    }
    if (isnan(outside)) {
        *r = NAN; /* bounded out to rmax */
        return BR_OK;
    }
    while (outside - inside > tol) {
        double mid = 0.5 * (inside + outside);
        struct br_domain_point pt = {{mid * c, mid * sn, 0}, BR_OK, 0};
        enum br_status s = point(m, xy, 2, &pt, cache, hooks, &fresh, err);
        if (s) return s;
        if (bounded(&pt)) inside = mid;
        else outside = mid;
    }
    *r = inside;
    return BR_OK;
}

enum br_status br_domain_rays(const struct br_model *m, int nrays, double rmax, double dr,
                              double tol, double *r, struct br_domain_cache *cache,
                              const struct br_domain_hooks *hooks, struct br_error *err)
{
    if (nrays < 1 || !(dr > 0) || !(tol > 0) || !(rmax > 0))
        return br_fail(err, BR_ERR_INPUT, "rays", "rays need a count, a step and a tolerance");
    const int rank = hooks ? hooks->rank : 0, ranks = hooks && hooks->ranks > 0 ? hooks->ranks : 1;
    enum br_status status = BR_OK;
    int done = 0, mine = 0;
    for (int k = 0; k < nrays; k++) mine += k % ranks == rank;
#pragma omp parallel for schedule(dynamic, 1)
    for (int k = 0; k < nrays; k++) {
        r[k] = NAN;
        if (k % ranks != rank) continue;
        int stop;
#pragma omp atomic read
        stop = status;
        if (stop || (hooks && hooks->cancel && *hooks->cancel)) continue;
        struct br_error e;
        enum br_status s = ray(m, 2 * M_PI * k / nrays, rmax, dr, tol, &r[k], cache, hooks, &e);
        if (s) {
#pragma omp critical(br_domain_error)
            if (!status) {
                status = s;
                if (err) *err = e;
            }
        }
#pragma omp critical(br_domain_progress)
        {
            done++;
            if (hooks && hooks->progress) hooks->progress(hooks->ctx, done, mine);
        }
    }
    if (!status && hooks && hooks->cancel && *hooks->cancel) status = BR_INTERRUPTED;
    return status;
}
