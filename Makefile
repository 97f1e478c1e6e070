# The workspace's entry points. `make demo` and `make test` are all a new user needs.
SHELL := /bin/bash
export PATH := /usr/bin:$(PATH)

.PHONY: deps build test demo bench eval fuzz soak lint clean

deps:
	scripts/install_deps.sh

build: deps
	scripts/build.sh

test: build
	scripts/run_tests.sh

demo: build
	scripts/demo.sh

bench: build
	scripts/bench.sh

eval: build
	eval/run_eval.sh

# The loaders fuzzed (1 M runs per C++ target, 100 k per Python one); figures in fuzz/results.md.
fuzz: build
	scripts/fuzz.sh

# The live chain for 10 minutes at 30 Hz QVGA and 15 Hz VGA; figures in bench/results/soak_*.md.
soak: build
	scripts/soak.sh

lint: build
	catkin_lint -W2 --strict src

clean:
	rm -rf build devel
