"""The names of options, as the core spells them (one definition for the API and the stub)."""

from __future__ import annotations

from typing import Literal

CableModel = Literal["segment", "elastic", "catenary"]
TensionMethod = Literal["min-norm", "closed-form", "lp-sum", "lp-max"]
Bisection = Literal["largest-first", "round-robin", "smear"]
Traversal = Literal["certify", "exhaustive"]
