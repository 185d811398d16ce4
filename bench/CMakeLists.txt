# Benchmarks: `swarmbox_bench` (performance is measured here, never asserted in tests).
