# wxavoid: `make` builds everything and plans the thesis's §4.11 leg; `make test` runs the tests.
PY ?= python3
VENV := .venv
VPY := $(VENV)/bin/python
SPECS := default small
BUILD := build
CC := gcc
# Strict, bit-reproducible flags: no FMA contraction, no fast-math, no sincos fusion.
CFLAGS_CORE := -std=c99 -O2 -fPIC -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror \
               -ffp-contract=off -fno-builtin-sin -fno-builtin-cos
SAN := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
STAMP := $(VENV)/.stamp

.SECONDARY:
.PHONY: all venv generate check-generated libs wrap demo test test-c test-py test-deep bench clean
all: libs wrap demo

venv: $(STAMP)
$(STAMP): requirements.txt pyproject.toml
	$(PY) -m venv $(VENV)
	$(VPY) -m pip install -q --disable-pip-version-check -r requirements.txt
	$(VPY) -m pip install -q --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $@

# Generated C is committed (it is the reviewed artefact); regenerate it from the spec.
GEN_SRC := $(wildcard spec/*.py codegen/*.py codegen/templates/*.j2)
generate: $(foreach s,$(SPECS),c_core/generated/$(s)/.stamp)
c_core/generated/%/.stamp: $(GEN_SRC) $(STAMP)
	$(VPY) -m codegen.generate --spec $* --out c_core/generated/$*
	touch $@
check-generated: $(STAMP)
	@for s in $(SPECS); do $(VPY) -m codegen.generate --spec $$s --out c_core/generated/$$s --check || exit 1; done

libs: $(foreach s,$(SPECS),$(BUILD)/$(s)/libwxa.a $(BUILD)/$(s)/libwxa.so)
$(BUILD)/%/wxa_planner.o: c_core/generated/%/.stamp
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

demo: libs wrap
	$(VENV)/bin/wxavoid plan examples/thesis_4_11.json --waypoints

# C tests of each spec under ASan + UBSan.
test-c: generate
	@for s in $(SPECS); do \
	  mkdir -p $(BUILD)/$$s && \
	  $(CC) $(CFLAGS_CORE) $(SAN) -g -Ic_core/generated/$$s c_core/generated/$$s/wxa_planner.c \
	    c_core/tests/test_wxa.c -o $(BUILD)/$$s/test_wxa_san -lm && \
	  echo "== C tests, spec $$s (ASan+UBSan)" && $(BUILD)/$$s/test_wxa_san || exit 1; \
	done

test-py: all
	$(VPY) -m pytest -q -p no:cacheprovider

test: check-generated test-c test-py

test-deep: all
	HYPOTHESIS_PROFILE=deep $(VPY) -m pytest -q -p no:cacheprovider -m "deep or not deep"

bench: all
	$(VPY) -m tests.bench

clean:
	rm -rf $(BUILD) pywrap/_wxa_*.so c_core/generated/*/.stamp
