/* the power ramp of an acceleration run and of the 1-D mission (docs/mission.md): the share of
 * the full power at lab time t of a ramp over T from the start */
#ifndef BR_ANALYSIS_RAMP_H
#define BR_ANALYSIS_RAMP_H

#include <math.h>

/* linearly t / T, or smoothly (1 - cos(pi t / T)) / 2; 1 from T on (and for T = 0) */
static inline double br_ramp_share(double t, double T, int smooth)
{
    if (!(T > 0) || t >= T) return 1.0;
    if (t <= 0) return 0.0;
    const double u = t / T;
    return smooth ? 0.5 * (1.0 - cos(M_PI * u)) : u;
}

#endif
