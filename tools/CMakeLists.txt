# Command-line entry point(s).
