"""The command-line face: parses, shows progress and summaries, never computes."""
