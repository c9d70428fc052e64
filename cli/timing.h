/* timing.h - the clock and the statistic every timed command uses. */
#ifndef SHELLRENDER_TIMING_H
#define SHELLRENDER_TIMING_H

#include <stddef.h>

/* CLOCK_MONOTONIC in milliseconds and in nanoseconds. */
double cli_now_ms(void);
double cli_now_ns(void);
/* The median of v[0..n-1] (n >= 1; sorts v in place): the middle value, or
 * the mean of the two middle values for even n. */
double cli_median(double *v, size_t n);

#endif
