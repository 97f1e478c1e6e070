# The workspace's entry points. `make demo` and `make test` are all a new user needs.
SHELL := /bin/bash
export PATH := /usr/bin:$(PATH)

.PHONY: deps build test demo bench eval lint clean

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

lint: build
	catkin_lint -W2 --strict src

clean:
	rm -rf build devel
