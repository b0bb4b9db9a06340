# The compiler flags of every build of the C core, in one file. Included by the Makefile and read by
# evidence/common.py (read_flags): keep to `NAME := value` lines, `$(NAME)` references to names
# defined above, `\` line continuations and `#` comments. Nothing else writes flags.

# Bit reproducibility, in every build (C == Python, gcc == clang): C99, no FMA contraction, no sin/cos
# builtins (no sincos fusion, no folding by another libm). Never fast-math.
CORE_FLAGS := -std=c99 -ffp-contract=off -fno-builtin-sin -fno-builtin-cos
# Optimisation of the shipped library (libwxa.a/.so, the cffi wrap, the FMS example).
CFLAGS_OPT := -O2
CFLAGS_BASE := $(CORE_FLAGS) $(CFLAGS_OPT) -fPIC

# gcc 12: strict warnings, all errors.
GCC_WARN := -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror
CFLAGS_CORE := $(CFLAGS_BASE) $(GCC_WARN)
# clang-19: everything, all errors, minus three groups, each justified (evidence/gates/compilers.py
# quotes these notes in the report and fails on a disabled group without one):
#   -Wno-padded: struct layout is fixed by the spec and the ABI; padding is reported, not a defect
#   -Wno-unsafe-buffer-usage: clang's C++ buffer-hardening diagnostic flags every array subscript; each
#     index is bounded by a spec constant (cap()), checked by the sanitizer builds and the fuzzer
#   -Wno-float-equal: exact comparisons are intended: closing-vertex detection (WXA-REQ-005),
#     zero-length tests and the tie-break on equal f (WXA-REQ-021)
CLANG_WARN := -Weverything -Werror -Wno-padded -Wno-unsafe-buffer-usage -Wno-float-equal

# C tests under ASan + UBSan (make test-c).
SAN := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer

# Instrumented builds for structural coverage (make evidence): gcc --coverage and clang-19 MC/DC, at -O0.
COV_FLAGS := $(CORE_FLAGS) -O0 -g -fPIC
MCDC_FLAGS := $(COV_FLAGS) -fprofile-instr-generate -fcoverage-mapping -fcoverage-mcdc

# libFuzzer on the public API (make fuzz, evidence/gates/fuzz.py), clang-19.
FUZZ_CFLAGS := $(CORE_FLAGS) -Wall -Wextra -g -O1 \
               -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all

# C++ callers (make test-cxx): the generated headers compile clean as C++11 and C++17, g++.
CXX_WARN := -Wall -Wextra -Wpedantic -Wold-style-cast -Wuseless-cast -Werror
