# wxavoid: `make` builds everything and plans the thesis's §4.11 leg; `make test` runs the tests.
PY ?= python3
VENV := .venv
VPY := $(VENV)/bin/python
SPECS := default small large
BUILD := build
CC := gcc
CLANG ?= clang-19
# Every compiler flag (CFLAGS_BASE, GCC_WARN, CLANG_WARN, SAN, COV_FLAGS, MCDC_FLAGS, FUZZ_CFLAGS, ...):
# one file, also read by tests/evidence/common.py.
include c_core/flags.mk
HAVE_CLANG := $(shell command -v $(CLANG) 2>/dev/null)
STAMP := $(VENV)/.stamp

.SECONDARY:
.PHONY: figures report lint-imports all venv generate check-generated libs wrap wrap-clang instrumented fms-example evidence-venv demo simulate-demo test test-c test-py test-deep bench bench-larcfm bench-planners evidence fuzz clean
all: libs wrap demo

venv: $(STAMP)
$(STAMP): requirements.txt pyproject.toml
	$(PY) -m venv $(VENV)
	$(VPY) -m pip install -q --disable-pip-version-check -r requirements.txt
	$(VPY) -m pip install -q --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $@

# Generated C is committed (it is the reviewed artefact); regenerate it from the spec.
GEN_SRC := $(wildcard spec/core/*.py codegen/*.py codegen/templates/*.j2 codegen/templates/planner/*.j2)
generate: $(foreach s,$(SPECS),c_core/generated/$(s)/.stamp)
c_core/generated/%/.stamp: $(GEN_SRC) $(STAMP)
	$(VPY) -m codegen.generate --spec $* --out c_core/generated/$*
	touch $@
check-generated: $(STAMP)
	@for s in $(SPECS); do $(VPY) -m codegen.generate --spec $$s --out c_core/generated/$$s --check || exit 1; done

libs: $(foreach s,$(SPECS),$(BUILD)/$(s)/libwxa.a $(BUILD)/$(s)/libwxa.so)
$(BUILD)/%/wxa_planner.o: c_core/generated/%/.stamp c_core/flags.mk
	mkdir -p $(@D)
	$(CC) $(CFLAGS_CORE) -Ic_core/generated/$* -c c_core/generated/$*/wxa_planner.c -o $@
$(BUILD)/%/libwxa.a: $(BUILD)/%/wxa_planner.o
	rm -f $@ && ar rcs $@ $<
$(BUILD)/%/libwxa.so: $(BUILD)/%/wxa_planner.o
	$(CC) -shared -o $@ $< -lm

wrap: $(foreach s,$(SPECS),$(BUILD)/$(s)/.wrapped)
$(BUILD)/%/.wrapped: $(BUILD)/%/libwxa.a pywrap/ffi_build.py
	$(VPY) -m pywrap.ffi_build --spec $* --lib $<
	touch $@

# The same core built by clang-19 (strictest warnings), wrapped as pywrap._wxa_<spec>_clang.
wrap-clang: $(foreach s,$(SPECS),$(BUILD)/$(s)-clang/.wrapped)
$(BUILD)/%-clang/libwxa.a: c_core/generated/%/.stamp c_core/flags.mk
	mkdir -p $(@D)
	$(CLANG) $(CFLAGS_BASE) $(CLANG_WARN) -Ic_core/generated/$* -c c_core/generated/$*/wxa_planner.c -o $(@D)/wxa_planner.o
	rm -f $@ && ar rcs $@ $(@D)/wxa_planner.o
$(BUILD)/%-clang/.wrapped: $(BUILD)/%-clang/libwxa.a pywrap/ffi_build.py
	CC=$(CLANG) LDSHARED="$(CLANG) -shared" $(VPY) -m pywrap.ffi_build --spec $* --lib $< --variant clang
	touch $@

demo: libs wrap
	$(VENV)/bin/wxavoid plan examples/thesis_4_11.json --waypoints
	@$(MAKE) --no-print-directory simulate-demo

# One closed-loop run of the §4.11 case (cell moving NW at 50 km/h), with its picture.
simulate-demo: libs wrap
	$(VENV)/bin/wxavoid simulate examples/sim_4_11.json --plot $(BUILD)/simulate_4_11.png --json $(BUILD)/simulate_4_11.json

# Instrumented builds for structural coverage (make evidence): gcc --coverage and clang-19 MC/DC, at -O0
# (COV_FLAGS, MCDC_FLAGS in c_core/flags.mk).
$(BUILD)/%-cov/libwxa.a: c_core/generated/%/.stamp c_core/flags.mk
	mkdir -p $(@D)
	$(CC) $(COV_FLAGS) $(GCC_WARN) --coverage -Ic_core/generated/$* -c c_core/generated/$*/wxa_planner.c -o $(@D)/wxa_planner.o
	rm -f $@ && ar rcs $@ $(@D)/wxa_planner.o
$(BUILD)/%-cov/.wrapped: $(BUILD)/%-cov/libwxa.a pywrap/ffi_build.py
	$(VPY) -m pywrap.ffi_build --spec $* --lib $< --variant cov --ldflags=--coverage
	touch $@
$(BUILD)/%-mcdc/libwxa.a: c_core/generated/%/.stamp c_core/flags.mk
	mkdir -p $(@D)
	$(CLANG) $(MCDC_FLAGS) -Ic_core/generated/$* -c c_core/generated/$*/wxa_planner.c -o $(@D)/wxa_planner.o
	rm -f $@ && ar rcs $@ $(@D)/wxa_planner.o
$(BUILD)/%-mcdc/.wrapped: $(BUILD)/%-mcdc/libwxa.a pywrap/ffi_build.py
	CC=$(CLANG) LDSHARED="$(CLANG) -shared" $(VPY) -m pywrap.ffi_build --spec $* --lib $< --variant mcdc --ldflags=-fprofile-instr-generate
	touch $@
# C tests and the FMS example linked against the instrumented cores.
$(BUILD)/%-cov/test_wxa: $(BUILD)/%-cov/libwxa.a c_core/tests/test_wxa.c
	$(CC) $(COV_FLAGS) --coverage -Ic_core/generated/$* c_core/tests/test_wxa.c $< -o $@ -lm
$(BUILD)/%-mcdc/test_wxa: $(BUILD)/%-mcdc/libwxa.a c_core/tests/test_wxa.c
	$(CLANG) $(MCDC_FLAGS) -Ic_core/generated/$* c_core/tests/test_wxa.c $< -o $@ -lm
$(BUILD)/default-%/fms_example: $(BUILD)/default-%/libwxa.a c_core/examples/fms_loop.c c_core/examples/fms_main.c
	$(if $(findstring mcdc,$*),$(CLANG) $(MCDC_FLAGS),$(CC) $(COV_FLAGS) --coverage) -Ic_core/generated/default \
	  c_core/examples/fms_loop.c c_core/examples/fms_main.c $< -o $@ -lm
instrumented: $(foreach s,$(SPECS),$(BUILD)/$(s)-cov/.wrapped $(BUILD)/$(s)-cov/test_wxa $(BUILD)/$(s)-mcdc/.wrapped $(BUILD)/$(s)-mcdc/test_wxa) \
              $(BUILD)/default-cov/fms_example $(BUILD)/default-mcdc/fms_example

# The FMS integration example: static library, scenario built in code, plan -> fly -> replan.
$(BUILD)/default/fms_example: $(BUILD)/default/libwxa.a c_core/examples/fms_loop.c c_core/examples/fms_main.c
	$(CC) $(CFLAGS_CORE) -Ic_core/generated/default c_core/examples/fms_loop.c c_core/examples/fms_main.c $< -o $@ -lm
fms-example: $(BUILD)/default/fms_example
	$(BUILD)/default/fms_example

# C tests of each spec under ASan + UBSan.
test-c: generate
	@for s in $(SPECS); do \
	  mkdir -p $(BUILD)/$$s && \
	  $(CC) $(CFLAGS_CORE) $(SAN) -g -Ic_core/generated/$$s c_core/generated/$$s/wxa_planner.c \
	    c_core/tests/test_wxa.c -o $(BUILD)/$$s/test_wxa_san -lm && \
	  echo "== C tests, spec $$s (ASan+UBSan)" && $(BUILD)/$$s/test_wxa_san || exit 1; \
	done

test-py: all $(if $(HAVE_CLANG),wrap-clang)
	$(VPY) -m pytest -q -p no:cacheprovider

# Layering contracts of pyproject.toml (spec.core independent, spec never imports pywrap, no cycles).
lint-imports: $(STAMP)
	$(VENV)/bin/lint-imports --no-cache

test: check-generated lint-imports test-c fms-example test-py

# Certification evidence (after the tests): report in build/evidence/REPORT.md; non-zero exit if a gate fails.
FUZZ_SECONDS ?= 60
EVIDENCE_STAMP := $(VENV)/.evidence-stamp
evidence-venv: $(EVIDENCE_STAMP)
$(EVIDENCE_STAMP): requirements-evidence.txt $(STAMP)
	$(VPY) -m pip install -q --disable-pip-version-check -r requirements-evidence.txt
	touch $@
evidence: all wrap-clang instrumented $(EVIDENCE_STAMP)
	$(VPY) -m tests.evidence.run --fuzz-seconds $(FUZZ_SECONDS)

# libFuzzer on the default spec's public API (clang-19): `make fuzz SECONDS=N`. Runs on a copy of the
# committed seeds (new inputs go to build/fuzz/corpus, never into the repo); crashes to build/fuzz/artifacts/
# (save them in c_core/fuzz/regressions/). FUZZ_CFLAGS (c_core/flags.mk), as tests/evidence/fuzz.py.
SECONDS ?= 60
$(BUILD)/fuzz/fuzz_plan: c_core/fuzz/fuzz_plan.c c_core/flags.mk $(wildcard c_core/generated/default/wxa_*.[ch])
	mkdir -p $(@D)
	$(CLANG) $(FUZZ_CFLAGS) -Ic_core/generated/default c_core/generated/default/wxa_planner.c c_core/fuzz/fuzz_plan.c -o $@ -lm
fuzz: $(BUILD)/fuzz/fuzz_plan
	mkdir -p $(BUILD)/fuzz/corpus $(BUILD)/fuzz/artifacts
	cp c_core/fuzz/corpus/* $(BUILD)/fuzz/corpus/
	$(BUILD)/fuzz/fuzz_plan -max_total_time=$(SECONDS) -timeout=10 -max_len=8192 -print_final_stats=1 \
	  -artifact_prefix=$(BUILD)/fuzz/artifacts/ $(BUILD)/fuzz/corpus

test-deep: all
	HYPOTHESIS_PROFILE=deep $(VPY) -m pytest -q -p no:cacheprovider -m "deep or not deep"

# Bench-only peers (pyastar2d, tcod: requirements-bench.txt); larcfm reRouteWx joins when build/larcfm/bench exists.
BENCH_STAMP := $(VENV)/.bench-stamp
$(BENCH_STAMP): requirements-bench.txt $(STAMP)
	$(VPY) -m pip install -q --disable-pip-version-check -r requirements-bench.txt
	touch $@
# larcfm (NASA ACCoRD, as in github:nasa/icarous Modules/ACCoRD) for the reRouteWx peer: bench only, never linked
# into the product; LARCFM = a checkout of Modules/ACCoRD (inc/, src/).
LARCFM ?= $(BUILD)/larcfm/Modules/ACCoRD
$(BUILD)/larcfm/liblarcfm.a:
	mkdir -p $(BUILD)/larcfm/obj
	ls $(LARCFM)/src/*.cpp | xargs -P 2 -I{} sh -c 'o=$(BUILD)/larcfm/obj/$$(basename {} .cpp).o; [ -f $$o ] || g++ -O2 -std=c++11 -w -I$(LARCFM)/inc -c {} -o $$o'
	ar rcs $@ $(BUILD)/larcfm/obj/*.o
$(BUILD)/larcfm/bench: tests/studies/peers/larcfm_bench.cpp $(BUILD)/larcfm/liblarcfm.a
	g++ -O2 -std=c++11 -I$(LARCFM)/inc $< $(BUILD)/larcfm/liblarcfm.a -o $@
bench-larcfm: $(BUILD)/larcfm/bench
bench: all $(BENCH_STAMP)
	$(VPY) -m tests.studies.bench

clean:
	rm -rf $(BUILD) pywrap/_wxa_*.so c_core/generated/*/.stamp

# The value of one make variable, e.g. `make -s print-CFLAGS_BASE` (tests/evidence checks its flags parser with it).
print-%:
	@echo '$($*)'

# Planner time complexity (thesis §4.8, §4.9): A*, RRT-A*, NLP end to end; NLP time vs N_ext.
bench-planners: all
	$(VENV)/bin/wxavoid bench-planners

# The thesis's §4 as a scenario suite (scenarios/, spec/report): figures only (fast profile; DPI=, SIZE=WxH,
# FORMAT=png|pdf|svg), or the one-page report with every figure, our numbers next to the thesis's and Table 3
# (full campaign sizes: minutes of CPU).
DPI ?= 110
FORMAT ?= png
figures: all
	$(VENV)/bin/wxavoid figures --out $(BUILD)/figures --dpi $(DPI) --format $(FORMAT) $(if $(SIZE),--size $(SIZE))
report: all
	$(VENV)/bin/wxavoid report --out $(BUILD)/report --dpi $(DPI) --profile $(or $(PROFILE),full)
