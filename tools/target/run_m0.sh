#!/bin/sh
# run_m0.sh [--raw] [ELF] - the fixed-point core's costs on an emulated Cortex-M0
# (tools/target/m0_costs.c, built by `make firmware`): runs it under
# qemu-system-arm -M microbit -semihosting -icount shift=6,sleep=off, turns
# TIMER0 ticks into instructions and prints, for every fixed method and
# format, instructions a pixel on spans of 4, 16 and 64 pixels and for one
# normalize, with what a 48 MHz Cortex-M0 at one instruction a cycle would
# make of the 16-pixel figure (a model, not a measurement).
# Under -icount shift=S every instruction takes 2^S ns of virtual time and
# the nRF51's TIMER0 ticks at 16 MHz (62.5 ns): with S = 6 one instruction
# is 1.024 ticks.  (With S = 4 it is a quarter tick: 4 instructions a tick.)
# The program's first line times a loop of 2000 instructions, and the
# conversion uses it: the run fails unless it gives 2000 within 1%.
# --raw prints the firmware's lines as they came (what bake --costs reads).
set -eu
raw=0
if [ "${1:-}" = --raw ]; then raw=1; shift; fi
elf=${1:-build/m0/costs.elf}
command -v qemu-system-arm >/dev/null 2>&1 || { echo "run_m0: qemu-system-arm is missing (make deps)" >&2; exit 69; }
. tools/target/m0_qemu.sh
out=$(m0_qemu "$elf" 2>&1) ||
    { echo "run_m0: the firmware failed under qemu: $out" >&2; exit 70; }
echo "$out" | grep -q '^done$' || { echo "run_m0: the firmware did not finish: $out" >&2; exit 70; }
if [ "$raw" = 1 ]; then echo "$out"; exit 0; fi
echo "$out" | awk '
$1 == "calibrate" { per = 2000 / $5; if (per < 0.99 / 1.024 || per > 1.01 / 1.024) { print "run_m0: calibration gave " $5 " ticks for 2000 instructions" > "/dev/stderr"; exit 1 }
                    printf "Cortex-M0 (qemu -M microbit, -icount shift=6): 2000 instructions took %d TIMER0 ticks\n", $5
                    printf "%-8s %-19s %10s %10s %10s %10s %12s\n", "format", "method", "span 4", "span 16", "span 64", "normalize", "48 MHz px/s" }
$1 == "span" { key = $2 " " $3; if (!(key in seen)) { seen[key] = 1; order[n++] = key }; ipp[key, $4] = $5 * per / $4 }
$1 == "normalize" { norm[$2 " " $3] = $4 * per }
$1 == "rsqrt" { rs[$2] = $2 == "difference" ? $5 : $5 * per / $4 }
END { for (i = 0; i < n; i++) { k = order[i]; split(k, f, " ")
          printf "%-8s %-19s %10.0f %10.0f %10.0f %10s %12.0f\n", f[1], f[2], ipp[k, 4], ipp[k, 16], ipp[k, 64],
                 (k in norm) ? sprintf("%.0f", norm[k]) : "-", 48e6 / ipp[k, 16] }
      printf "the exact normalizer'"'"'s 2^61/sqrt(d): digit-by-digit + divide %.0f instructions, table + 2 Newton steps %.0f (differ by up to %d of 2^31)\n", rs["digits+divide"], rs["table+2newton"], rs["difference"] }'
echo "(instructions a pixel; the px/s column is 48e6 / the 16-pixel figure: a model of a 48 MHz core at one instruction a cycle, no memory stalls)"
