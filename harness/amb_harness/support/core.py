"""amb_core, the bindings of the selected build (support/paths.py puts its folder first on sys.path), imported
once here for the whole harness; every other module takes it from here."""
from amb_harness.support.paths import BINDINGS

try:
    import amb_core
except ImportError as why:
    raise ModuleNotFoundError(f"amb_core is not built in {BINDINGS} ({why}): any ./amb command builds it",
                              name="amb_core") from None

__all__ = ["amb_core"]
