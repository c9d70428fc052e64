/* host_runtime.c - target.h on the host, for the firmware's host twin (the
 * same render.c): text to stdout, exit, and a meter that counts nothing. */
#include <stdio.h>
#include <stdlib.h>
#include "target.h"

void tgt_write(const char *s) { fputs(s, stdout); }
void tgt_exit(int code) { exit(code); }
void tgt_meter_init(void) {}
void tgt_meter_start(void) {}
void tgt_meter_stop(void) {}
uint32_t tgt_meter_take(void) { return 0; }
uint32_t tgt_calibrate(void) { return 0; }
void tgt_stack(uint32_t *peak, uint32_t *room) { *peak = *room = 0; }
