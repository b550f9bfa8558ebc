"""PNG figures (matplotlib, no display needed)."""
