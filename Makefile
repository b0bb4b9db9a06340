# wxavoid: `make` builds everything and plans the thesis's §4.11 leg; `make test` runs the tests.
PY ?= python3
VENV := .venv
VPY := $(VENV)/bin/python
# The shipped specs: spec/specs/<name>.toml (generated C committed in c_core/generated/<name>/).
SHIPPED_SPECS := $(sort $(basename $(notdir $(wildcard spec/specs/*.toml))))
SPECS := $(SHIPPED_SPECS)
# A user spec: `make SPEC_FILE=my.toml` generates (c_core/generated/<name>/, not committed), builds and tests it
# like the shipped ones; the Python side reads it through WXA_SPEC_FILE (wxavoid.spec.core.params.load_specs).
SPEC_FILE ?=
ifneq ($(SPEC_FILE),)
USER_SPEC := $(shell sed -n 's/^name *= *"\([a-z][a-z0-9_]*\)".*/\1/p' $(SPEC_FILE))
ifeq ($(USER_SPEC),)
$(error SPEC_FILE=$(SPEC_FILE): needs a `name = "<lower-case identifier>"` line)
endif
export WXA_SPEC_FILE := $(abspath $(SPEC_FILE))
SPECS := $(SHIPPED_SPECS) $(USER_SPEC)
.DEFAULT_GOAL := spec-file
endif
BUILD := build
CC := gcc
CLANG ?= clang-19
# Every compiler flag (CFLAGS_BASE, GCC_WARN, CLANG_WARN, SAN, COV_FLAGS, MCDC_FLAGS, FUZZ_CFLAGS, ...):
# one file, also read by evidence/common.py.
include c_core/flags.mk
HAVE_CLANG := $(shell command -v $(CLANG) 2>/dev/null)
STAMP := $(VENV)/.stamp

.SECONDARY:
.PHONY: api-docs figures readme-figures report lint-imports all venv generate check-generated libs wrap wrap-clang instrumented fms-example evidence-venv demo simulate-demo test test-c test-py test-deep bench bench-larcfm bench-planners evidence fuzz clean test-cxx test-abi install test-install uninstall spec-file
all: libs wrap demo

venv: $(STAMP)
$(STAMP): requirements.txt pyproject.toml
	$(PY) -m venv $(VENV)
	$(VPY) -m pip install -q --disable-pip-version-check -r requirements.txt
	$(VPY) -m pip install -q --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $@

# Generated C is committed (it is the reviewed artefact); regenerate it from the spec.
GEN_SRC := $(wildcard spec/core/*.py spec/specs/*.toml codegen/*.py codegen/templates/*.j2 codegen/templates/planner/*.j2) $(SPEC_FILE)
generate: $(foreach s,$(SPECS),c_core/generated/$(s)/.stamp)
c_core/generated/%/.stamp: $(GEN_SRC) $(STAMP)
	$(VPY) -m wxavoid.codegen.generate --spec $* --out c_core/generated/$*
	touch $@
check-generated: $(STAMP)
	@for s in $(SHIPPED_SPECS); do $(VPY) -m wxavoid.codegen.generate --spec $$s --out c_core/generated/$$s --check || exit 1; done

libs: $(foreach s,$(SPECS),$(BUILD)/$(s)/libwxa.a $(BUILD)/$(s)/libwxa.so)
$(BUILD)/%/wxa_planner.o: c_core/generated/%/.stamp c_core/flags.mk
	mkdir -p $(@D)
	$(CC) $(CFLAGS_CORE) -Ic_core/generated/$* -c c_core/generated/$*/wxa_planner.c -o $@
$(BUILD)/%/libwxa.a: $(BUILD)/%/wxa_planner.o
	rm -f $@ && ar rcs $@ $<
# Library version (pyproject.toml's); the shared library's SONAME carries the major number.
WXA_VERSION := $(shell sed -n 's/^version = "\(.*\)"/\1/p' pyproject.toml)
WXA_MAJOR := $(firstword $(subst ., ,$(WXA_VERSION)))
$(BUILD)/%/libwxa.so: $(BUILD)/%/wxa_planner.o Makefile
	$(CC) -shared -Wl,-soname,libwxa.so.$(WXA_MAJOR) -o $@ $(filter %.o,$^) -lm

wrap: $(foreach s,$(SPECS),$(BUILD)/$(s)/.wrapped)
$(BUILD)/%/.wrapped: $(BUILD)/%/libwxa.a pywrap/ffi_build.py
	$(VPY) -m wxavoid.pywrap.ffi_build --spec $* --lib $<
	touch $@

# The same core built by clang-19 (strictest warnings), wrapped as wxavoid.pywrap._wxa_<spec>_clang.
wrap-clang: $(foreach s,$(SPECS),$(BUILD)/$(s)-clang/.wrapped)
$(BUILD)/%-clang/libwxa.a: c_core/generated/%/.stamp c_core/flags.mk
	mkdir -p $(@D)
	$(CLANG) $(CFLAGS_BASE) $(CLANG_WARN) -Ic_core/generated/$* -c c_core/generated/$*/wxa_planner.c -o $(@D)/wxa_planner.o
	rm -f $@ && ar rcs $@ $(@D)/wxa_planner.o
$(BUILD)/%-clang/.wrapped: $(BUILD)/%-clang/libwxa.a pywrap/ffi_build.py
	CC=$(CLANG) LDSHARED="$(CLANG) -shared" $(VPY) -m wxavoid.pywrap.ffi_build --spec $* --lib $< --variant clang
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
	$(VPY) -m wxavoid.pywrap.ffi_build --spec $* --lib $< --variant cov --ldflags=--coverage
	touch $@
$(BUILD)/%-mcdc/libwxa.a: c_core/generated/%/.stamp c_core/flags.mk
	mkdir -p $(@D)
	$(CLANG) $(MCDC_FLAGS) -Ic_core/generated/$* -c c_core/generated/$*/wxa_planner.c -o $(@D)/wxa_planner.o
	rm -f $@ && ar rcs $@ $(@D)/wxa_planner.o
$(BUILD)/%-mcdc/.wrapped: $(BUILD)/%-mcdc/libwxa.a pywrap/ffi_build.py
	CC=$(CLANG) LDSHARED="$(CLANG) -shared" $(VPY) -m wxavoid.pywrap.ffi_build --spec $* --lib $< --variant mcdc --ldflags=-fprofile-instr-generate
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

# `make install PREFIX=/opt/wxa [INSTALL_SPEC=small] [DESTDIR=/stage] [PC_RPATH=no]`: headers (include/wxa/),
# libwxa.a, libwxa.so.$(WXA_VERSION) (SONAME libwxa.so.$(WXA_MAJOR), symlinks), lib/pkgconfig/wxa.pc (the shared
# library) and wxa-static.pc (libwxa.a), the CMake package lib/cmake/wxa (find_package(wxa) -> wxa::wxa and
# wxa::wxa_static, static; wxa::wxa_shared). Templates in c_core/install/. DESTDIR is GNU staging: the files go
# under $(DESTDIR)$(PREFIX), what they say is $(PREFIX). `make uninstall` (same PREFIX and DESTDIR) removes exactly
# those files, then the directories install created, if empty: install records them, relative to the prefix, in
# lib/cmake/wxa/wxa-created-dirs.txt (a pre-existing empty /usr/local/include is not ours to remove).
PREFIX ?= /usr/local
INSTALL_SPEC ?= default
WXA_PREFIX = $(abspath $(PREFIX))
WXA_DEST = $(DESTDIR)$(WXA_PREFIX)
# Run path: wxa.pc's Libs carries -Wl,-rpath,${libdir}, so the program linked by plain `pkg-config --libs wxa` finds
# libwxa.so.$(WXA_MAJOR) at run time. A prefix like /opt/wxa or ~/.local is not on the loader's path, nor is a fresh
# /usr/local/lib until ldconfig runs, and the alternatives put the burden elsewhere: LD_LIBRARY_PATH on every run by
# every user; ldconfig or /etc/ld.so.conf.d need root, change the whole system's loader and cannot be done into a
# DESTDIR stage. The run path names the directory the .pc already hard-codes, so it costs no relocatability; the
# linker writes it as DT_RUNPATH (GNU ld --enable-new-dtags, the gcc default here) which LD_LIBRARY_PATH can still
# override. Off for PREFIX=/usr (/usr/lib is on the loader's default path; distributions reject needless run paths);
# PC_RPATH=no turns it off for any prefix (e.g. a package whose post-install runs ldconfig).
PC_RPATH ?= $(if $(filter /usr,$(WXA_PREFIX)),no,yes)
WXA_RPATH_FLAG = -Wl,-rpath,$${libdir}
define wxa_subst
sed -e 's|@PREFIX@|$(WXA_PREFIX)|g' -e 's|@VERSION@|$(WXA_VERSION)|g' -e 's|@MAJOR@|$(WXA_MAJOR)|g' \
    -e 's|@RPATH@|$(if $(filter yes,$(PC_RPATH)), $(WXA_RPATH_FLAG))|g' \
    -e 's|@SPEC@|$(INSTALL_SPEC)|g' -e "s|@DIGEST@|$$(sed -n 's/^#define WXA_SPEC_DIGEST "\(.*\)"/\1/p' c_core/generated/$(INSTALL_SPEC)/wxa_config.h)|g"
endef
WXA_INSTALL_DIRS := include include/wxa lib lib/pkgconfig lib/cmake lib/cmake/wxa
WXA_DIR_RECORD := lib/cmake/wxa/wxa-created-dirs.txt
WXA_INSTALL_FILES = include/wxa/wxa_config.h include/wxa/wxa_planner.h lib/libwxa.a lib/libwxa.so.$(WXA_VERSION) \
  lib/libwxa.so.$(WXA_MAJOR) lib/libwxa.so lib/pkgconfig/wxa.pc lib/pkgconfig/wxa-static.pc \
  lib/cmake/wxa/wxaConfig.cmake lib/cmake/wxa/wxaConfigVersion.cmake $(WXA_DIR_RECORD)
install: $(BUILD)/$(INSTALL_SPEC)/libwxa.a $(BUILD)/$(INSTALL_SPEC)/libwxa.so
	new=$$(for d in . $(WXA_INSTALL_DIRS); do test -d $(WXA_DEST)/$$d || echo $$d; done) && \
	install -d $(addprefix $(WXA_DEST)/,$(WXA_INSTALL_DIRS)) && \
	{ cat $(WXA_DEST)/$(WXA_DIR_RECORD) 2>/dev/null; printf '%s\n' $$new; } | sed '/^$$/d' | LC_ALL=C sort -u \
	  > $(WXA_DEST)/$(WXA_DIR_RECORD).new && mv $(WXA_DEST)/$(WXA_DIR_RECORD).new $(WXA_DEST)/$(WXA_DIR_RECORD)
	install -m 644 c_core/generated/$(INSTALL_SPEC)/wxa_config.h c_core/generated/$(INSTALL_SPEC)/wxa_planner.h $(WXA_DEST)/include/wxa/
	install -m 644 $(BUILD)/$(INSTALL_SPEC)/libwxa.a $(WXA_DEST)/lib/
	install -m 755 $(BUILD)/$(INSTALL_SPEC)/libwxa.so $(WXA_DEST)/lib/libwxa.so.$(WXA_VERSION)
	ln -sf libwxa.so.$(WXA_VERSION) $(WXA_DEST)/lib/libwxa.so.$(WXA_MAJOR)
	ln -sf libwxa.so.$(WXA_MAJOR) $(WXA_DEST)/lib/libwxa.so
	$(wxa_subst) c_core/install/wxa.pc.in > $(WXA_DEST)/lib/pkgconfig/wxa.pc
	$(wxa_subst) c_core/install/wxa-static.pc.in > $(WXA_DEST)/lib/pkgconfig/wxa-static.pc
	$(wxa_subst) c_core/install/wxaConfig.cmake.in > $(WXA_DEST)/lib/cmake/wxa/wxaConfig.cmake
	$(wxa_subst) c_core/install/wxaConfigVersion.cmake.in > $(WXA_DEST)/lib/cmake/wxa/wxaConfigVersion.cmake
# Children sort after their parent, so `sort -r` empties each directory before its parent (`.` is the prefix).
uninstall:
	dirs=$$(LC_ALL=C sort -r $(WXA_DEST)/$(WXA_DIR_RECORD) 2>/dev/null); \
	rm -f $(addprefix $(WXA_DEST)/,$(WXA_INSTALL_FILES)) && \
	for d in include/wxa lib/cmake/wxa $$dirs; do p=$(WXA_DEST)/$$d; rmdir $${p%/.} 2>/dev/null || true; done

# The FMS example against an installed prefix: the shared library by plain `pkg-config --libs wxa`, run without
# LD_LIBRARY_PATH; libwxa.a by wxa-static.pc (no NEEDED libwxa); CMake find_package(wxa). Then a DESTDIR-staged
# install (its files, what its .pc say) and `make uninstall` of both (nothing of ours left, a foreign file kept).
INSTALL_TEST := $(abspath $(BUILD)/install-test)
INSTALL_STAGE := $(abspath $(BUILD)/install-stage)
FMS_PC := $(BUILD)/fms-pkgconfig
FMS_SRC := c_core/examples/fms_loop.c c_core/examples/fms_main.c
# pkg-config reading one directory only (a wxa.pc elsewhere on PKG_CONFIG_PATH must not answer).
pc_in = env PKG_CONFIG_PATH= PKG_CONFIG_LIBDIR=$(1)/lib/pkgconfig pkg-config
test-install:
	rm -rf $(INSTALL_TEST) $(INSTALL_STAGE) $(FMS_PC) $(BUILD)/fms-cmake
	$(MAKE) --no-print-directory install PREFIX=$(INSTALL_TEST) DESTDIR=
	test "$$(readelf -d $(INSTALL_TEST)/lib/libwxa.so | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')" = libwxa.so.$(WXA_MAJOR)
	mkdir -p $(FMS_PC)
	$(CC) -std=c99 -Wall -Wextra -Werror $$($(call pc_in,$(INSTALL_TEST)) --cflags wxa) $(FMS_SRC) -o $(FMS_PC)/fms_shared \
	  $$($(call pc_in,$(INSTALL_TEST)) --libs wxa)
	readelf -d $(FMS_PC)/fms_shared > $(FMS_PC)/fms_shared.dyn && grep -q 'NEEDED.*\[libwxa\.so\.$(WXA_MAJOR)\]' $(FMS_PC)/fms_shared.dyn
	env -u LD_LIBRARY_PATH ldd $(FMS_PC)/fms_shared | grep -qF 'libwxa.so.$(WXA_MAJOR) => $(INSTALL_TEST)/lib/libwxa.so.$(WXA_MAJOR) ('
	env -u LD_LIBRARY_PATH $(FMS_PC)/fms_shared > $(FMS_PC)/fms_shared.out && sed -n 's/^/shared: /;1p' $(FMS_PC)/fms_shared.out
	$(CC) -std=c99 -Wall -Wextra -Werror $$($(call pc_in,$(INSTALL_TEST)) --cflags wxa-static) $(FMS_SRC) -o $(FMS_PC)/fms_static \
	  $$($(call pc_in,$(INSTALL_TEST)) --libs wxa-static)
	readelf -d $(FMS_PC)/fms_static > $(FMS_PC)/fms_static.dyn && grep -q 'NEEDED.*\[libc\.so' $(FMS_PC)/fms_static.dyn && \
	  ! grep -q 'NEEDED.*libwxa' $(FMS_PC)/fms_static.dyn
	env -u LD_LIBRARY_PATH $(FMS_PC)/fms_static > $(FMS_PC)/fms_static.out && sed -n 's/^/static: /;1p' $(FMS_PC)/fms_static.out
	cmake -S c_core/examples/cmake -B $(BUILD)/fms-cmake -DCMAKE_PREFIX_PATH=$(INSTALL_TEST) -DCMAKE_C_COMPILER=$(CC) >/dev/null
	cmake --build $(BUILD)/fms-cmake >/dev/null && $(BUILD)/fms-cmake/fms_example > $(BUILD)/fms-cmake/fms.out && \
	  sed -n 's/^/cmake: /;1p' $(BUILD)/fms-cmake/fms.out
	$(MAKE) --no-print-directory -s install DESTDIR=$(INSTALL_STAGE) PREFIX=/usr/local
	printf '%s\n' . ./usr ./usr/local $(addprefix ./usr/local/,$(WXA_INSTALL_DIRS) $(WXA_INSTALL_FILES)) | LC_ALL=C sort \
	  > $(BUILD)/install-stage.expected
	(cd $(INSTALL_STAGE) && find . | LC_ALL=C sort) | diff $(BUILD)/install-stage.expected -
	grep -qx 'prefix=/usr/local' $(INSTALL_STAGE)/usr/local/lib/pkgconfig/wxa.pc
	test "$$(echo $$($(call pc_in,$(INSTALL_STAGE)/usr/local) --libs wxa))" = "-L/usr/local/lib -Wl,-rpath,/usr/local/lib -lwxa"
	test "$$(echo $$($(call pc_in,$(INSTALL_STAGE)/usr/local) --libs wxa-static))" = "/usr/local/lib/libwxa.a -lm"
	! grep -rqF $(INSTALL_STAGE) $(INSTALL_STAGE)
	$(MAKE) --no-print-directory uninstall DESTDIR=$(INSTALL_STAGE) PREFIX=/usr/local
	test "$$(cd $(INSTALL_STAGE) && find . | LC_ALL=C sort | xargs)" = ". ./usr"
	touch $(INSTALL_TEST)/lib/not-wxa
	$(MAKE) --no-print-directory -s install PREFIX=$(INSTALL_TEST) DESTDIR=
	$(MAKE) --no-print-directory uninstall PREFIX=$(INSTALL_TEST) DESTDIR=
	test "$$(find $(INSTALL_TEST) | LC_ALL=C sort | xargs)" = "$(INSTALL_TEST) $(INSTALL_TEST)/lib $(INSTALL_TEST)/lib/not-wxa"

# `make SPEC_FILE=my.toml`: the user spec generated, built, wrapped and tested like the shipped ones (C tests under
# ASan+UBSan, C++ headers, the pytest cases parametrized by spec that name it).
spec-file: generate libs wrap test-c test-cxx
	$(VPY) -m pytest -q -p no:cacheprovider tests/core -k "$(USER_SPEC)"

# C tests of each spec under ASan + UBSan.
test-c: generate
	@for s in $(SPECS); do \
	  mkdir -p $(BUILD)/$$s && $(VPY) -m wxavoid.pywrap.ffi_build --spec $$s --alias-header $(BUILD)/$$s/wxa_alias.h && \
	  $(CC) $(CFLAGS_CORE) $(SAN) -g -Ic_core/generated/$$s -c c_core/generated/$$s/wxa_planner.c -o $(BUILD)/$$s/core_san.o && \
	  $(CC) $(CFLAGS_CORE) $(SAN) -g -Ic_core/generated/$$s -include $(BUILD)/$$s/wxa_alias.h c_core/tests/test_wxa.c \
	    $(BUILD)/$$s/core_san.o -o $(BUILD)/$$s/test_wxa_san -lm && \
	  echo "== C tests, spec $$s (ASan+UBSan)" && $(BUILD)/$$s/test_wxa_san || exit 1; \
	done

test-py: all $(if $(HAVE_CLANG),wrap-clang)
	$(VPY) -m pytest -q -p no:cacheprovider

# Layering contracts of pyproject.toml (wxavoid.spec.core independent, spec never imports pywrap, no cycles).
# grimp reads a package from one folder, so the graph is taken over a copy of the sources laid out as
# the wheel installs them (pyproject.toml's package-dir maps the folder spec/ to the name wxavoid.spec, ...).
lint-imports: $(STAMP)
	rm -rf $(BUILD)/import-graph
	$(VPY) -c "import shutil; ig = shutil.ignore_patterns('__pycache__', '*.so', '*.pyc'); \
	  [shutil.copytree(s, '$(BUILD)/import-graph/' + d, ignore=ig) for s, d in (('wxavoid', 'wxavoid'), \
	  ('spec', 'wxavoid/spec'), ('codegen', 'wxavoid/codegen'), ('pywrap', 'wxavoid/pywrap'))]"
	cd $(BUILD)/import-graph && $(abspath $(VENV))/bin/lint-imports --no-cache --config $(CURDIR)/pyproject.toml

# ABI check (WXA-REQ-035): the small spec's headers against the default spec's library, under ASan + UBSan.
test-abi: generate
	mkdir -p $(BUILD)/abi
	$(CC) $(CFLAGS_CORE) $(SAN) -g -Ic_core/generated/default -c c_core/generated/default/wxa_planner.c -o $(BUILD)/abi/default.o
	$(CC) $(CORE_FLAGS) -Wall -Wextra -Werror $(SAN) -g -Ic_core/generated/small c_core/tests/test_abi.c $(BUILD)/abi/default.o \
	  -o $(BUILD)/abi/test_abi -lm && $(BUILD)/abi/test_abi

# Two specs in one program: the default core (prefix wxa_) and the small sizes generated with prefix wxs_
# (c_core/tests/two_specs_small_wxs.toml), linked together under ASan + UBSan; both plan.
test-two-specs: generate
	mkdir -p $(BUILD)/two
	$(VPY) -m wxavoid.codegen.generate --spec-file c_core/tests/two_specs_small_wxs.toml --out $(BUILD)/two/wxs
	$(CC) $(CFLAGS_CORE) $(SAN) -g -Ic_core/generated -I$(BUILD)/two c_core/tests/test_two_specs.c \
	  c_core/generated/default/wxa_planner.c $(BUILD)/two/wxs/wxa_planner.c -o $(BUILD)/two/test_two_specs -lm
	$(BUILD)/two/test_two_specs

# The headers as C++11 and C++17 (CXX_WARN), linked against each spec's libwxa.a.
CXX ?= g++
test-cxx: libs test-c
	@for s in $(SPECS); do for std in c++11 c++17; do \
	  $(CXX) -std=$$std $(CXX_WARN) -Ic_core/generated/$$s -include $(BUILD)/$$s/wxa_alias.h c_core/tests/test_cxx.cpp $(BUILD)/$$s/libwxa.a \
	    -o $(BUILD)/$$s/test_cxx_$$std -lm && $(BUILD)/$$s/test_cxx_$$std || exit 1; \
	done; done

test: check-generated lint-imports test-c test-cxx test-abi test-two-specs fms-example test-install test-py

# Certification evidence (after the tests): report in build/evidence/REPORT.md; non-zero exit if a gate fails.
FUZZ_SECONDS ?= 60
EVIDENCE_STAMP := $(VENV)/.evidence-stamp
evidence-venv: $(EVIDENCE_STAMP)
$(EVIDENCE_STAMP): requirements-evidence.txt $(STAMP)
	$(VPY) -m pip install -q --disable-pip-version-check -r requirements-evidence.txt
	touch $@
evidence: all wrap-clang instrumented $(EVIDENCE_STAMP)
	$(VPY) -m evidence.run --fuzz-seconds $(FUZZ_SECONDS)

# libFuzzer on the default spec's public API (clang-19): `make fuzz SECONDS=N`. Runs on a copy of the
# committed seeds (new inputs go to build/fuzz/corpus, never into the repo); crashes to build/fuzz/artifacts/
# (save them in c_core/fuzz/regressions/). FUZZ_CFLAGS (c_core/flags.mk), as evidence/gates/fuzz.py.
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
# into the product; LARCFM = a checkout of Modules/ACCoRD (inc/, src/). With network access, `make larcfm-src
# bench-larcfm` fetches it (a sparse clone of icarous at LARCFM_COMMIT into build/larcfm/icarous, a clone left
# half done by a failed run is removed first) and builds the harness; larcfm-src does nothing when $(LARCFM)/inc
# already exists.
LARCFM_CLONE := $(BUILD)/larcfm/icarous
LARCFM ?= $(LARCFM_CLONE)/Modules/ACCoRD
LARCFM_COMMIT := fc8dbc4d2d8e3a9ebd6d0f6fda3b5d216f1456a6
.PHONY: larcfm-src
larcfm-src:
	@if [ -d $(LARCFM)/inc ]; then echo "larcfm sources present: $(LARCFM)"; else \
	  rm -rf $(LARCFM_CLONE) && mkdir -p $(BUILD)/larcfm && \
	  git clone --filter=blob:none --sparse https://github.com/nasa/icarous.git $(LARCFM_CLONE) && \
	  git -C $(LARCFM_CLONE) sparse-checkout set Modules/ACCoRD && \
	  git -C $(LARCFM_CLONE) checkout $(LARCFM_COMMIT); fi
$(BUILD)/larcfm/liblarcfm.a:
	mkdir -p $(BUILD)/larcfm/obj
	ls $(LARCFM)/src/*.cpp | xargs -P 2 -I{} sh -c 'o=$(BUILD)/larcfm/obj/$$(basename {} .cpp).o; [ -f $$o ] || g++ -O2 -std=c++11 -w -I$(LARCFM)/inc -c {} -o $$o'
	ar rcs $@ $(BUILD)/larcfm/obj/*.o
$(BUILD)/larcfm/bench: studies/peers/larcfm_bench.cpp $(BUILD)/larcfm/liblarcfm.a
	g++ -O2 -std=c++11 -I$(LARCFM)/inc $< $(BUILD)/larcfm/liblarcfm.a -o $@
bench-larcfm: $(BUILD)/larcfm/bench
# The bench puts A* beside the column sweep at every N: the large sizes with A* are a user spec
# (studies/large_astar.toml: generated under c_core/generated/, not committed), built here.
BENCH_ASTAR := studies/large_astar.toml
bench: all $(BENCH_STAMP)
	$(MAKE) --no-print-directory SPEC_FILE=$(BENCH_ASTAR) libs wrap
	WXA_SPEC_FILE=$(abspath $(BENCH_ASTAR)) $(VPY) -m studies.bench

clean:
	rm -rf $(BUILD) pywrap/_wxa_*.so c_core/generated/*/.stamp

# The value of one make variable, e.g. `make -s print-CFLAGS_BASE` (tests/package/test_install.py checks its flags parser with it).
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
figures: all readme-figures
	$(VENV)/bin/wxavoid figures --out $(BUILD)/figures --dpi $(DPI) --format $(FORMAT) $(if $(SIZE),--size $(SIZE))

# The README's pictures (docs/figures/), drawn by the product from inputs in the repository: three of the
# §4 suite, a real OPERA case (tests/ingest/fixtures, 2018-08-24) planned once and flown in closed loop
# through the scans that came, its interactive map, the §4.11 campaign and its JSBSim flight.
# Same bytes for the same inputs (wxavoid.spec.draw.figure: no dates or versions in the files).
OPERA_FIX := tests/ingest/fixtures
OPERA_LEG := examples/opera_20180824_leg.json
api-docs: $(STAMP)
	$(VPY) -m wxavoid.api_docs

readme-figures: all
	$(VENV)/bin/wxavoid figures --case 4.2 --case 4.5 --case 4.8 --out $(BUILD)/readme-suite --dpi 110 --format png
	cp $(BUILD)/readme-suite/4_02_weights.png $(BUILD)/readme-suite/4_05_2_several_moving_cells_forecast_on.png \
	   $(BUILD)/readme-suite/4_08_nlp_n_ext.png docs/figures/
	$(VENV)/bin/wxavoid plan $(OPERA_LEG) --scans $(OPERA_FIX)/opera_20180824181500_crop.h5 \
	   $(OPERA_FIX)/opera_20180824183000_crop.h5 --quiet --plot docs/figures/opera_plan_1830.png \
	   --html docs/figures/opera_plan_1830.html > /dev/null
	$(VENV)/bin/wxavoid replay $(OPERA_LEG) --scans $(OPERA_FIX)/*.h5 --start 2018-08-24T18:30:00Z --quiet \
	   --plot docs/figures/opera_replay_1830.png > /dev/null
	$(VENV)/bin/wxavoid campaign examples/campaigns/thesis_4_11.toml --workers 1 --quiet \
	   --out $(BUILD)/readme-campaign.jsonl --force --plot docs/figures/campaign_4_11.png > /dev/null
	$(VENV)/bin/wxavoid fly examples/thesis_4_11.json --aircraft c172x --plot docs/figures/fly_4_11.png > /dev/null
report: all
	$(VENV)/bin/wxavoid report --out $(BUILD)/report --dpi $(DPI) --profile $(or $(PROFILE),full)
