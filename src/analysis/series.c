/* numbers read off a run's time series: the rate of an exponential through its peaks, the
 * decay time of an oscillation and the envelope of a run */
#include <math.h>
#include <stdlib.h>

#include "beamrider.h"

double br_log_slope(const double *t, const double *y, long n)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    long used = 0;
    for (long i = 0; i < n; i++) {
        if (!(y[i] > 0)) continue;
        double ly = log(y[i]);
        sx += t[i];
        sy += ly;
        sxx += t[i] * t[i];
        sxy += t[i] * ly;
        used++;
    }
    if (used < 3) return NAN;
    double k = (double)used;
    return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

double br_series_decay_time(const double *t, const double *z, long n, double z0, double t_from)
{
    /* the upward peaks: at most one per two samples */
    double *pt = malloc(sizeof *pt * (size_t)(n > 0 ? n / 2 + 1 : 1));
    double *pz = malloc(sizeof *pz * (size_t)(n > 0 ? n / 2 + 1 : 1));
    long npeaks = 0;
    for (long i = 2; pt && pz && i + 1 < n; i++) {
        double here = z[i] - z0;
        if (here > z[i + 1] - z0 && here > z[i - 1] - z0 && here > 0 && t[i] >= t_from) {
            pt[npeaks] = t[i];
            pz[npeaks++] = here;
        }
    }
    double slope = pt && pz ? br_log_slope(pt, pz, npeaks) : NAN;
    free(pt);
    free(pz);
    return isnan(slope) ? NAN : -1 / slope;
}

void br_series_envelope(const double *x, const double *y, const double *z, const double *tilt,
                        long n, struct br_envelope *out)
{
    if (n <= 0) {
        *out = (struct br_envelope){NAN, NAN, NAN, NAN, NAN};
        return;
    }
    struct br_envelope e = {0, 0, INFINITY, -INFINITY, 0};
    for (long i = 0; i < n; i++) {
        e.x_max = fmax(e.x_max, fabs(x[i]));
        e.y_max = fmax(e.y_max, fabs(y[i]));
        e.z_min = fmin(e.z_min, z[i]);
        e.z_max = fmax(e.z_max, z[i]);
        e.tilt_max = fmax(e.tilt_max, tilt[i]);
    }
    *out = e;
}
