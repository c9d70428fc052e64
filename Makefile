# libnormal and shellrender.  `make` builds, `make check` tests (also under
# ASan+UBSan), `make bench` benchmarks, `make install PREFIX=... DESTDIR=...`,
# `make docs` regenerates the samples in README.md and docs/*.md (and
# `make docs-bench` their timings).
# Only `make deps` installs Debian packages (tools/install-deps.sh), and
# Khronos's glTF-Validator from npm (tools/gltf/install_validator.sh); the
# README's two set-up commands, `make demo` and `make check`, run it first
# (`make check IDIFF=1`: with OpenImageIO's idiff, as CI runs it).
# Builds are quiet: V=1 shows every command (and every test's own output).

PREFIX ?= /usr/local
DESTDIR ?=
CC ?= cc
ifeq ($(origin CC),default)
CC := gcc
endif
ifeq ($(origin CXX),default)
CXX := g++
endif

# The version, in one place: lib/nrm/version.h (the .pc file, --version and the man page take it from there).
VERSION := $(shell sed -n 's/^\#define NRM_VERSION_\(MAJOR\|MINOR\|PATCH\) \([0-9][0-9]*\)$$/\2/p' lib/nrm/version.h | paste -sd. -)
V ?= 0
Q := $(if $(filter 1,$(V)),,@)
NPROC := $(shell nproc 2>/dev/null || echo 1)

WARN := -Wall -Wextra -Wpedantic -Werror
STD := -std=c11 -D_DEFAULT_SOURCE
# No FMA contraction and no fast-math: the numerics are what this project measures.
FP := -ffp-contract=off
CFLAGS ?= -O2 -g
INCLUDES := -Ilib -Icli -Iglref -Itests -Itools -I/usr/include/OpenEXR
# -MMD -MP: each object's header dependencies, read back below.
ALL_CFLAGS := $(STD) $(WARN) $(FP) $(CFLAGS) $(CPPFLAGS) $(INCLUDES) -MMD -MP
# The one C++ translation unit: the tinygltf loader behind cli/io/gltf_io.h.
ALL_CXXFLAGS := -std=c++17 $(WARN) $(FP) $(CXXFLAGS) $(CFLAGS) $(CPPFLAGS) $(INCLUDES) -MMD -MP
CLI_LIBS := -ltinygltf -lstdc++ -lpng -lOpenEXRCore -lcjson -lm
# Programs link the archives, so each takes only the modules it calls, and
# --as-needed drops the shared libraries it does not call.
LINK_LIBS := -Wl,--as-needed $(CLI_LIBS)
SAN := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
# ThreadSanitizer for the render threads (lib/raster/crew/crew.c on POSIX threads, which it sees).
TSAN := -fsanitize=thread -DNRM_CREW_PTHREADS

DEB_PACKAGES := gcc g++ make pkgconf binutils libcmocka-dev gcc-arm-none-eabi libtinygltf-dev libpng-dev libcjson-dev \
                libopenexr-dev openexr libosmesa6-dev gnuplot-nox \
                libegl-dev libegl-mesa0 libglfw3-dev libglx-mesa0 xvfb xauth clang libclang-rt-14-dev qemu-system-arm \
                qemu-system-misc gcc-riscv64-unknown-elf picolibc-arm-none-eabi \
                libstdc++-arm-none-eabi-newlib
# IDIFF=1 (CI's): OpenImageIO's idiff too, 134 packages more, for the idiff
# cross-check (tests/cli/test_idiff.sh), which is skipped without it.
DEB_PACKAGES += $(if $(filter 1,$(IDIFF)),openimageio-tools)

LIB_SRC := $(sort $(shell find lib -name '*.c'))
CLI_SRC := $(sort $(shell find cli glref -name '*.c' -o -name '*.cpp'))
CLI_OBJ = $(patsubst %.cpp,%.o,$(CLI_SRC:%.c=%.o))
# what tests and tools link from cli/ (as build/*/libcli.a): everything but main()
CLI_PARTS = $(filter-out cli/main.o,$(CLI_OBJ))
TEST_SRC := $(wildcard tests/*/test_*.c)
TEST_NAMES := $(patsubst tests/%.c,%,$(TEST_SRC))
# The cycle models' validation firmware (tests/target/cycles/), where its compilers are installed.
CYCLES_ARM_CC := arm-none-eabi-gcc
CYCLES_RV_CC := riscv64-unknown-elf-gcc
CYCLES_FW := $(if $(shell command -v $(CYCLES_ARM_CC)),build/cycles/m0_loops.elf build/cycles/m4f_loops.elf) \
             $(if $(shell command -v $(CYCLES_RV_CC)),build/cycles/rv32_loops.elf)

# SIMD kernels are built for their instruction sets and only run after the
# run-time CPU check (lib/simd/simd_dispatch.c).
SIMD_FLAGS_normalize_avx2 := -mavx2 -mfma
SIMD_FLAGS_normalize_avx512 := -mavx512f
# nlerp's fused span: the same vocabulary
SIMD_FLAGS_span_nlerp_avx2 := -mavx2 -mfma
SIMD_FLAGS_span_nlerp_avx512 := -mavx512f
# The lane-parallel span kernels are plain C that the compiler vectorizes; the portable twin stays scalar.
SIMD_FLAGS_span_lanes_portable := -fno-tree-vectorize
SIMD_FLAGS_span_lanes_sse2 := -msse2 -ftree-vectorize -fvect-cost-model=dynamic
SIMD_FLAGS_span_lanes_avx2 := -mavx2 -ftree-vectorize -fvect-cost-model=dynamic
SIMD_FLAGS_span_lanes_avx512 := -mavx512f -mprefer-vector-width=512 -ftree-vectorize -fvect-cost-model=dynamic
# The shading kernels: one body, each ISA's intrinsics, FMA only where rsqrt's fused lanes ask for it.
SIMD_FLAGS_shade_avx2 := -mavx2 -mfma
SIMD_FLAGS_shade_avx512 := -mavx512f
# The queue's entry: one body, each ISA's intrinsics (the portable twin is its own loop).
SIMD_FLAGS_queue_avx2 := -mavx2 -mfma
SIMD_FLAGS_queue_avx512 := -mavx512f
# The sRGB encoding: intrinsics (an estimate by multiply-adds, a gather near a threshold); the portable twin stays scalar.
SIMD_FLAGS_srgb_encode_portable := -fno-tree-vectorize
SIMD_FLAGS_srgb_encode_avx2 := -mavx2 -mfma
SIMD_FLAGS_srgb_encode_avx512 := -mavx512f
SIMD_FLAGS_vertex_avx2 := -mavx2 -mfma
SIMD_FLAGS_depth_avx2 := -mavx2 -mfma
SIMD_FLAGS_depth_avx512 := -mavx512f
SIMD_FLAGS_group_depth_avx512 := -mavx512f
SIMD_FLAGS_group_queue_avx512 := -mavx512f
SIMD_FLAGS_planes_avx2 := -mavx2
SIMD_FLAGS_planes_avx512 := -mavx512f
# the pixel floor's paths (tools/bench/)
SIMD_FLAGS_pixel_floor_avx2 := -mavx2 -mfma
SIMD_FLAGS_pixel_floor_avx512 := -mavx512f

.PHONY: all deps check test verify bench bench-targets install uninstall clean calibrate derive demo data fuzz man firmware docs docs-bench race-tgx race-peers \
        show-pc
all: lib/libnormal.a shellrender

deps:
	@sh tools/install-deps.sh $(DEB_PACKAGES)
	@sh tools/gltf/install_validator.sh

# --- objects: build/rel for the release, build/san for the sanitized twin ---
build/rel/%.o: %.c
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(ALL_CFLAGS) $(SIMD_FLAGS_$(notdir $*)) -c $< -o $@
build/san/%.o: %.c
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(ALL_CFLAGS) $(SAN) $(SIMD_FLAGS_$(notdir $*)) -c $< -o $@
build/rel/%.o: %.cpp
	@mkdir -p $(dir $@)
	$(Q)$(CXX) $(ALL_CXXFLAGS) -c $< -o $@
build/san/%.o: %.cpp
	@mkdir -p $(dir $@)
	$(Q)$(CXX) $(ALL_CXXFLAGS) $(SAN) -c $< -o $@
build/tsan/%.o: %.c
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(ALL_CFLAGS) $(TSAN) $(SIMD_FLAGS_$(notdir $*)) -c $< -o $@
build/tsan/%.o: %.cpp
	@mkdir -p $(dir $@)
	$(Q)$(CXX) $(ALL_CXXFLAGS) $(TSAN) -c $< -o $@
-include $(shell find build -name '*.d' 2>/dev/null)

lib/libnormal.a: $(LIB_SRC:%.c=build/rel/%.o)
	$(Q)rm -f $@ && ar rcs $@ $^
build/san/libnormal.a: $(LIB_SRC:%.c=build/san/%.o)
	$(Q)rm -f $@ && ar rcs $@ $^
build/rel/libcli.a: $(CLI_PARTS:%=build/rel/%)
	$(Q)rm -f $@ && ar rcs $@ $^
build/san/libcli.a: $(CLI_PARTS:%=build/san/%)
	$(Q)rm -f $@ && ar rcs $@ $^
build/tsan/libnormal.a: $(LIB_SRC:%.c=build/tsan/%.o)
	$(Q)rm -f $@ && ar rcs $@ $^
build/tsan/libcli.a: $(CLI_PARTS:%=build/tsan/%)
	$(Q)rm -f $@ && ar rcs $@ $^
# the pixel floor (tools/bench/pixel_floor.h): its kernels and inputs, for
# its benchmark and tests/bench/test_pixel_floor.c
build/%/libtools.a: build/%/tools/gen/minimax.o build/%/tools/bench/pixel_floor_portable.o build/%/tools/bench/pixel_floor_avx2.o \
                    build/%/tools/bench/pixel_floor_avx512.o build/%/tools/bench/pixel_floor_frame.o
	$(Q)rm -f $@ && ar rcs $@ $^

shellrender: build/rel/cli/main.o build/rel/libcli.a lib/libnormal.a
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LINK_LIBS)
build/san/shellrender: build/san/cli/main.o build/san/libcli.a build/san/libnormal.a
	$(Q)$(CC) $(CFLAGS) $(SAN) $(LDFLAGS) -o $@ $^ $(LINK_LIBS)

# --- tests: every tests/test_*.c, both builds, each with what it calls ---
build/rel/tests/%: build/rel/tests/%.o build/rel/libtools.a build/rel/libcli.a lib/libnormal.a
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ -lcmocka $(LINK_LIBS)
build/san/tests/%: build/san/tests/%.o build/san/libtools.a build/san/libcli.a build/san/libnormal.a
	$(Q)$(CC) $(CFLAGS) $(SAN) $(LDFLAGS) -o $@ $^ -lcmocka $(LINK_LIBS)
build/tsan/tests/%: build/tsan/tests/%.o build/tsan/libtools.a build/tsan/libcli.a build/tsan/libnormal.a
	$(Q)$(CC) $(CFLAGS) $(TSAN) $(LDFLAGS) -o $@ $^ -lcmocka $(LINK_LIBS)

# --- fuzzing: libFuzzer harnesses (clang) in tests/fuzz/, replayed with gcc ---
FUZZ_NAMES := gltf image expr args
FUZZ_SECONDS ?= 60
# FUZZ_RUNS=N: N inputs a harness from a fixed seed instead of a time, the
# same inputs on every machine (CI's way: a run that passed here passes there).
FUZZ_RUNS ?=
FUZZ_SEED ?= 1
FUZZ_CC ?= clang
FUZZ_CXX ?= clang++
FUZZ_SAN := -fsanitize=address,undefined -fno-sanitize-recover=all
build/fuzz/%.o: %.c
	@mkdir -p $(dir $@)
	$(Q)$(FUZZ_CC) $(STD) $(FP) -O1 -g $(CPPFLAGS) $(INCLUDES) -MMD -MP $(FUZZ_SAN) -fsanitize=fuzzer-no-link $(filter-out -fvect-cost-model=%,$(SIMD_FLAGS_$(notdir $*))) -c $< -o $@
build/fuzz/%.o: %.cpp
	@mkdir -p $(dir $@)
	$(Q)$(FUZZ_CXX) -std=c++17 $(FP) -O1 -g $(CPPFLAGS) $(INCLUDES) -MMD -MP $(FUZZ_SAN) -fsanitize=fuzzer-no-link -c $< -o $@
build/fuzz/fuzz_%: build/fuzz/tests/fuzz/fuzz_%.o $(CLI_PARTS:%=build/fuzz/%) $(LIB_SRC:%.c=build/fuzz/%.o)
	$(Q)$(FUZZ_CXX) $(FUZZ_SAN) -fsanitize=fuzzer $(LDFLAGS) -o $@ $^ $(CLI_LIBS)
build/san/tests/fuzz/replay_%: build/san/tests/fuzz/fuzz_%.o build/san/tests/fuzz/replay.o build/san/libcli.a build/san/libnormal.a
	$(Q)$(CC) $(CFLAGS) $(SAN) $(LDFLAGS) -o $@ $^ $(LINK_LIBS)
# Seeds: the committed corpora; for glTF also the scenes, the test models,
# the malformed regression files (deep nesting, DAGs, huge counts, ...) and
# ../shared/models where it exists.  Fails if any fuzzer finds a crash.
FUZZ_GLTF_SEEDS = $(wildcard data/*.gltf data/*.glb tests/models/*.gltf tests/malformed/*.gltf tests/malformed/*.glb \
                    ../shared/models/*.gltf ../shared/models/*.glb)
fuzz: $(FUZZ_NAMES:%=build/fuzz/fuzz_%)
	@rm -rf build/fuzz/crashes; mkdir -p build/fuzz/crashes
	@for n in $(FUZZ_NAMES); do mkdir -p build/fuzz/corpus-$$n; cp -n tests/fuzz/corpus/$$n/* build/fuzz/corpus-$$n/ 2>/dev/null; done; \
	    for f in $(FUZZ_GLTF_SEEDS); do cp -n $$f build/fuzz/corpus-gltf/ 2>/dev/null; done; true
	@for n in $(FUZZ_NAMES); do \
	    echo "fuzz $$n: $(if $(FUZZ_RUNS),$(FUZZ_RUNS) inputs from seed $(FUZZ_SEED),$(FUZZ_SECONDS) s)"; \
	    build/fuzz/fuzz_$$n $(if $(FUZZ_RUNS),-runs=$(FUZZ_RUNS) -seed=$(FUZZ_SEED),-max_total_time=$(FUZZ_SECONDS)) \
	        -max_len=65536 -rss_limit_mb=4096 -timeout=25 -close_fd_mask=3 \
	        -artifact_prefix=build/fuzz/crashes/$$n- build/fuzz/corpus-$$n >build/fuzz/$$n.log 2>&1; \
	    grep -E '^#[0-9]+.*DONE|ERROR|SUMMARY|Test unit written' build/fuzz/$$n.log; done
	@if ls build/fuzz/crashes | grep -q .; then echo "fuzz: crashes in build/fuzz/crashes: $$(ls build/fuzz/crashes)"; exit 1; fi; \
	    echo "fuzz: $(words $(FUZZ_NAMES)) fuzzers, $(if $(FUZZ_RUNS),$(FUZZ_RUNS) inputs,$(FUZZ_SECONDS) s) each, no crash"

# The README's set-up command: the packages first, then every test.
check: deps
	@$(MAKE) --no-print-directory -j$(NPROC) test
build/rel/tests/cli/make_diff_pairs: build/rel/tests/cli/make_diff_pairs.o build/rel/cli/io/image_exr.o
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ -lpng -lOpenEXRCore -lm
# Every suite through tests/suite.sh, which keeps its summary lines in
# build/check-summary and lets make run the rest when one fails; the last
# line totals them (tests/check_summary.sh), and fails if anything failed.
SUITE = sh tests/suite.sh
test: all build/rel/tools/trace_cycles build/rel/tools/pixel_floor build/rel/tools/make_scenes $(CYCLES_FW) $(DOC_NEEDS) build/san/shellrender build/rel/tests/cli/make_diff_pairs $(TEST_NAMES:%=build/rel/tests/%) $(TEST_NAMES:%=build/san/tests/%) $(FUZZ_NAMES:%=build/san/tests/fuzz/replay_%) build/tsan/tests/raster/test_frame_invariance
	@rm -f build/check-summary
	@SHELLRENDER=./shellrender $(SUITE) rel sh tests/run-tests.sh build/rel $(TEST_NAMES)
	@LSAN_OPTIONS=suppressions=tests/lsan.supp:print_suppressions=0 SHELLRENDER_DATA=data SHELLRENDER=build/san/shellrender \
	    $(SUITE) san sh tests/run-tests.sh build/san $(TEST_NAMES)
	@$(SUITE) tsan sh tests/build/test_tsan.sh build/tsan/tests/raster/test_frame_invariance
	@$(SUITE) install sh tests/build/test_install.sh
	@$(SUITE) "fuzz replay" sh -c 'for n in $(FUZZ_NAMES); do LSAN_OPTIONS=suppressions=tests/lsan.supp build/san/tests/fuzz/replay_$$n \
	    tests/fuzz/corpus/$$n tests/fuzz/regressions/$$n >build/fuzz-replay.log 2>&1 || \
	    { cat build/fuzz-replay.log; echo "fuzz replay $$n: 0 passed, 1 failed"; exit 1; }; done; \
	    echo "fuzz replay: $(words $(FUZZ_NAMES)) passed, 0 failed"'
	@$(SUITE) "fixed purity" sh tests/build/check_fixed_purity.sh
	@$(SUITE) layers sh tests/build/check_layers.sh
	@$(SUITE) "add a method" sh tests/build/check_add_method.sh
	@SHELLRENDER=./shellrender $(SUITE) "idiff cross-check" sh tests/cli/test_idiff.sh
	@$(SUITE) "doc sample tool" sh tests/build/test_docs_samples.sh
	@SHELLRENDER=./shellrender $(SUITE) "gltf validator" sh tests/scene/test_gltf_validator.sh
	@$(SUITE) version sh tests/build/test_version.sh
	@$(SUITE) "man page" sh -c 'sh tools/gen/make_man.sh ./shellrender | cmp -s - man/shellrender.1 && echo "man page: 1 passed, 0 failed" || \
	    { echo "man page: man/shellrender.1 differs from the --help texts (make man)"; echo "man page: 0 passed, 1 failed"; exit 1; }'
	@$(SUITE) "doc samples" sh -c 'for t in $(DOC_FIRMWARE); do sh tools/target/need_tools.sh $$t build >/dev/null 2>&1 && \
	    $(MAKE) --no-print-directory -s firmware-$$t >/dev/null; done; sh tools/gen/docs_samples.sh --check $(DOC_PAGES)'
	@$(SUITE) "doc links" sh tests/build/check_doc_links.sh $(DOC_PAGES)
	@$(SUITE) "c++ headers" sh -c '$(CXX) -std=c++17 $(WARN) $(CPPFLAGS) -Ilib tests/build/cxx_headers.cpp lib/libnormal.a $(LDFLAGS) -lm -o build/cxx_headers && \
	    build/cxx_headers | grep -q "^$(VERSION) classical 0.600000024 0.800000012" && echo "c++ headers: 1 passed, 0 failed"'
	@$(SUITE) "bench smoke" sh -c './shellrender bench --pixels 8,16 --angles 30 --rounds 1 --csv build/bench-smoke.csv --plot build/bench-smoke.svg >/dev/null && \
	    ./shellrender bench --frames sphere-coarse --size 64x48 --threads 1,2 --rounds 1 --csv build/frames-smoke.csv >/dev/null && \
	    test "$$(wc -l < build/frames-smoke.csv)" -eq 27 && echo "bench smoke: 2 passed, 0 failed"'
	@$(SUITE) "bench tools" sh tests/build/test_bench_tools.sh
	@$(call tgt_each,$(SUITE) "$$t target" sh tests/target/test_target.sh $$t)
	@$(SUITE) "cycle models" sh tests/target/test_cycles.sh
	@sh tests/check_summary.sh build/check-summary

# --- the targets: the fixed-point core and tools/target/ on qemu's boards (docs/targets.md) ---
# m0: the micro:bit's Cortex-M0; rv32: the sifive_e's RV32IMAC; m4f: the
# mps2-an386's Cortex-M4F.  Each builds the same core, freestanding (-Os,
# the raster cores -O3: TGT_OPT), with libgcc alone, into build/TARGET/: costs.elf and costs.txt (the
# kernels' counts, run_costs.sh), render-SCENE.elf (the pipeline at 160x128,
# an ST7735's panel) and render-SCENE-240x240.elf (an ST7789's), each with
# a host twin build/TARGET/host/render-SCENE (the same render.c on
# host_runtime.c); with an FPU also float_costs.elf (the float methods).
TARGETS := m0 rv32 m4f
.PHONY: $(TARGETS:%=firmware-%) $(TARGETS:%=target-env-%) $(TARGETS:%=target-costs-%) target-costs
TGT_BOARD_m0 := microbit
TGT_BOARD_rv32 := sifive_e
TGT_BOARD_m4f := mps2_an386
TGT_CC_m0 := arm-none-eabi-gcc
TGT_CC_rv32 := riscv64-unknown-elf-gcc
TGT_CC_m4f := arm-none-eabi-gcc
TGT_ARCH_m0 := -mcpu=cortex-m0 -mthumb
# ISA spec 2.2 keeps the CSR instructions in I for binutils 2.40, and the
# driver still picks the rv32imac/ilp32 multilib (-march=rv32imac_zicsr
# would fall back to the default one: rv64's libgcc)
TGT_ARCH_rv32 := -march=rv32imac -misa-spec=2.2 -mabi=ilp32
TGT_ARCH_m4f := -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb
TGT_SEMIHOSTING_m0 := tools/target/boards/arm_semihosting.c
TGT_SEMIHOSTING_m4f := tools/target/boards/arm_semihosting.c
TGT_FLAGS = -std=c11 -Os $(WARN) -ffreestanding $(TGT_ARCH_$1) -Ilib -Itools/target/common -Itools/target/boards/$(TGT_BOARD_$1)
# The raster cores (lib/fxraster/, lib/flraster/: a frame's spans and
# pixels) for speed, everything else for size: -O3 there alone keeps the
# stack of the deepest frame (a kernel of lib/fixed/ under the strip's loop)
# within the 4 KB the M0's 16 KB leave it, which -O3 everywhere does not.
TGT_OPT = $(if $(filter lib/fxraster/% lib/flraster/%,$1),-O3 -funroll-loops)
TGT_LDFLAGS = $(TGT_ARCH_$1) -nostdlib -T tools/target/boards/$(TGT_BOARD_$1)/$(TGT_BOARD_$1).ld
TGT_CORE := $(wildcard lib/fixed/*.c lib/fxraster/*.c) lib/methods/method_names.c
TGT_RUNTIME = tools/target/common/meter.c tools/target/common/text.c tools/target/common/freestanding.c \
              tools/target/common/stack.c tools/target/boards/$(TGT_BOARD_$1)/runtime.c $(TGT_SEMIHOSTING_$1)
TGT_OBJ = $(patsubst %.c,build/$1/%.o,$(TGT_CORE) $(call TGT_RUNTIME,$1))
TGT_LD = tools/target/boards/$(TGT_BOARD_$1)/$(TGT_BOARD_$1).ld
TGT_SCENES := sphere-coarse cube-hard
TGT_AUTO_SCENE := mixed-curvature
# auto's plan on the firmware: the target's committed table, in its cycle
# model's cycles (targets.sh: tgt_plan, which run_render.sh's errors use too)
TGT_PLAN = --costs data/targets/$1.costs --target $1
TGT_SIZES := 160x128 240x240
# a scene's name at a size: 160x128 unsuffixed
tgt_scene = $1$(if $(filter 160x128,$2),,-$2)
TGT_ALL_SCENES := $(foreach z,$(TGT_SIZES),$(foreach s,$(TGT_SCENES) $(TGT_AUTO_SCENE),$(call tgt_scene,$s,$z)))
# The float program (common/float_costs.c) on a board with an FPU: the
# float methods (lib/span/, lib/normalize/, lib/simd/: portable off x86)
# with picolibc's libm.  Not freestanding: that implies -fno-builtin, and
# sqrtf would become a libm call, normalize.h's memcpy type puns calls.
# -fno-math-errno: a hardware square root, no errno (results unchanged).
TGT_FPU := m4f
TGT_FLOAT_FLAGS = -std=c11 -Os $(WARN) $(FP) -fno-math-errno --specs=picolibc.specs $(TGT_ARCH_$1) -Ilib -Itools/target/common
TGT_FLOAT_SRC := $(wildcard lib/span/*.c lib/span/*/*.c lib/normalize/*.c lib/simd/*.c lib/flraster/*.c) \
                 lib/methods/method_names.c lib/fixed/fixed_format.c
# the float pipeline's firmware (render.c -DTGT_FLOAT_FRAMES: nrm/float_raster.h) on the same
# scenes, render-float-SCENE.elf, and its host twin
TGT_FLOAT_FW = $(if $(filter $1,$(TGT_FPU)),$(TGT_ALL_SCENES:%=build/$1/render-float-%.elf) \
                 $(TGT_ALL_SCENES:%=build/$1/host/render-float-%))

# A folder's firmware from its baked scenes, $2/scene-SCENE.c: render-SCENE.elf
# (common/render.c on target $1) and its host twin host/render-SCENE, and on a
# board with an FPU the float pipeline's, render-float-SCENE.elf and
# host/render-float-SCENE.  The folders: build/$1 (data/'s scenes), build/race/$1
# (tools/bench/tgx_race.sh's) and build/scenes/$1 (tools/target/run_scene.sh's:
# any scene file, baked there).
define FIRMWARE_RULES
$2/scene-%.o: $2/scene-%.c | build/$1/tools.ok
	$$(TGT_CC_$1) $$(call TGT_FLAGS,$1) -c $$< -o $$@
$2/render-%.elf: $$(call TGT_OBJ,$1) build/$1/tools/target/common/render.o $2/scene-%.o $$(call TGT_LD,$1)
	$$(TGT_CC_$1) $$(call TGT_LDFLAGS,$1) -o $$@ $$(filter %.o,$$^) -lgcc
$2/host/scene-%.o: $2/scene-%.c
	@mkdir -p $$(dir $$@)
	$$(CC) $$(ALL_CFLAGS) -c $$< -o $$@
$2/host/render-%: build/rel/tools/target/common/render.o build/rel/tools/target/common/host_runtime.o \
                  build/rel/tools/target/common/text.o $2/host/scene-%.o lib/libnormal.a
	$$(CC) $$(CFLAGS) $$(LDFLAGS) -o $$@ $$^
$2/render-float-%.elf: build/$1/float/render_float.o $$(call TGT_OBJ,$1) $2/scene-%.o build/$1/float/libfloat.a $$(call TGT_LD,$1)
	$$(TGT_CC_$1) --specs=picolibc.specs $$(call TGT_LDFLAGS,$1) -o $$@ $$(filter %.o,$$^) build/$1/float/libfloat.a -lc -lgcc
$2/host/render-float-%: build/rel/tools/target/common/render_float.o build/rel/tools/target/common/host_runtime.o \
                        build/rel/tools/target/common/text.o $2/host/scene-%.o lib/libnormal.a
	$$(CC) $$(CFLAGS) $$(LDFLAGS) -o $$@ $$^ -lm
endef
# One target's rules: $1 the target.
define TARGET_RULES
build/$1/tools.ok:
	@sh tools/target/need_tools.sh $1 build && mkdir -p $$(dir $$@) && touch $$@
build/$1/%.o: %.c | build/$1/tools.ok
	@mkdir -p $$(dir $$@)
	$$(TGT_CC_$1) $$(call TGT_FLAGS,$1) $$(call TGT_OPT,$$<) -MMD -MP -c $$< -o $$@
build/$1/costs.elf: $$(call TGT_OBJ,$1) build/$1/tools/target/common/costs.o $$(call TGT_LD,$1)
	$$(TGT_CC_$1) $$(call TGT_LDFLAGS,$1) -o $$@ $$(filter %.o,$$^) -lgcc
build/$1/costs.txt: build/$1/costs.elf $(if $(filter $1,$(TGT_FPU)),build/$1/float_costs.elf) tools/target/run_costs.sh
	sh tools/target/run_costs.sh $1 --raw > $$@.tmp && mv $$@.tmp $$@
# the committed table (data/targets/, docs/targets.md): instructions and every model's cycles
target-costs-$1: build/$1/costs.elf $(if $(filter $1,$(TGT_FPU)),build/$1/float_costs.elf) build/rel/tools/trace_cycles
	sh tools/target/run_costs.sh $1 --raw --cycles > data/targets/$1.costs.tmp && mv data/targets/$1.costs.tmp data/targets/$1.costs
build/$1/scene-%.c: data/%.gltf shellrender
	@mkdir -p $$(dir $$@)
	./shellrender bake data/$$*.gltf --size 160x128 -o $$@ >/dev/null
build/$1/scene-%-240x240.c: data/%.gltf shellrender
	@mkdir -p $$(dir $$@)
	./shellrender bake data/$$*.gltf --size 240x240 -o $$@ >/dev/null
build/$1/scene-$(TGT_AUTO_SCENE).c: data/$(TGT_AUTO_SCENE).gltf shellrender data/targets/$1.costs
	./shellrender bake $$< --size 160x128 $(call TGT_PLAN,$1) --tolerance 0.5lv -o $$@ >/dev/null
build/$1/scene-$(TGT_AUTO_SCENE)-240x240.c: data/$(TGT_AUTO_SCENE).gltf shellrender data/targets/$1.costs
	./shellrender bake $$< --size 240x240 $(call TGT_PLAN,$1) --tolerance 0.5lv -o $$@ >/dev/null
# the race against tgx (tools/bench/tgx_race.sh): any scene of data/, baked with auto's plan at 0.5 levels
build/race/$1/scene-%.c: data/%.gltf shellrender build/$1/costs.txt
	@mkdir -p $$(dir $$@)
	./shellrender bake $$< --size 160x128 --costs build/$1/costs.txt --tolerance 0.5lv -o $$@ >/dev/null
build/race/$1/scene-%-240x240.c: data/%.gltf shellrender build/$1/costs.txt
	@mkdir -p $$(dir $$@)
	./shellrender bake $$< --size 240x240 --costs build/$1/costs.txt --tolerance 0.5lv -o $$@ >/dev/null
build/$1/float/%.o: %.c | build/$1/tools.ok
	@mkdir -p $$(dir $$@)
	$$(TGT_CC_$1) $$(call TGT_FLOAT_FLAGS,$1) $$(call TGT_OPT,$$<) -MMD -MP -c $$< -o $$@
build/$1/float/libfloat.a: $$(patsubst %.c,build/$1/float/%.o,$(TGT_FLOAT_SRC))
	rm -f $$@ && $$(TGT_CC_$1:gcc=ar) rcs $$@ $$^
build/$1/float_costs.elf: build/$1/float/tools/target/common/float_costs.o $$(call TGT_OBJ,$1) build/$1/float/libfloat.a $$(call TGT_LD,$1)
	$$(TGT_CC_$1) --specs=picolibc.specs $$(call TGT_LDFLAGS,$1) -o $$@ $$(filter %.o,$$^) build/$1/float/libfloat.a -lc -lgcc
build/$1/float/render_float.o: tools/target/common/render.c | build/$1/tools.ok
	@mkdir -p $$(dir $$@)
	$$(TGT_CC_$1) $$(call TGT_FLOAT_FLAGS,$1) -DTGT_FLOAT_FRAMES -MMD -MP -c $$< -o $$@
firmware-$1: build/$1/costs.elf build/$1/costs.txt $(if $(filter $1,$(TGT_FPU)),build/$1/float_costs.elf) \
             $(TGT_ALL_SCENES:%=build/$1/render-%.elf) $(TGT_ALL_SCENES:%=build/$1/host/render-%) $(call TGT_FLOAT_FW,$1) \
             build/rel/tools/strips_to_png build/rel/tools/frame_errors
# for tools/target/profile.sh: how this target's firmware is built
target-env-$1:
	@printf "cc='%s'\nflags='%s'\nldflags='%s'\nobjs='%s'\nfflags='%s'\n" "$$(TGT_CC_$1)" "$$(call TGT_FLAGS,$1)" \
	    "$$(call TGT_LDFLAGS,$1)" "$$(call TGT_OBJ,$1)" "$$(call TGT_FLOAT_FLAGS,$1)"
endef
$(foreach t,$(TARGETS),$(eval $(call TARGET_RULES,$t)))
$(foreach t,$(TARGETS),$(foreach d,build/$t build/race/$t build/scenes/$t,$(eval $(call FIRMWARE_RULES,$t,$d))))
build/rel/tools/target/common/render_float.o: tools/target/common/render.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -DTGT_FLOAT_FRAMES -c $< -o $@
build/rel/tools/strips_to_png: build/rel/tools/target/host/strips_to_png.o build/rel/libcli.a lib/libnormal.a
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LINK_LIBS)
build/rel/tools/frame_errors: build/rel/tools/target/host/frame_errors.o build/rel/libcli.a lib/libnormal.a
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LINK_LIBS)
firmware: $(TARGETS:%=firmware-%)
# every target's cost table, measured again (tests/target/test_target.sh holds them to the firmware)
target-costs: $(TARGETS:%=target-costs-%)
# Every target whose tools are installed (else the reason it is skipped):
# $(call tgt_each,COMMANDS) runs COMMANDS with $$t the target, its firmware built.
tgt_each = for t in $(TARGETS); do \
        if why=$$(sh tools/target/need_tools.sh $$t build 2>&1 && sh tools/target/need_tools.sh $$t run 2>&1); then \
            $(MAKE) --no-print-directory -s firmware-$$t >/dev/null && { $1; } || exit 1; \
        else echo "$$why; skipped"; fi; done
# make bench's target part: every target's tables, instructions and cycles (the firmware
# traced: docs/cycle-models.md), then the costs side by side
bench-targets: build/rel/tools/trace_cycles
	@mkdir -p build/bench
	@$(call tgt_each,{ sh tools/target/run_costs.sh $$t --cycles && for s in $(TGT_ALL_SCENES); do sh tools/target/run_render.sh $$t $$s --cycles; done; } \
	    >build/bench/target-$$t.txt && cat build/bench/target-$$t.txt)
	@sh tools/target/compare_costs.sh --cycles $(TARGETS) | tee build/bench/targets.txt

# --- cycle models: a firmware's qemu exec trace priced per core (tools/target/cycles/, docs/cycle-models.md) ---
TRACE_CYCLES_SRC := $(wildcard tools/target/cycles/*.c)
build/rel/tools/trace_cycles: $(TRACE_CYCLES_SRC:%.c=build/rel/%.o) build/rel/tools/trace_log_buffer.so
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $(filter %.o,$^)
# traced.sh preloads it into qemu: the log in large buffers, not a write(2) a line (preload/log_buffer.c)
build/rel/tools/trace_log_buffer.so: tools/target/cycles/preload/log_buffer.c
	@mkdir -p $(dir $@)
	$(CC) $(STD) $(WARN) $(CFLAGS) -fPIC -shared -o $@ $< -ldl
# their validation firmware: hand-counted loops, one file a board (tests/target/cycles/),
# built where the cross compilers are (tests/target/test_cycles.sh skips the others)
build/cycles/m0_loops.elf: tests/target/cycles/m0_loops.S tests/target/cycles/m0.ld
	@mkdir -p $(dir $@)
	$(CYCLES_ARM_CC) -mcpu=cortex-m0 -mthumb -nostdlib -T tests/target/cycles/m0.ld -o $@ $<
build/cycles/m4f_loops.elf: tests/target/cycles/m4f_loops.S tests/target/cycles/m4f.ld
	@mkdir -p $(dir $@)
	$(CYCLES_ARM_CC) -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb -nostdlib -T tests/target/cycles/m4f.ld -o $@ $<
build/cycles/rv32_loops.elf: tests/target/cycles/rv32_loops.S tests/target/cycles/rv32.ld
	@mkdir -p $(dir $@)
	$(CYCLES_RV_CC) -march=rv32imac -misa-spec=2.2 -mabi=ilp32 -nostdlib -T tests/target/cycles/rv32.ld -o $@ $<

# --- verify: every 1/sqrt kernel on every positive normal float, the shading kernels on
# every float in [0, 1], and a search of every span bound (tools/verify/span_bounds.c) (minutes) ---
VERIFY_ARGS ?=
build/rel/tools/verify_rsqrt: build/rel/tools/verify/verify_rsqrt.o lib/libnormal.a
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ -lm
build/rel/tools/verify_shade: build/rel/tools/verify/verify_shade.o lib/libnormal.a
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ -lm
build/rel/tools/span_bounds: build/rel/tools/verify/span_bounds.o lib/libnormal.a
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ -lm
verify: build/rel/tools/verify_rsqrt build/rel/tools/verify_shade build/rel/tools/span_bounds
	build/rel/tools/verify_rsqrt $(VERIFY_ARGS)
	build/rel/tools/verify_shade $(VERIFY_ARGS)
	build/rel/tools/span_bounds $(VERIFY_ARGS)

# --- generated sources, rebuilt on request only (their output is committed) ---
build/rel/tools/derive_dichotomy_coeffs: build/rel/tools/gen/derive_dichotomy_coeffs.o build/rel/tools/gen/minimax.o
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ -lm
build/rel/tools/derive_fixed_tables: build/rel/tools/gen/derive_fixed_tables.o
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ -lm
derive: build/rel/tools/derive_dichotomy_coeffs build/rel/tools/derive_fixed_tables
	build/rel/tools/derive_dichotomy_coeffs > lib/span/dichotomy_coeffs.h.tmp && mv lib/span/dichotomy_coeffs.h.tmp lib/span/dichotomy_coeffs.h
	build/rel/tools/derive_fixed_tables > lib/fixed/fixed_tables.h.tmp && mv lib/fixed/fixed_tables.h.tmp lib/fixed/fixed_tables.h
build/rel/tools/calibrate_error_model: build/rel/tools/gen/calibrate_error_model.o lib/libnormal.a
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ -lm
calibrate: build/rel/tools/calibrate_error_model
	$< > lib/error/error_table.c.tmp && mv lib/error/error_table.c.tmp lib/error/error_table.c

# The skeptic's GL race (tools/bench/race_gl.sh): its own OSMesa context, linked.
build/rel/tools/gl_race_harness: build/rel/tools/bench/gl_race_harness.o build/rel/libcli.a lib/libnormal.a
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LINK_LIBS) -lOSMesa
build/rel/tools/pixel_floor: build/rel/tools/bench/pixel_floor.o build/rel/libtools.a build/rel/libcli.a lib/libnormal.a
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LINK_LIBS)
# The race against tgx (tools/bench/tgx_race.sh): the scene as a header for its harness.
build/rel/tools/tgx_scene: build/rel/tools/bench/tgx_scene.o build/rel/libcli.a lib/libnormal.a
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LINK_LIBS)
# The race against tgx (docs/race-tgx.md): `make race-tgx TGX=PATH [RACE_SCENE=NAME]`, PATH a copy of
# github:vindar/tgx.  Minutes of tracing, so not part of make check; it builds what it needs.
RACE_SCENE ?= torus-1k
race-tgx: shellrender
	sh tools/bench/tgx_race.sh "$(TGX)" $(RACE_SCENE)
# The race against TinyGL and PortableGL (docs/race-peers.md): `make race-peers TINYGL=PATH PORTABLEGL=PATH`,
# each PATH a copy of that project's source (either may be left out).
race-peers: shellrender build/rel/libcli.a
	CC="$(CC)" LINK_LIBS="$(LINK_LIBS)" sh tools/bench/race_peers.sh $(if $(TINYGL),--tinygl "$(TINYGL)") \
	    $(if $(PORTABLEGL),--portablegl "$(PORTABLEGL)")
# The vertex stage against GL's, by transform feedback (tools/verify/gl_vertex_check.c).
build/rel/tools/gl_vertex_check: build/rel/tools/verify/gl_vertex_check.o build/rel/libcli.a lib/libnormal.a
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LINK_LIBS) -lOSMesa
build/rel/tools/make_scenes: build/rel/tools/gen/make_scenes.o build/rel/libcli.a lib/libnormal.a
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LINK_LIBS)
data: build/rel/tools/make_scenes
	$< data

# The README's other set-up command: the packages, the build (on every core,
# quietly: V=1 shows the commands), a render of the default scene.
demo: deps
	@$(MAKE) --no-print-directory -j$(NPROC) all
	./shellrender render -o render.png
	./shellrender table

# Every timing block of README.md and docs/*.md: the span benchmark (also
# build/bench/bench.csv, bench.json and docs/bench.svg), whole frames
# (build/bench/frames.csv), the GL race, the figures; then the targets' tables.
bench: all docs-bench
	@$(MAKE) --no-print-directory bench-targets

# --- install: the library, headers, pkg-config file, the CLI, its scenes and man page ---
BINDIR := $(DESTDIR)$(PREFIX)/bin
LIBDIR := $(DESTDIR)$(PREFIX)/lib
INCDIR := $(DESTDIR)$(PREFIX)/include/nrm
DATADIR := $(DESTDIR)$(PREFIX)/share/shellrender/data
MANDIR := $(DESTDIR)$(PREFIX)/share/man/man1
SCENES := $(wildcard data/*.gltf data/*.glb) data/SOURCES.md
TARGET_TABLES := $(wildcard data/targets/*.costs)
PC_SED = sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@VERSION@|$(VERSION)|'
# The .pc file install writes, on stdout (tests/build/test_version.sh).
show-pc:
	@$(PC_SED) lib/libnormal.pc.in
install: all
	install -d $(BINDIR) $(LIBDIR)/pkgconfig $(INCDIR) $(DATADIR)/targets $(MANDIR)
	install -m 755 shellrender $(BINDIR)/
	install -m 644 lib/libnormal.a $(LIBDIR)/
	install -m 644 lib/nrm/*.h $(INCDIR)/
	$(PC_SED) lib/libnormal.pc.in > $(LIBDIR)/pkgconfig/libnormal.pc
	install -m 644 $(SCENES) $(DATADIR)/
	install -m 644 $(TARGET_TABLES) $(DATADIR)/targets/
	install -m 644 man/shellrender.1 $(MANDIR)/
# Everything install put there, and our own directories (include/nrm,
# share/shellrender); then, under a prefix of our own (not /usr or
# /usr/local, whose directories belong to the system), each directory that
# is now empty, the prefix included.  Never above the prefix.
uninstall:
	rm -f $(BINDIR)/shellrender $(LIBDIR)/libnormal.a $(LIBDIR)/pkgconfig/libnormal.pc $(MANDIR)/shellrender.1
	rm -rf $(INCDIR) $(DESTDIR)$(PREFIX)/share/shellrender
	@case "$(PREFIX)" in /usr|/usr/|/usr/local|/usr/local/) ;; *) \
	    for d in lib/pkgconfig lib include bin share/man/man1 share/man share ""; do \
	        rmdir "$(DESTDIR)$(PREFIX)/$$d" 2>/dev/null || true; done ;; esac

# the man page from the program's own help texts (make check holds the two together)
man: shellrender
	sh tools/gen/make_man.sh ./shellrender > man/shellrender.1.tmp && mv man/shellrender.1.tmp man/shellrender.1

# The samples in README.md and docs/*.md: every block marked
# <!-- sample: COMMAND --> rewritten with COMMAND's output, run from here with
# the release build (make check fails when one has drifted); `make docs-bench`
# (and `make bench`) the timing blocks, <!-- bench: COMMAND -->, stamped with
# the date and the machine (tools/gen/docs_samples.sh).  What the samples run
# besides ./shellrender: DOC_NEEDS, and the firmware of DOC_FIRMWARE (the
# targets' tables, exact instruction counts); the timing blocks also race GL.
DOC_FIRMWARE := m0 rv32 m4f
DOC_NEEDS := shellrender build/rel/tools/trace_cycles build/cycles/m0_loops.elf
DOC_BENCH_NEEDS := $(DOC_NEEDS) build/rel/tools/gl_race_harness build/rel/tools/pixel_floor build/rel/tools/verify_rsqrt build/rel/tools/verify_shade
DOC_PAGES = README.md $(wildcard docs/*.md)
docs: $(DOC_NEEDS) $(DOC_FIRMWARE:%=firmware-%)
	sh tools/gen/docs_samples.sh --write $(DOC_PAGES)
docs-bench: $(DOC_BENCH_NEEDS) $(DOC_FIRMWARE:%=firmware-%)
	@mkdir -p build/bench
	sh tools/gen/docs_samples.sh --bench $(DOC_PAGES)

clean:
	rm -rf build lib/libnormal.a shellrender

.SECONDARY:
