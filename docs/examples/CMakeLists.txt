# Example programs from docs/: each must build, and runs as a test.
