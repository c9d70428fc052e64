/* host_runtime.c - m0_runtime.h on the host, for the firmware's host twin:
 * text to stdout, exit, and a counter that stays at zero. */
#include <stdio.h>
#include <stdlib.h>
#include "m0_runtime.h"

void m0_write(const char *s) { fputs(s, stdout); }
void m0_exit(int code) { exit(code); }
void m0_timer_start(void) {}
uint32_t m0_timer_read(void) { return 0; }
uint32_t m0_timer_overhead(void) { return 0; }
uint32_t m0_calibrate(void) { return 0; }
