# Google Benchmark programs (not run as tests).
