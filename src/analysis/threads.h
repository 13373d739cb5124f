/* the threads the parallel studies use (sweep.c, beside br_set_threads) */
#ifndef BR_THREADS_H
#define BR_THREADS_H

/* OpenMP's default (OMP_NUM_THREADS, br_set_threads), at most BR_MAX_THREADS; 1 without it */
int br_max_threads(void);

#endif
