"""The test suite's shared helpers (``bundled_aircraft``, ``procfs``, ``thrust_stand``) are importable
from every test directory."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
