/* the radiation force on the reflector in named stages (project docs, radiation force; multiple
 * reflections; shadowing):
 *
 *   illuminate  which of the surface the light reaches: the kernel's own test (an element
 *               faces the light and lies within the beam) and, where the surface can shadow
 *               itself, a mask of the shadowed elements (a kind with ray queries: a mesh, the
 *               groove) or the shadowed region (a surface of revolution: integrated on its own,
 *               striking.c, its nodes carrying their areas turned negative)
 *   primary     the beam kind's kernel over the lit surface (the film's law as its
 *               coefficients), or for any other optics kind each lit element's response, or
 *               with relativity each element's response in its rest frame (relativity.c)
 *   secondary   the specular rays that strike the reflector again, traced up to `bounces` hits
 *
 * and the power book, where each watt goes, a call of its own. At each hit of a traced ray of
 * power P along r, the surface with normal n (turned to face it) takes the optics kind's
 * response dF = (P / c) force(r, n) at the hit point, and the ray goes on with its reflected
 * share along r - 2 (r.n) n. Diffusely reflected and transmitted light is not traced. The back
 * of the surface has the front's optics. With relativity a ray leaves an element in that
 * element's rest frame and is carried into the next one's by their relative velocity (the
 * elements of a rigid sail differ by omega x (q - p), first order as the rest of the model),
 * where its power is D^2 times, its wavelength 1/D times, and the force is brought back to the
 * lab from there. */
#include <math.h>
#include <string.h>

#include "model.h"
#include "radiation/forces.h"
#include "radiation/raycast.h"
#include "radiation/relativity.h"
#include "radiation/striking.h"

enum { BLOCK = 256, ARRAYS = 10 };

/* ---- illuminate ---------------------------------------------------------------------------- */

/* what the light reaches, for one evaluation */
struct illumination {
    int facets;  /* a kind with ray queries: a mask of shadowed elements, block by block */
    int shadows; /* a surface of revolution that may shadow itself in this light */
};

static struct illumination illuminate(const struct br_model *m, const struct br_beam_view *v)
{
    struct illumination il = {m->shape.type->hit != NULL, 0};
    il.shadows = !il.facets && br_shadows_possible(m, v);
    return il;
}

/* the mask of elements base .. base + len - 1 of a kind with ray queries: 1 where another
 * facet blocks a lit element's light */
static void illuminate_block(const struct br_model *m, const struct br_beam_view *v, int base,
                             int len, unsigned char *shadow)
{
    const struct br_elements *el = &m->el;
    /* the light's direction first: within the facet's clear cone nothing can block it */
    const double *clear = m->shape.clear;
    if (clear && v->beam->type->family == BR_BEAM_COLLIMATED) {
        const double uz = v->axis.z;
        for (int j = 0; j < len; j++) shadow[j] = uz <= clear[base + j];
    } else if (clear && v->beam->type->family == BR_BEAM_POINT) {
        const double dx = v->d.x, dy = v->d.y, dz = v->d.z;
#pragma omp simd
        for (int j = 0; j < len; j++) {
            const int i = base + j;
            double sx = el->px[i] + dx, sy = el->py[i] + dy, sz = el->pz[i] + dz;
            shadow[j] = sz <= clear[i] * sqrt(sx * sx + sy * sy + sz * sz);
        }
    } else {
        memset(shadow, 1, (size_t)len); /* (a propagating beam's light: each element's below) */
    }
    for (int j = 0; j < len; j++) {
        if (!shadow[j]) continue; /* (1 here: may be shadowed) */
        const int i = base + j;
        vec3 p = v3(el->px[i], el->py[i], el->pz[i]), u;
        double I = br_beam_incident(v, p, &u);
        double c = u.x * el->nx[i] + u.y * el->ny[i] + u.z * el->nz[i];
        shadow[j] = I > 0.0 && c > 0.0 && br_element_shadowed(m, v, i, u);
    }
}

/* ---- primary ------------------------------------------------------------------------------- */

/* the light an element at p (normal n) takes in, in the frame its optics answer in: with
 * relativity its rest frame, moving at beta = vel + omega x p in the view's frame (and, when
 * the view's frame itself moves, the light carried into that frame first), at the shifted
 * wavelength (project docs, relativity); c = cos psi there. 0 when the element is unlit */
struct element_light {
    struct br_light seen;
    vec3 beta;
    double c;
};

static int element_light(const struct br_beam_view *v, vec3 p, vec3 n, struct element_light *e)
{
    vec3 u;
    double I = br_beam_incident(v, p, &u);
    e->seen = (struct br_light){u, I, v->wavelength, 1.0};
    e->beta = v3(0, 0, 0);
    if (v->moving && I > 0.0) {
        if (br_view_framed(v))
            e->seen = br_light_seen(u, I, v->wavelength, v->frame);
        e->beta = v3_add(v->vel, v3_cross(v->omega, p));
        e->seen = br_light_seen(e->seen.k, e->seen.intensity, e->seen.wavelength, e->beta);
    }
    e->c = v3_dot(e->seen.k, n);
    return e->seen.intensity > 0.0 && e->c > 0.0;
}

static void element_respond(const struct br_beam_view *v, vec3 p, vec3 n,
                            const struct element_light *e, struct br_optics_response *r)
{
    br_optics_answer(v->optics, p, e->seen.k, n, e->seen.wavelength, r);
}

/* an optics kind other than the film, or relativity: each lit element's response to the light
 * it takes in (an element of area w < 0 takes its light back), the force brought back from
 * its rest frame */
static void respond_elements(const struct br_elements *el, const struct br_beam_view *v,
                             vec3 *F, vec3 *T)
{
    for (int i = 0; i < el->n; i++) {
        if (el->w[i] == 0.0) continue;
        vec3 p = v3(el->px[i], el->py[i], el->pz[i]), n = v3(el->nx[i], el->ny[i], el->nz[i]);
        struct element_light e;
        if (!element_light(v, p, n, &e)) continue;
        struct br_optics_response r;
        element_respond(v, p, n, &e, &r);
        vec3 dF = v3_scale(v3_load(r.force), e.seen.intensity * e.c * el->w[i] / BR_SPEED_OF_LIGHT);
        if (v->moving) dF = br_force_from_rest(dF, e.beta);
        *F = v3_add(*F, dF);
        *T = v3_add(*T, v3_cross(p, dF));
    }
}

void br_radiation_elements(const struct br_elements *el, const struct br_beam_view *v,
                           double f[3], double t[3])
{
    vec3 F = v3(0, 0, 0), T = v3(0, 0, 0);
    respond_elements(el, v, &F, &T);
    v3_store(F, f);
    v3_store(T, t);
}

static void add_kernel(const struct br_elements *el, const struct br_beam_view *v, vec3 *F,
                       vec3 *T)
{
    if (v->moving && v->optics->film && v->beam->type->moving_kernel && !br_view_framed(v)) {
        double f[3], t[3];
        v->beam->type->moving_kernel(el, v, f, t);
        *F = v3_add(*F, v3_load(f));
        *T = v3_add(*T, v3_load(t));
        return;
    }
    if (v->moving || !v->optics->film || !v->beam->type->kernel) {
        respond_elements(el, v, F, T);
        return;
    }
    double f[3], t[3];
    br_radiation_kernel(el, v, f, t);
    *F = v3_add(*F, v3_load(f));
    *T = v3_add(*T, v3_load(t));
}

/* the kernel over elements base .. base + len - 1, the shadowed ones' areas masked to 0 */
static void primary_block(const struct br_model *m, const struct br_beam_view *v, int base,
                          int len, const unsigned char *shadow, vec3 *F, vec3 *T)
{
    const struct br_elements *el = &m->el;
    double w[BLOCK] __attribute__((aligned(64)));
    for (int j = 0; j < len; j++) w[j] = shadow[j] ? 0.0 : el->w[base + j];
    const struct br_elements lit = {len,          el->px + base, el->py + base, el->pz + base,
                                    el->nx + base, el->ny + base, el->nz + base, el->mx + base,
                                    el->my + base, el->mz + base, w,             NULL,
                                    NULL};
    add_kernel(&lit, v, F, T);
}

/* a surface of revolution's shadowed region through the kernel: its nodes, areas negative, a
 * block at a time (the kernel is linear in the area) */
struct dark_nodes {
    const struct br_beam_view *v;
    double block[ARRAYS][BLOCK] __attribute__((aligned(64)));
    struct br_elements set;
    vec3 F, T;
};

static void dark_flush(struct dark_nodes *d)
{
    if (d->set.n) add_kernel(&d->set, d->v, &d->F, &d->T);
    d->set.n = 0;
}

static void dark_node(void *ctx, const struct br_strike_node *node)
{
    struct dark_nodes *d = ctx;
    const vec3 mo = v3_cross(node->p, node->n);
    const double row[ARRAYS] = {node->p.x, node->p.y, node->p.z, node->n.x, node->n.y,
                                node->n.z, mo.x,      mo.y,      mo.z,      -node->w};
    for (int k = 0; k < ARRAYS; k++) d->block[k][d->set.n] = row[k];
    if (++d->set.n == BLOCK) dark_flush(d);
}

static void primary_shadowed_region(const struct br_model *m, const struct br_beam_view *v,
                                    vec3 *F, vec3 *T)
{
    struct dark_nodes d;
    d.v = v;
    double(*b)[BLOCK] = d.block;
    d.set = (struct br_elements){0,    b[0], b[1], b[2], b[3], b[4], b[5],
                                 b[6], b[7], b[8], b[9], NULL, NULL};
    d.F = *F;
    d.T = *T;
    br_shadow_region(m, v, dark_node, &d);
    dark_flush(&d);
    *F = d.F;
    *T = d.T;
}

/* ---- secondary ----------------------------------------------------------------------------- */

/* the frame a traced ray was reflected in: the element's velocity over c and the light's
 * wavelength there (at rest: zero, and the optics' own wavelength) */
struct ray_frame {
    vec3 beta;
    double wavelength;
};

/* one ray of power P from surface point o (on a mesh: of facet `facet`) along r, seen in frame
 * `from`, hits 2 .. K: its force (F, T: may be NULL) or where its power goes (book: may be
 * NULL; with relativity in each element's rest frame) */
static void trace(const struct br_model *m, const struct br_beam_view *v, vec3 o, vec3 r,
                  int facet, double P, struct ray_frame from, vec3 *F, vec3 *T,
                  struct br_power_book *book)
{
    for (int k = 2; k <= m->p.bounces; k++) {
        vec3 q, n;
        if (!br_ray_hit_from(m, o, r, &facet, &q, &n)) {
            if (book) book->escaped += P;
            return;
        }
        struct ray_frame at = from;
        if (v->moving) { /* into the rest frame of the element it strikes */
            at.beta = v3_add(v->vel, v3_cross(v->omega, q));
            struct br_light l = br_light_seen(r, P, from.wavelength, v3_sub(at.beta, from.beta));
            r = l.k, P = l.intensity, at.wavelength = l.wavelength;
        }
        double c = v3_dot(r, n);
        if (c < 0.0) {
            n = v3_scale(n, -1.0);
            c = -c;
        }
        struct br_optics_response re;
        br_optics_answer(&m->optics, q, r, n, at.wavelength, &re);
        if (F) {
            vec3 dF = v3_scale(v3_load(re.force), P / BR_SPEED_OF_LIGHT);
            if (v->moving) dF = br_force_from_rest(dF, at.beta);
            *F = v3_add(*F, dF);
            *T = v3_add(*T, v3_cross(q, dF));
        }
        if (book) {
            book->absorbed += re.absorbed * P;
            book->transmitted += re.transmitted * P;
            book->diffuse += re.diffuse * P;
        }
        P *= re.reflected;
        r = v3_sub(r, v3_scale(n, 2.0 * c));
        o = q;
        from = at;
        if (!(P > 0.0)) return;
    }
    if (book) {
        vec3 q, n;
        if (br_ray_hit_from(m, o, r, &facet, &q, &n)) book->remainder += P;
        else book->escaped += P;
    }
}

/* the light a surface point p (normal n, area w) takes in, in its rest frame with relativity:
 * P = I cos(psi) w, into the book when given; returns the specularly reflected part of P (0
 * when unlit), the direction r it leaves along and the frame it leaves in (f: may be NULL) */
static double take_in(const struct br_model *m, const struct br_beam_view *v, vec3 p, vec3 n,
                      double w, vec3 *r, struct br_power_book *book, struct ray_frame *f)
{
    struct element_light e;
    if (!element_light(v, p, n, &e)) return 0.0;
    if (f) *f = (struct ray_frame){e.beta, v->moving ? e.seen.wavelength : m->optics.wavelength};
    const double P = e.seen.intensity * e.c * w, c = e.c;
    const vec3 u = e.seen.k;
    struct br_optics_response re;
    element_respond(v, p, n, &e, &re);
    if (book) {
        book->incident += P;
        book->absorbed += re.absorbed * P;
        book->transmitted += re.transmitted * P;
        book->diffuse += re.diffuse * P;
    }
    *r = v3_sub(u, v3_scale(n, 2.0 * c));
    return re.reflected * P;
}

double br_specular_power(const struct br_model *m, const struct br_beam_view *v, vec3 p, vec3 n,
                         double w, vec3 *r)
{
    return take_in(m, v, p, n, w, r, NULL, NULL);
}

/* the rays from the lit elements base .. base + len - 1 of a kind with ray queries that strike
 * it again (each facet's own test says which), traced: force or book */
static void secondary_block(const struct br_model *m, const struct br_beam_view *v, int base,
                            int len, const unsigned char *shadow, vec3 *F, vec3 *T,
                            struct br_power_book *book)
{
    const struct br_elements *el = &m->el;
    unsigned char strikes[BLOCK];
    br_facet_candidates(m, v, base, len, strikes);
    for (int j = 0; j < len; j++) {
        const int i = base + j;
        if ((!strikes[j] && !book) || shadow[j]) continue;
        vec3 p = v3(el->px[i], el->py[i], el->pz[i]), r;
        struct ray_frame f;
        double out =
            take_in(m, v, p, v3(el->nx[i], el->ny[i], el->nz[i]), el->w[i], &r, book, &f);
        if (!(out > 0.0)) continue;
        if (strikes[j] && m->p.bounces > 1)
            trace(m, v, p, r, br_element_facet(el, i), out, f, F, T, book);
        else if (book && strikes[j]) book->remainder += out;
        else if (book) book->escaped += out;
    }
}

/* a surface of revolution's striking region: its nodes' rays traced (force or book) */
struct striking_rays {
    const struct br_model *m;
    const struct br_beam_view *v;
    vec3 *F, *T;
    struct br_power_book *book;
    double striking; /* the specular power that strikes again */
};

static void striking_node(void *ctx, const struct br_strike_node *node)
{
    struct striking_rays *s = ctx;
    vec3 r;
    struct ray_frame f;
    double out = take_in(s->m, s->v, node->p, node->n, node->w, &r, NULL, &f);
    if (!(out > 0.0)) return;
    s->striking += out;
    if (s->m->p.bounces > 1) trace(s->m, s->v, node->p, r, -1, out, f, s->F, s->T, s->book);
    else if (s->book) s->book->remainder += out;
}

/* ---- the stages together ------------------------------------------------------------------- */

void br_radiation_force(const struct br_model *m, const struct br_beam_view *v, double f[3],
                        double t[3])
{
    const struct illumination il = illuminate(m, v);
    const int traced = m->p.bounces > 1;
    if (!il.facets && !il.shadows && !traced && m->optics.film && !v->moving) {
        br_radiation_kernel(&m->el, v, f, t); /* the memo's force: the kernel alone */
        return;
    }
    vec3 F = v3(0, 0, 0), T = v3(0, 0, 0);
    if (il.facets) {
        for (int base = 0; base < m->el.n; base += BLOCK) {
            const int len = m->el.n - base < BLOCK ? m->el.n - base : BLOCK;
            unsigned char shadow[BLOCK];
            illuminate_block(m, v, base, len, shadow);
            primary_block(m, v, base, len, shadow, &F, &T);
            if (traced) secondary_block(m, v, base, len, shadow, &F, &T, NULL);
        }
    } else {
        add_kernel(&m->el, v, &F, &T);
        if (il.shadows) primary_shadowed_region(m, v, &F, &T);
        struct striking_rays s = {m, v, &F, &T, NULL, 0.0};
        if (traced) br_striking_region(m, v, striking_node, &s);
    }
    v3_store(F, f);
    v3_store(T, t);
}

/* a surface of revolution's shadowed region out of the book: the light its nodes would take in */
struct dark_book {
    const struct br_model *m;
    const struct br_beam_view *v;
    struct br_power_book *book;
    double reflected; /* the specular power it would have reflected, turned */
};

static void dark_book_node(void *ctx, const struct br_strike_node *node)
{
    struct dark_book *d = ctx;
    vec3 r;
    d->reflected += take_in(d->m, d->v, node->p, node->n, -node->w, &r, d->book, NULL);
}

void br_radiation_power_book(const struct br_model *m, const struct br_beam_view *v,
                             struct br_power_book *book)
{
    *book = (struct br_power_book){0};
    const struct illumination il = illuminate(m, v);
    if (il.facets) {
        for (int base = 0; base < m->el.n; base += BLOCK) {
            const int len = m->el.n - base < BLOCK ? m->el.n - base : BLOCK;
            unsigned char shadow[BLOCK];
            illuminate_block(m, v, base, len, shadow);
            secondary_block(m, v, base, len, shadow, NULL, NULL, book);
        }
        return;
    }
    /* the elements' light, less what the surface shadows and what the striking region sends
     * on */
    const struct br_elements *el = &m->el;
    double reflected = 0.0;
    for (int i = 0; i < el->n; i++) {
        vec3 r;
        reflected += take_in(m, v, v3(el->px[i], el->py[i], el->pz[i]),
                             v3(el->nx[i], el->ny[i], el->nz[i]), el->w[i], &r, book, NULL);
    }
    if (il.shadows) {
        struct dark_book d = {m, v, book, 0.0};
        br_shadow_region(m, v, dark_book_node, &d);
        reflected += d.reflected;
    }
    struct striking_rays s = {m, v, NULL, NULL, book, 0.0};
    br_striking_region(m, v, striking_node, &s);
    book->escaped += reflected - s.striking;
}

double br_radiation_hottest(const struct br_model *m, const struct br_beam_view *v, int *element)
{
    const struct br_elements *el = &m->el;
    const int facets = illuminate(m, v).facets;
    double most = 0.0;
    if (element) *element = -1;
    for (int base = 0; base < el->n; base += BLOCK) {
        const int len = el->n - base < BLOCK ? el->n - base : BLOCK;
        unsigned char shadow[BLOCK] = {0};
        if (facets) illuminate_block(m, v, base, len, shadow);
        for (int j = 0; j < len; j++) {
            const int i = base + j;
            if (shadow[j] || !(el->w[i] > 0.0)) continue;
            vec3 p = v3(el->px[i], el->py[i], el->pz[i]), n = v3(el->nx[i], el->ny[i], el->nz[i]);
            struct element_light e;
            if (!element_light(v, p, n, &e)) continue;
            struct br_optics_response r;
            element_respond(v, p, n, &e, &r);
            const double q = r.absorbed * e.seen.intensity * e.c;
            if (q > most) {
                most = q;
                if (element) *element = i;
            }
        }
    }
    return most;
}
