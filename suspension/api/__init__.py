"""The Python facade's implementation: what ``import suspension as s`` offers.

``suspension/__init__.py`` re-exports these names lazily, so that importing the
package costs neither pandas nor Exudyn. The facade sits on its own floor,
above nightly and below the CLI: every command is a thin wrapper over one of
these functions. This package file imports nothing on purpose.
"""
