#!/bin/sh
# test_cycles.sh - the cycle models (tools/target/cycles/) against loops
# counted by hand (make check).  Each firmware in tests/target/cycles/ runs
# under qemu through traced.sh, in block mode and in the singlestep
# reference; every take must equal, exactly, the instructions and cycles
# worked out in the firmware's comments from the manuals' tables: cortex-m0
# at muls=1 and muls=32 and cortex-m0plus on the micro:bit firmware,
# cortex-m4f on mps2-an386, sifive-e31 on sifive_e.  Then, where `make
# firmware` built it, each board's costs.elf under the board's own qemu
# command (-icount: blocks stopped and rewound by I/O) must give the same
# takes both ways (compare_modes.sh).  The profile (traced.sh --profile)
# of the micro:bit firmware under cortex-m0 must give the regions' total
# and the call loop's leaf functions their cycles by hand, both ways.  A
# board is skipped, with the reason, where its qemu or firmware is missing.
set -u
traced=tools/target/cycles/traced.sh
pass=0 fail=0 ran=0
out=build/cycles/test

# the expectations: take name instructions, then one cycle count a model
# column (M0 firmware: cortex-m0, cortex-m0 muls=32, cortex-m0plus)
m0_expect='
0 meter-pair   2    7    7    5
1 alu        601  799  799  700
2 muls       402  600 6800  501
3 loads      903 1802 1802 1703
4 stores     803 1602 1602 1503
5 ldm-stm    802 2201 2201 2102
6 taken      501 1099 1099  800
7 not-taken  601  799  799  700
8 calls     1202 3801 3801 2902
'
m4f_expect='
0 meter-pair      2    4
1 alu           701  800
2 mul           602  701
3 div           403 2702
4 loads         803 1203
5 ldr-pipelined 603  803
6 ldr-chase     502  902
7 addr-stall    803 1403
8 stores       1003 1303
9 ldrd-strd     602 1402
10 ldm-stm      602 1902
11 branches     901 1300
12 calls       1302 3302
13 tbb-it       902 1501
14 wide-target  301  499
15 fp-arith     901 1400
16 fp-mac       801 1900
17 fp-div-sqrt  901 3500
18 fp-ld-st-mov 1502 3102
'
rv32_expect='
0 meter-pair   2    2
1 alu        701  704
2 loads     1303 1706
3 mul        703 1906
4 div        703 7006
5 branches   602 1205
6 jal-jalr  1603 2206
7 csr        801 1604
'

# tally LABEL RESULTS: RESULTS' "ok" and "FAIL ..." lines into pass and
# fail, each failure printed with LABEL
tally() {
    pass=$((pass + $(printf '%s\n' "$2" | grep -c '^ok$')))
    fail=$((fail + $(printf '%s\n' "$2" | grep -c '^FAIL')))
    printf '%s\n' "$2" | grep '^FAIL' | sed "s|^FAIL|cycle models: $1:|"
}

# cortex-m0's profile of m0_loops.S: every region with its meter pair (the
# takes of column 4, and 7 cycles a pair for take 0 and each of the 8
# others: 12766), and take 8's callees, 100 times round its loop: leaf (bl
# leaf and blx r6 to it) 2 x 100 bx lr of 3; leaf_mov 100 mov pc, lr of 3;
# frame 100 x (push {r4,lr} 3, movs 1, pop {r4,pc} 6), 300 instructions.
m0_profile='
total 12766
leaf 600 200
leaf_mov 300 100
frame 1000 300
'
# profile MODE: the profile's total and functions against m0_profile
profile() {
    flag=
    [ "$1" = singlestep ] && flag=--singlestep
    # shellcheck disable=SC2086
    if ! sh "$traced" cortex-m0 build/cycles/m0_loops.elf -o "$out/profile.$1.fw" $flag --profile "$out/profile.$1" -- \
        timeout 60 qemu-system-arm $m0 >"$out/profile.$1.takes" 2>"$out/profile.$1.err"; then
        echo "cycle models: cortex-m0 profile ($1): $(tail -n 1 "$out/profile.$1.err")"
        fail=$((fail + 1))
        return
    fi
    got=$(awk '
        NR == FNR { if (NF) want[$1] = $2 (NF > 2 ? " " $3 : ""); next }
        /^profile:/ { have["total"] = $2 }
        /^by function:/ { fn = 1; next }
        /^by execution/ { fn = 0 }
        fn && ($4 in want) { have[$4] = $1 " " $3 }
        END { for (k in want) print have[k] == want[k] ? "ok" : "FAIL " k ": expected " want[k] ", got " have[k] }' \
        - "$out/profile.$1" <<EOF
$m0_profile
EOF
)
    tally "cortex-m0 profile ($1)" "$got"
}

# run MODEL COLUMN EXPECT ELF QEMU...: compare every take with the table, in both modes
run() {
    for mode in block singlestep; do run_mode "$mode" "$@"; done
}
run_mode() {
    mode=$1 model=$2 col=$3 expect=$4 elf=$5
    shift 5
    name=$(echo "$model" | tr ',=' '__').$mode
    flag=
    [ "$mode" = singlestep ] && flag=--singlestep
    # shellcheck disable=SC2086
    if ! sh "$traced" "$model" "$elf" -o "$out/$name.fw" $flag -- timeout 60 "$@" >"$out/$name.takes" 2>"$out/$name.err"; then
        echo "cycle models: $model ($mode) on $elf: $(tail -n 1 "$out/$name.err")"
        fail=$((fail + 1))
        return
    fi
    ran=1
    got=$(awk -v col="$col" '
        NR == FNR { if (NF) { name[$1] = $2; insn[$1] = $3; cyc[$1] = $col; n++ } next }
        $1 == "take" { seen[$2] = 1
            if (!($2 in name)) { print "FAIL take " $2 ": not expected"; next }
            if ($3 == insn[$2] && $4 == cyc[$2]) print "ok"
            else print "FAIL take " $2 " (" name[$2] "): expected " insn[$2] " instructions " cyc[$2] " cycles, got " $3 " " $4 }
        END { for (k in name) if (!(k in seen)) print "FAIL take " k " (" name[k] "): missing" }' \
        - "$out/$name.takes" <<EOF
$expect
EOF
)
    tally "$model ($mode)" "$got"
}

if [ ! -x build/rel/tools/trace_cycles ]; then
    echo "cycle models: skipped (no build/rel/tools/trace_cycles: make build/rel/tools/trace_cycles)"
    exit 0
fi
mkdir -p "$out"
if ! command -v qemu-system-arm >/dev/null 2>&1; then
    echo "cycle models: cortex-m0, cortex-m0plus, cortex-m4f skipped (no qemu-system-arm)"
elif [ ! -f build/cycles/m0_loops.elf ] || [ ! -f build/cycles/m4f_loops.elf ]; then
    echo "cycle models: cortex-m0, cortex-m0plus, cortex-m4f skipped (no firmware: needs arm-none-eabi-gcc)"
else
    m0="-M microbit -nographic -semihosting -kernel build/cycles/m0_loops.elf"
    run cortex-m0 4 "$m0_expect" build/cycles/m0_loops.elf qemu-system-arm $m0
    run cortex-m0,muls=32 5 "$m0_expect" build/cycles/m0_loops.elf qemu-system-arm $m0
    run cortex-m0plus 6 "$m0_expect" build/cycles/m0_loops.elf qemu-system-arm $m0
    profile block
    profile singlestep
    run cortex-m4f 4 "$m4f_expect" build/cycles/m4f_loops.elf \
        qemu-system-arm -M mps2-an386 -nographic -semihosting -kernel build/cycles/m4f_loops.elf
fi
if ! command -v qemu-system-riscv32 >/dev/null 2>&1; then
    echo "cycle models: sifive-e31 skipped (no qemu-system-riscv32: qemu-system-misc)"
elif [ ! -f build/cycles/rv32_loops.elf ]; then
    echo "cycle models: sifive-e31 skipped (no firmware: needs riscv64-unknown-elf-gcc)"
else
    run sifive-e31 4 "$rv32_expect" build/cycles/rv32_loops.elf \
        qemu-system-riscv32 -M sifive_e -nographic -semihosting -kernel build/cycles/rv32_loops.elf
fi
# block mode against the reference on each board's costs.elf, where it is built
for t in m0 rv32 m4f; do
    why=$(sh tools/target/need_tools.sh "$t" run 2>&1) || { echo "cycle models: $t costs.elf skipped ($why)"; continue; }
    [ -f "build/$t/costs.elf" ] || { echo "cycle models: $t costs.elf skipped (not built: make firmware-$t)"; continue; }
    if r=$(sh tools/target/cycles/compare_modes.sh "$t" "build/$t/costs.elf" 2>&1); then
        pass=$((pass + 1))
        ran=1
    else
        echo "cycle models: $r"
        fail=$((fail + 1))
    fi
done
if [ "$ran" -eq 0 ] && [ "$fail" -eq 0 ]; then
    echo "cycle models: skipped (no board could run)"
    exit 0
fi
echo "cycle models: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
