"""Helpers for tools/validate.py and tools/convergence.py (standard library,
numpy and matplotlib only)."""
