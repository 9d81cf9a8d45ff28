"""pytest: the repository root on ``sys.path`` (pytest inserts a root conftest's directory),
so tests import ``derivation`` and ``tools`` as packages, as notebooks do from the root."""
