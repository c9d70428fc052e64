# targets.sh - sourced by the runners: what each target is.
#   tgt_select TARGET PROGRAM   m0 (the micro:bit's Cortex-M0), rv32 (the sifive_e's
#                               RV32IMAC) or m4f (the mps2-an386's Cortex-M4F); sets
#                               tgt_board, tgt_label, tgt_models, tgt_clocks and
#                               tgt_table (data/targets/TARGET.costs, which auto's
#                               firmware plan is made from, in the first model: the
#                               Makefile's TGT_PLAN), and
#                               sources the board's qemu.sh (tgt_title, tgt_qemu_tool,
#                               tgt_qemu_args)
#   tgt_qemu ELF [OPTIONS...]   ELF on the board's qemu, killed after 10 minutes
#   tgt_check_mhz PROGRAM F     exit 64 unless F is a clock in MHz (--mhz=F)
#   tgt_need_build PROGRAM      exit 69 naming the first build tool missing
#   tgt_need_run PROGRAM        the same for qemu
#   tgt_run PROGRAM ELF OUT     ELF's output into OUT (qemu prints semihosting on
#                               stderr); exit 70 unless it finished ("done") and its
#                               meter read 2000 for the 2000-instruction loop
#   tgt_trace PROGRAM ELF OUT   the same run, traced (tools/target/cycles/traced.sh,
#                               block mode) and priced by tgt_models: OUT as tgt_run's,
#                               and OUT.cycles the records that carry takes again, as
#                               "cycles MODEL RECORD" with the takes in that model's
#                               cycles (tgt_cycles_records); exit 70 unless every take
#                               the trace counted equals the one the firmware printed;
#                               with $TGT_PROFILE set, the regions' profile in the
#                               first model to that file (traced.sh --profile)
# tgt_models: the cycle models a target's cycles are reported in, "+"-joined
# (trace_cycles' list; docs/cycle-models.md), in this order.  tgt_clocks: the
# chips whose frames a second run_render.sh --cycles models,
# "NAME:MHZ:MODEL:FPS" (MODEL the position in tgt_models; FPS the frame rate
# issue 35 asks of sphere-coarse at 160x128 there): the nRF51822 at 16 MHz
# (the micro:bit's; its MULS option is undocumented, 1 cycle here), the
# RP2040's Cortex-M0+ at 125 MHz (its single-cycle multiplier).
tgt_targets="m0 rv32 m4f"

tgt_select() {
    tgt=$1
    case $tgt in
    m0) tgt_board=microbit tgt_label="cortex-m0 target" tgt_cc=arm-none-eabi-gcc tgt_libc=
        tgt_models="cortex-m0,muls=1+cortex-m0plus,muls=1" tgt_clocks="nRF51:16:1:10 RP2040:125:2:30" ;;
    rv32) tgt_board=sifive_e tgt_label="rv32imac target" tgt_cc=riscv64-unknown-elf-gcc tgt_libc=
        tgt_models="sifive-e31" tgt_clocks= ;;
    m4f) tgt_board=mps2_an386 tgt_label="cortex-m4f target" tgt_cc=arm-none-eabi-gcc
         tgt_libc=/usr/lib/picolibc/arm-none-eabi/picolibc.specs # the float program's libm
         tgt_models="cortex-m4f" tgt_clocks= ;;
    *) echo "$2: unknown target '$tgt' (one of: $tgt_targets)" >&2; exit 64 ;;
    esac
    tgt_table=data/targets/$tgt.costs
    . tools/target/boards/$tgt_board/qemu.sh
}

# tgt_qemu ELF [QEMU OPTIONS...]: ELF on the board's qemu (its qemu.sh:
# tgt_qemu_tool, tgt_qemu_args), killed after 10 minutes.
tgt_qemu() {
    elf=$1
    shift
    # shellcheck disable=SC2086
    timeout 600 $tgt_qemu_tool $tgt_qemu_args -kernel "$elf" "$@"
}

# tgt_check_mhz PROGRAM F: exit 64 with one line unless F is a clock in MHz (0 < F <= 10000)
tgt_check_mhz() {
    case $2 in '' | *[!0-9.]* | *.*.* | .* | *.) echo "$1: --mhz=$2: not a clock in MHz" >&2; exit 64 ;; esac
    awk -v f="$2" 'BEGIN { exit !(f > 0 && f <= 10000) }' || { echo "$1: --mhz=$2: not a clock in MHz (0 to 10000)" >&2; exit 64; }
}

tgt_need_build() {
    command -v "$tgt_cc" >/dev/null 2>&1 || { echo "$1: $tgt_cc is missing (make deps)" >&2; exit 69; }
    [ -z "$tgt_libc" ] || [ -f "$tgt_libc" ] || { echo "$1: picolibc-arm-none-eabi is missing (make deps)" >&2; exit 69; }
}

tgt_need_run() {
    command -v "$tgt_qemu_tool" >/dev/null 2>&1 || { echo "$1: $tgt_qemu_tool is missing (make deps)" >&2; exit 69; }
}

# tgt_finished PROGRAM ELF OUT: OUT ends in "done", with one calibrate record of 2000
tgt_finished() {
    grep -q '^done$' "$3" || { echo "$1: $2 did not finish: $(tail -3 "$3")" >&2; exit 70; }
    awk -v p="$1" -v e="$2" '$1 == "calibrate" { n++; if ($5 != 2000) { print p ": " e "'"'"'s meter read " $5 " for 2000 instructions" > "/dev/stderr"; exit 1 } }
        END { if (n != 1) { print p ": " e " printed no calibrate record" > "/dev/stderr"; exit 1 } }' "$3" || exit 70
}

tgt_run() {
    tgt_qemu "$2" >"$3" 2>&1 || { echo "$1: $2 failed under qemu: $(tail -3 "$3")" >&2; exit 70; }
    tgt_finished "$@"
}

# A traced run takes minutes (docs/cycle-models.md): killed after $TGT_TRACE_TIMEOUT seconds (default 2 hours).
tgt_trace() {
    [ -x build/rel/tools/trace_cycles ] ||
        { echo "$1: no build/rel/tools/trace_cycles to count cycles with (make build/rel/tools/trace_cycles)" >&2; exit 70; }
    # shellcheck disable=SC2086
    sh tools/target/cycles/traced.sh "$tgt_models" "$2" -o "$3" ${TGT_PROFILE:+--profile "$TGT_PROFILE"} -- timeout "${TGT_TRACE_TIMEOUT:-7200}" \
        $tgt_qemu_tool $tgt_qemu_args -kernel "$2" >"$3.takes" 2>"$3.err" ||
        { echo "$1: $2 failed traced: $(tail -n 2 "$3.err")" >&2; exit 70; }
    tgt_finished "$@"
    tgt_cycles_records "$1" "$3" "$3.takes" >"$3.cycles" || exit 70
}

# tgt_cycles_records PROGRAM OUT TAKES: the records of OUT that carry takes
# (common/*.c: calibrate, span, shade, pick, normalize, rsqrt but its difference, count's
# vertices and strips), each take checked against TAKES (traced.sh's lines)
# and then, a model at a time, printed again as "cycles MODEL RECORD" with
# its takes in that model's cycles; calibrate's is left out (a cycle count is
# not calibrated: the model counts it).
tgt_cycles_records() {
    awk -v p="$1" -v models="$tgt_models" '
    BEGIN { nm = split(models, mn, "+") }
    NR == FNR { if ($1 == "take" && $2 > 0) { nt++; ins[nt] = $3; for (j = 1; j <= nm; j++) cyc[nt, j] = $(3 + j) } next }
    { f1 = f2 = 0
      if ($1 == "calibrate" || $1 == "span" || $1 == "shade" || $1 == "pick" || ($1 == "rsqrt" && $2 != "difference")) f1 = 5
      else if ($1 == "normalize") f1 = 4
      else if ($1 == "count") { f1 = 4; f2 = 5 }
      if (!f1) next
      t1 = ++k; if (f2) t2 = ++k
      if (k > nt || $f1 != ins[t1] || (f2 && $f2 != ins[t2])) {
          printf "%s: the trace'"'"'s take %d (%s instructions) is not the firmware'"'"'s: %s\n", p, t1, ins[t1], $0 > "/dev/stderr"; bad = 1; exit 1 }
      if ($1 == "calibrate") next
      for (j = 1; j <= nm; j++) { r = $0; $f1 = cyc[t1, j]; if (f2) $f2 = cyc[t2, j]; out[j] = out[j] "cycles " mn[j] " " $0 "\n"; $0 = r } }
    END { if (bad) exit 1
          if (k != nt) { printf "%s: the trace counted %d takes, the firmware printed %d\n", p, nt, k > "/dev/stderr"; exit 1 }
          for (j = 1; j <= nm; j++) printf "%s", out[j] }' "$3" "$2"
}

# tgt_auto_ratio REPORT [CYCLES]: auto's frame over the cheapest single
# integer kernel's that keeps every pixel within the budget (run_render.sh's
# report.txt: no pixel over it; auto plans the integer pipeline, so the
# float pipeline's f32 rows are not among them), "instructions RATIO FORMAT METHOD", then
# the same in each model's cycles from CYCLES (run_render.sh --cycles'
# cycles.txt), "MODEL RATIO FORMAT METHOD"; nothing for a kind without an
# auto frame or a kernel within the budget.
tgt_auto_ratio() {
    awk 'FNR == NR { k = $2 " " $3; if ($2 == "auto") a["instructions"] = $4; else if ($9 == 0 && $2 != "f32") ok[k] = 1
                     if ($2 != "auto" && $2 != "f32" && $9 == 0 && (!("instructions" in best) || $4 < best["instructions"])) { best["instructions"] = $4; bn["instructions"] = k }
                     if (!n) order[n++] = "instructions"; next }
         $1 == "cycles" && $3 == "count" { m = $2; k = $4 " " $5; c = $6 + $7; if (!(m in seen)) { seen[m] = 1; order[n++] = m }
                     if ($4 == "auto") a[m] = c; else if ((k in ok) && (!(m in best) || c < best[m])) { best[m] = c; bn[m] = k } }
         END { for (i = 0; i < n; i++) { m = order[i]; if ((m in a) && (m in best)) printf "%s %.3f %s\n", m, a[m] / best[m], bn[m] } }' "$1" "${2:-/dev/null}"
}

# tgt_one_frame PROGRAM SCENE FORMAT METHOD ELF [DIR]: common/render.c built for
# that one kernel's frame (-DTGT_ONE_KERNEL; FORMAT auto: the plan's frame
# alone, -DTGT_AUTO_ONLY; f32: the float pipeline's, -DTGT_FLOAT_FRAMES, on a
# board with an FPU), with the target's compiler, flags and objects as the
# Makefile builds them (make target-env-TARGET), on the scene object
# DIR/scene-SCENE.o (default build/TARGET; the race's: build/race/TARGET), into ELF.
tgt_one_frame() {
    case $3 in f32) fi=0;; q2.13) fi=1;; q16.16) fi=2;; auto) fi=auto;; *) echo "$1: bad format '$3'" >&2; exit 64;; esac
    if [ "$fi" = auto ]; then one="-DTGT_ONE_KERNEL=-1,-1,-1 -DTGT_AUTO_ONLY"; else
    ids=$(printf '#include "nrm/methods.h"\n#include <stdio.h>\nint main(void){nrm_method m; if (nrm_method_parse("%s", &m)) return 1; printf("%%d,%%d", m.span, m.norm); return 0;}\n' "$4" |
          cc -std=c11 -Ilib -x c - -x none lib/libnormal.a -lm -o "build/$tgt/method_ids" && "build/$tgt/method_ids") ||
        { echo "$1: unknown method '$4'" >&2; exit 64; }
    one="-DTGT_ONE_KERNEL=$fi,$ids"; fi
    eval "$(make -s --no-print-directory "target-env-$tgt")"
    scene_o=${6:-build/$tgt}/scene-$2.o
    if [ "$fi" = 0 ]; then
        [ -n "$tgt_libc" ] || { echo "$1: $tgt has no FPU: no float pipeline" >&2; exit 64; }
        # shellcheck disable=SC2086
        $cc $fflags -DTGT_FLOAT_FRAMES $one -c tools/target/common/render.c -o "$5.o" &&
            $cc --specs=picolibc.specs $ldflags -o "$5" "$5.o" $objs "$scene_o" "build/$tgt/float/libfloat.a" -lc -lgcc &&
            rm -f "$5.o" || { echo "$1: cannot build $2's $3 $4 frame" >&2; exit 70; }
        return
    fi
    # shellcheck disable=SC2086
    $cc $flags $one -c tools/target/common/render.c -o "$5.o" &&
        $cc $ldflags -o "$5" $objs "$5.o" "$scene_o" -lgcc && rm -f "$5.o" ||
        { echo "$1: cannot build $2's $3 $4 frame" >&2; exit 70; }
}
