"""The toolchain's version, printed by every command's --version."""
__version__ = "0.1.0"
