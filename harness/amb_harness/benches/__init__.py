"""Benches: speed and memory side by side with a peer. Each module has DESCRIPTION and measure(options)."""
