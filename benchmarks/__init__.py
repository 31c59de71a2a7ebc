"""Side-by-side benchmarks of funis (run with `python -m benchmarks.run`)."""
