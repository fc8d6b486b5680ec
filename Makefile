# The two commands: `make serve` and `make test`. Both install what is missing first.
.PHONY: serve test check dist bench

serve:
	scripts/serve.sh

test:
	scripts/test.sh

# The quick lane while developing: fmt, clippy natively, native unit tests, the house rules.
check:
	scripts/check.sh

dist:
	scripts/setup.sh build && scripts/build-app.sh

bench:
	scripts/bench.sh
